// SPDX-License-Identifier: MIT
// A free rigid body made of solid particles (issue 19; docs/rigid_bodies.md): Newton-Euler motion of
// the body as a whole, driven by the sum of the forces on its particles (the coupling's fluid force,
// the reaction of the fluid's pair terms, gravity).
//
//   M dV/dt = F = sum_i f_i,          dL/dt = T = sum_i (x_i - c) x f_i,     omega = I_w^-1 L,
//   x_i = c + R (X_i - C_0),          v_i = V + omega x (x_i - c),          I_w = R I_0 R^T,
//
// M = sum m_i, C_0 = sum m_i X_i / M (reference centre of mass), I_0 the inertia about C_0 in the
// reference orientation, each particle counted as a square (2D) or cube (3D) of side l0: its own
// m l0^2 / 6 about every axis added to the point-mass sum, so that a box of particles has the
// inertia of the continuous box exactly (sum over the lattice of x^2 = M (a^2 - l0^2) / 12 per axis).
// 2D: the rotation is an angle theta and L a scalar (about z); 3D: a unit quaternion q and L in the
// world frame.
//
// Integration (ElasticSolid's velocity Verlet, kick-drift-kick, with f_i held over the sub-step):
//   V += h/2 F/M, L += h/2 T;   c += h V;   rotation by h omega_half;   forces at x^{n+1};   V += h/2 F/M, L += h/2 T.
// 2D: theta += h L / I (exact for a constant L). 3D: omega_half = I_w(q_half)^-1 L with q_half the
// orientation rotated by h/2 omega(q^n), then q^{n+1} = exp(h omega_half / 2) q^n, renormalised (an
// explicit midpoint rule: second order; a torque-free body keeps L exactly and its energy to O(h^2),
// tests/unit/solid/test_free_rigid_body.cpp). The body's state (c, V, rotation, L) and its mass
// properties are checkpointed, so a restart continues bit for bit.
#pragma once

#include "core/types.hpp"

#include <Eigen/Geometry>

#include <array>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>
#include <vector>
#include <stdexcept>
#include <type_traits>

namespace mpsfsi {

template <int Dim>
class RigidBody {
 public:
  using VecD = Vec<Dim>;
  using MatD = Mat<Dim>;
  /// Angular quantities: a scalar about z in 2D, a vector in 3D.
  using Angular = std::conditional_t<Dim == 2, Real, Vec<3>>;
  /// Orientation: the angle [rad] in 2D, a unit quaternion in 3D.
  using Orientation = std::conditional_t<Dim == 2, Real, Eigen::Quaternion<Real>>;
  /// Inertia about the centre of mass in the reference orientation [kg m^2; 2D: kg m^2 per metre].
  using Inertia = std::conditional_t<Dim == 2, Real, Mat<3>>;

  struct State {
    VecD centre_m = VecD::Zero();           ///< c, the centre of mass
    VecD velocity_m_s = VecD::Zero();       ///< V
    Orientation orientation = identity();   ///< R relative to the reference
    Angular angular_momentum_kg_m2_s = zero_angular();  ///< L about c (world frame)
    Real damper_work_j = 0;  ///< work of the spring's damper since t = 0 (<= 0)
    Real joint_angle_rad = 0;  ///< hinge: the angle turned about its axis since t = 0
  };
  /// A joint to the ground, in reduced coordinates (no drift but round-off):
  ///  hinge   the body turns about the fixed axis a through the fixed pivot P (2D: a = z), P the
  ///          body point X_p where it was at t = 0: one degree of freedom, the angle phi,
  ///            I_P dphi'/dt = a . (T + (c - P) x F) - k phi - c_r phi',   I_P = a . I_w a + M |a x (c - P)|^2,
  ///          c = P + R (C_0 - X_p), V = phi' a x (c - P); an optional rotational spring-damper (k, c_r);
  ///  slider  the body translates along the fixed axis a without turning: M dV_a/dt = a . F (plus the
  ///          body's linear spring-damper along a, Spring).
  /// The reaction that holds the rest is whatever it takes (it does no work).
  struct Joint {
    enum class Type : std::uint8_t { None = 0, Hinge = 1, Slider = 2 };
    Type type = Type::None;
    VecD point_m = VecD::Zero();            ///< hinge: P (world, fixed)
    VecD reference_point_m = VecD::Zero();  ///< hinge: X_p, the pivot's reference position on the body
    Vec<3> axis = Vec<3>(0, 0, 1);          ///< unit axis (2D hinge: z; slider: in the plane)
    Real stiffness_n_m_rad = 0;             ///< hinge: k [N m/rad; 2D: per metre]
    Real damping_n_m_s_rad = 0;             ///< hinge: c_r [N m s/rad; 2D: per metre]
  };
  /// A linear spring-damper between the body's centre and its initial position, along a unit axis
  /// (the structure on a force transducer of seed 003): F = -(k s + c ds/dt) axis with s = axis . (c -
  /// c_0) (2D: per metre of span, k [N/m per m], c [N s/m per m]). It acts through the centre: no torque.
  struct Spring {
    VecD axis = VecD::Zero();  ///< unit direction
    Real stiffness_n_m = 0;    ///< k
    Real damping_n_s_m = 0;    ///< c
    VecD anchor_m = VecD::Zero();  ///< c_0: where the spring is relaxed
    [[nodiscard]] bool active() const { return stiffness_n_m > 0 || damping_n_s_m > 0; }
  };
  /// A tension-only elastic tether from a body point (reference position X_p) to a fixed anchor:
  /// with d = x_p - anchor, L = |d|, n = d / L and x_p = c + R (X_p - C_0), the force on the body at
  /// x_p is -max(0, k (L - L0) + c_d v_p . n) n while L > L0 (none when slack), its torque about c
  /// (x_p - c) x F; the energy k (L - L0)^2 / 2 while stretched.
  struct Tether {
    VecD point_m = VecD::Zero();   ///< X_p, the attachment (reference position)
    VecD anchor_m = VecD::Zero();  ///< the fixed end
    Real stiffness_n_m = 0;        ///< k
    Real damping_n_s_m = 0;        ///< c_d
    Real length_m = 0;             ///< L0
  };
  struct MassProperties {
    Real mass_kg = 0;                        ///< M [kg; 2D: kg/m]
    VecD reference_centre_m = VecD::Zero();  ///< C_0
    Inertia inertia_kg_m2 = zero_inertia();  ///< I_0
  };

  RigidBody() = default;
  RigidBody(const MassProperties& mass, const State& state) : mass_(mass), state_(state) { check(); }

  /// Mass properties of particles of masses m [kg] at reference positions X [m] (side l0 each), and
  /// the rigid state that fits their current positions x and velocities v best: c = sum m x / M,
  /// V = sum m v / M, omega from sum m r x (v - V) = J omega with J = sum m (|r|^2 1 - r r^T) of the
  /// points (exact where v = V + omega x r), and L = I_0 omega (the particles' own spin counted); the
  /// orientation is the reference one (x = X is expected at t = 0).
  static RigidBody from_particles(std::span<const Real> m, std::span<const VecD> X, std::span<const VecD> x,
                                  std::span<const VecD> v, Real l0) {
    if (m.empty() || m.size() != X.size() || m.size() != x.size() || m.size() != v.size())
      throw std::invalid_argument("RigidBody: expected one mass, reference and current position, velocity per particle");
    MassProperties mp;
    State st;
    for (std::size_t k = 0; k < m.size(); ++k) {
      mp.mass_kg += m[k];
      mp.reference_centre_m += m[k] * X[k];
      st.centre_m += m[k] * x[k];
      st.velocity_m_s += m[k] * v[k];
    }
    mp.reference_centre_m /= mp.mass_kg;
    st.centre_m /= mp.mass_kg;
    st.velocity_m_s /= mp.mass_kg;
    const Real own = l0 * l0 / 6;  // a square / cube of side l0 about its centre, per unit mass
    Inertia J = zero_inertia();    // of the points, about c
    Angular Lp = zero_angular();   // sum m r x (v - V)
    for (std::size_t k = 0; k < m.size(); ++k) {
      const VecD r0 = X[k] - mp.reference_centre_m;
      const VecD r = x[k] - st.centre_m;
      Lp += m[k] * cross(r, v[k] - st.velocity_m_s);
      if constexpr (Dim == 2) {
        mp.inertia_kg_m2 += m[k] * (r0.squaredNorm() + own);
        J += m[k] * r.squaredNorm();
      } else {
        mp.inertia_kg_m2 += m[k] * ((r0.squaredNorm() + own) * Mat<3>::Identity() - r0 * r0.transpose());
        J += m[k] * (r.squaredNorm() * Mat<3>::Identity() - r * r.transpose());
      }
    }
    if constexpr (Dim == 2) {
      st.angular_momentum_kg_m2_s = J > 0 ? mp.inertia_kg_m2 * Lp / J : 0.0;
    } else {
      if (J.determinant() > 0) st.angular_momentum_kg_m2_s = mp.inertia_kg_m2 * Vec<3>(J.ldlt().solve(Lp));
    }
    return RigidBody(mp, st);
  }

  [[nodiscard]] const MassProperties& mass_properties() const { return mass_; }
  [[nodiscard]] const State& state() const { return state_; }
  void set_state(const State& s) { state_ = s; }
  void set_mass_properties(const MassProperties& m) {
    mass_ = m;
    check();
  }

  /// Holds degrees of freedom: translation[d] keeps V_d = 0, rotation keeps the orientation (L = 0).
  /// The held components of the current state are set to 0.
  void lock(const std::array<bool, Dim>& translation, bool rotation) {
    locked_translation_ = translation;
    locked_rotation_ = rotation;
    for (int d = 0; d < Dim; ++d)
      if (translation[static_cast<std::size_t>(d)]) state_.velocity_m_s[d] = 0;
    if (rotation) state_.angular_momentum_kg_m2_s = zero_angular();
  }
  void add_tether(const Tether& t) { tethers_.push_back(t); }
  /// Adds the tethers' force and torque about c at the current state; their elastic energy to
  /// *energy_j, and (x_p - c, the damping part of the force) of each taut damped tether to *dampers.
  void tether_loads(VecD& force_n, Angular& torque_n_m, Real* energy_j = nullptr,
                    std::vector<std::pair<VecD, VecD>>* dampers = nullptr) const {
    if (tethers_.empty()) return;
    const MatD R = rotation();
    const Angular w = angular_velocity();
    for (const Tether& t : tethers_) {
      const VecD xp = position_of(t.point_m, R);
      const VecD d = xp - t.anchor_m;
      const Real L = d.norm();
      if (!(L > t.length_m) || !(L > 0)) continue;  // slack
      const VecD n = d / L;
      const Real elastic = t.stiffness_n_m * (L - t.length_m);
      const Real tension = std::max(Real(0), elastic + t.damping_n_s_m * velocity_at(xp, w).dot(n));
      const VecD F = -tension * n;
      force_n += F;
      torque_n_m += cross(xp - state_.centre_m, F);
      if (energy_j) *energy_j += 0.5 * elastic * (L - t.length_m);
      if (dampers && t.damping_n_s_m > 0) dampers->emplace_back(xp - state_.centre_m, -(tension - elastic) * n);
    }
  }
  [[nodiscard]] Real tether_energy_j() const {
    VecD f = VecD::Zero();
    Angular tq = zero_angular();
    Real e = 0;
    tether_loads(f, tq, &e);
    return e;
  }
  void set_spring(const Spring& sp) { spring_ = sp; }
  /// The joint (at t = 0: P = X_p where the body is now); projects the velocity onto it (slider: V
  /// along the axis, no spin; hinge: the rate with the body's angular momentum about the axis).
  void set_joint(const Joint& j) {
    joint_ = j;
    joint_.axis.normalize();
    if (j.type == Joint::Type::Slider) {
      const VecD a = slider_axis();
      state_.velocity_m_s = a.dot(state_.velocity_m_s) * a;
      state_.angular_momentum_kg_m2_s = zero_angular();
    } else if (j.type == Joint::Type::Hinge) {
      // the rate that keeps the angular momentum about the pivot's axis: a . (L + M (c - P) x V) / I_P
      set_hinge_rate(along_hinge(state_.angular_momentum_kg_m2_s +
                                 mass_.mass_kg * cross(state_.centre_m - joint_.point_m, state_.velocity_m_s)) /
                     hinge_inertia());
    }
  }
  [[nodiscard]] const Joint& joint() const { return joint_; }
  /// Hinge: phi' = a . omega [rad/s].
  [[nodiscard]] Real hinge_rate() const { return along_hinge(angular_velocity()); }
  /// Hinge: I_P about the axis [kg m^2; 2D: per metre] (constant: the body turns about that axis).
  [[nodiscard]] Real hinge_inertia() const {
    const VecD d = state_.centre_m - joint_.point_m;
    if constexpr (Dim == 2) {
      return mass_.inertia_kg_m2 + mass_.mass_kg * d.squaredNorm();
    } else {
      const Mat<3> R = rotation();
      const Vec<3>& a = joint_.axis;
      return a.dot(R * mass_.inertia_kg_m2 * R.transpose() * a) + mass_.mass_kg * a.cross(d).squaredNorm();
    }
  }
  /// The spring-damper's force on the body at the current state (zero without a spring).
  [[nodiscard]] VecD spring_force() const {
    if (!spring_.active()) return VecD::Zero();
    const Real s = spring_.axis.dot(state_.centre_m - spring_.anchor_m), v = spring_.axis.dot(state_.velocity_m_s);
    return -(spring_.stiffness_n_m * s + spring_.damping_n_s_m * v) * spring_.axis;
  }
  /// k s^2 / 2 [J; 2D: J/m].
  [[nodiscard]] Real spring_energy_j() const {
    const Real s = spring_.axis.dot(state_.centre_m - spring_.anchor_m);
    const Real phi = state_.joint_angle_rad;
    return 0.5 * spring_.stiffness_n_m * s * s + 0.5 * joint_.stiffness_n_m_rad * phi * phi;
  }
  /// The largest step of the explicit spring and tethers: h <= safety / omega with the bound
  /// omega^2 <= k_s / M + sum_t k_t (1 / M + r_t^2 / I_min) (every joint acting at once, r_t the
  /// attachment's distance from the centre; velocity Verlet is stable for omega h < 2, and at safety
  /// 0.2 its frequency error (omega h)^2 / 24 is 0.17 %), and h <= safety M / (c_s + sum_t c_t (1 +
  /// M r_t^2 / I_min)) for the explicit dampers; infinite without joints.
  [[nodiscard]] Real spring_stable_dt(Real safety) const {
    Real I = 0;
    if constexpr (Dim == 2) {
      I = mass_.inertia_kg_m2;
    } else {
      I = mass_.inertia_kg_m2.eigenvalues().real().minCoeff();
    }
    const Real M = mass_.mass_kg;
    Real w2 = spring_.stiffness_n_m / M, c_eff = spring_.damping_n_s_m;
    for (const Tether& t : tethers_) {
      const Real r2 = (t.point_m - mass_.reference_centre_m).squaredNorm();
      w2 += t.stiffness_n_m * (1 / M + r2 / I);
      c_eff += t.damping_n_s_m * (1 + M * r2 / I);
    }
    Real h = std::numeric_limits<Real>::infinity();
    if (w2 > 0) h = safety / std::sqrt(w2);
    if (c_eff > 0) h = std::min(h, safety * M / c_eff);
    if (joint_.type == Joint::Type::Hinge) {  // the rotational spring-damper: k / I_P, I_P / c_r
      const Real Ip = hinge_inertia();
      if (joint_.stiffness_n_m_rad > 0) h = std::min(h, safety / std::sqrt(joint_.stiffness_n_m_rad / Ip));
      if (joint_.damping_n_m_s_rad > 0) h = std::min(h, safety * Ip / joint_.damping_n_m_s_rad);
    }
    return h;
  }
  /// The kick with the spring-damper's force added: V += dt (F + F_spring) / M, and the damper's work
  /// in it, F_d dt (v_before + v_after) / 2 along the axis with F_d = -c v_before (the kinetic energy
  /// the damper's impulse takes, so that the energy balance closes to the integrator's O(h^2)).
  void kick_with_spring(VecD force_n, Angular torque_n_m, Real dt) {
    const Real v_before = spring_.axis.dot(state_.velocity_m_s);
    const VecD V_before = state_.velocity_m_s;
    const Angular w_before = angular_velocity();
    std::vector<std::pair<VecD, VecD>> dampers;  // (x_p - c, the damping part of a tether's force)
    tether_loads(force_n, torque_n_m, nullptr, &dampers);
    kick(force_n + spring_force(), torque_n_m, dt);
    if (spring_.damping_n_s_m > 0) {
      const Real v_after = spring_.axis.dot(state_.velocity_m_s);
      state_.damper_work_j -= spring_.damping_n_s_m * v_before * dt * 0.5 * (v_before + v_after);
    }
    if (!dampers.empty()) {
      const Angular w_after = angular_velocity();
      for (const auto& [r, fd] : dampers) {
        const VecD vb = point_velocity(V_before, w_before, r), va = point_velocity(state_.velocity_m_s, w_after, r);
        state_.damper_work_j += 0.5 * dt * fd.dot(vb + va);
      }
    }
  }
  /// V += dt F / M, L += dt T (F [N], T [N m] about c; 2D per metre), but for the held components.
  void kick(VecD force_n, Angular torque_n_m, Real dt) {
    if (joint_.type == Joint::Type::Slider) {  // V along the axis only, no rotation
      const VecD a = slider_axis();
      state_.velocity_m_s = (a.dot(state_.velocity_m_s) + dt / mass_.mass_kg * a.dot(force_n)) * a;
      return;
    }
    if (joint_.type == Joint::Type::Hinge) {  // about the pivot: the torque of F through c - P added
      const Real w0 = hinge_rate();
      const Real Ta = along_hinge(torque_n_m + cross(state_.centre_m - joint_.point_m, force_n)) -
                      (joint_.stiffness_n_m_rad * state_.joint_angle_rad + joint_.damping_n_m_s_rad * w0);
      const Real w1 = w0 + dt * Ta / hinge_inertia();
      if (joint_.damping_n_m_s_rad > 0) state_.damper_work_j -= joint_.damping_n_m_s_rad * w0 * dt * 0.5 * (w0 + w1);
      set_hinge_rate(w1);
      return;
    }
    for (int d = 0; d < Dim; ++d)
      if (locked_translation_[static_cast<std::size_t>(d)]) force_n[d] = 0;
    if (locked_rotation_) torque_n_m = zero_angular();
    state_.velocity_m_s += (dt / mass_.mass_kg) * force_n;
    state_.angular_momentum_kg_m2_s += dt * torque_n_m;
  }
  /// c += dt V and the rotation over dt (the file's comment).
  void drift(Real dt) {
    if (joint_.type == Joint::Type::Hinge) {  // turn by dt phi' about the axis, place c from the pivot
      const Real w = hinge_rate();
      if constexpr (Dim == 2) {
        state_.orientation += dt * w;
      } else {
        Eigen::Quaternion<Real> q(Eigen::AngleAxis<Real>(dt * w, joint_.axis) * state_.orientation);
        q.normalize();
        state_.orientation = q;
      }
      state_.joint_angle_rad += dt * w;
      state_.centre_m = joint_.point_m + rotation() * (mass_.reference_centre_m - joint_.reference_point_m);
      set_hinge_rate(w);
      return;
    }
    state_.centre_m += dt * state_.velocity_m_s;
    if constexpr (Dim == 2) {
      state_.orientation += dt * state_.angular_momentum_kg_m2_s / mass_.inertia_kg_m2;
    } else {
      const Eigen::Quaternion<Real> q0 = state_.orientation;
      const Eigen::Quaternion<Real> q_half = rotated(q0, angular_velocity(q0), 0.5 * dt);
      state_.orientation = rotated(q0, angular_velocity(q_half), dt);
    }
  }

  /// R: the rotation from the reference orientation.
  [[nodiscard]] MatD rotation() const {
    if constexpr (Dim == 2) {
      const Real c = std::cos(state_.orientation), s = std::sin(state_.orientation);
      MatD R;
      R << c, -s, s, c;
      return R;
    } else {
      return state_.orientation.toRotationMatrix();
    }
  }
  /// omega = I_w^-1 L [rad/s].
  [[nodiscard]] Angular angular_velocity() const { return angular_velocity(state_.orientation); }
  /// x = c + R (X - C_0) for the reference position X.
  [[nodiscard]] VecD position_of(const VecD& X, const MatD& R) const {
    return state_.centre_m + R * (X - mass_.reference_centre_m);
  }
  /// v = V + omega x (x - c) at the current position x.
  [[nodiscard]] VecD velocity_at(const VecD& x, const Angular& omega) const {
    return point_velocity(state_.velocity_m_s, omega, x - state_.centre_m);
  }
  /// V + omega x r.
  static VecD point_velocity(const VecD& V, const Angular& w, const VecD& r) {
    if constexpr (Dim == 2) {
      return V + w * VecD(-r.y(), r.x());
    } else {
      return V + w.cross(r);
    }
  }
  /// Kinetic energy M |V|^2 / 2 + L . omega / 2 [J; 2D: J/m].
  [[nodiscard]] Real kinetic_energy_j() const {
    const Angular w = angular_velocity();
    if constexpr (Dim == 2) {
      return 0.5 * mass_.mass_kg * state_.velocity_m_s.squaredNorm() + 0.5 * state_.angular_momentum_kg_m2_s * w;
    } else {
      return 0.5 * mass_.mass_kg * state_.velocity_m_s.squaredNorm() + 0.5 * state_.angular_momentum_kg_m2_s.dot(w);
    }
  }

  /// r x f: a scalar (z) in 2D, a vector in 3D.
  static Angular cross(const VecD& r, const VecD& f) {
    if constexpr (Dim == 2) {
      return r.x() * f.y() - r.y() * f.x();
    } else {
      return r.cross(f);
    }
  }
  static Angular zero_angular() {
    if constexpr (Dim == 2) {
      return 0.0;
    } else {
      return Vec<3>::Zero();
    }
  }

 private:
  static Orientation identity() {
    if constexpr (Dim == 2) {
      return 0.0;
    } else {
      return Eigen::Quaternion<Real>::Identity();
    }
  }
  static Inertia zero_inertia() {
    if constexpr (Dim == 2) {
      return 0.0;
    } else {
      return Mat<3>::Zero();
    }
  }
  void check() const {
    bool ok = mass_.mass_kg > 0;
    if constexpr (Dim == 2) {
      ok = ok && mass_.inertia_kg_m2 > 0;
    } else {
      ok = ok && mass_.inertia_kg_m2.determinant() > 0;
    }
    if (!ok) throw std::invalid_argument("RigidBody: the mass and the inertia must be positive");
  }
  [[nodiscard]] Angular angular_velocity(const Orientation& q) const {
    if constexpr (Dim == 2) {
      (void)q;
      return state_.angular_momentum_kg_m2_s / mass_.inertia_kg_m2;
    } else {
      const Mat<3> R = q.toRotationMatrix();
      // omega = R I_0^-1 R^T L (I_0 symmetric positive definite: an LDLT solve)
      return R * mass_.inertia_kg_m2.ldlt().solve(R.transpose() * state_.angular_momentum_kg_m2_s);
    }
  }
  /// exp(dt omega / 2) q: q rotated by the angle dt |omega| about omega.
  static Eigen::Quaternion<Real> rotated(const Eigen::Quaternion<Real>& q, const Vec<3>& omega, Real dt) {
    const Real angle = dt * omega.norm();
    if (!(angle > 0)) return q;
    Eigen::Quaternion<Real> r(Eigen::AngleAxis<Real>(angle, omega.normalized()) * q);
    r.normalize();
    return r;
  }

  /// The component of an angular quantity along the hinge's axis (2D: the scalar itself).
  [[nodiscard]] Real along_hinge(const Angular& u) const {
    if constexpr (Dim == 2) {
      return u;
    } else {
      return joint_.axis.dot(u);
    }
  }
  /// The slider's axis in the dimension.
  [[nodiscard]] VecD slider_axis() const { return joint_.axis.template head<Dim>().normalized(); }
  /// Hinge: the state of the rate phi' = w: omega = w a, L = I_w omega, V = omega x (c - P).
  void set_hinge_rate(Real w) {
    const VecD d = state_.centre_m - joint_.point_m;
    if constexpr (Dim == 2) {
      state_.angular_momentum_kg_m2_s = mass_.inertia_kg_m2 * w;
      state_.velocity_m_s = point_velocity(VecD::Zero(), w, d);
    } else {
      const Vec<3> omega = w * joint_.axis;
      const Mat<3> R = rotation();
      state_.angular_momentum_kg_m2_s = R * mass_.inertia_kg_m2 * R.transpose() * omega;
      state_.velocity_m_s = omega.cross(d);
    }
  }

  MassProperties mass_;
  State state_;
  Joint joint_;
  std::array<bool, Dim> locked_translation_{};
  bool locked_rotation_ = false;
  Spring spring_;
  std::vector<Tether> tethers_;
};

}  // namespace mpsfsi
