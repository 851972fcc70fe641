// SPDX-License-Identifier: MIT
// The pair law of particle contact between bodies (issue 19; docs/rigid_bodies.md §contact):
// a Hertz-Mindlin penalty model with restitution damping and Coulomb friction (the "DEM-P" model
// of Chrono, Fleischmann 2015, TR-2015-06; damping after Tsuji, Tanaka & Ishida 1992, Powder Technol.
// 71, 239; tangential spring after Cundall & Strack 1979).
//
// Each particle is a sphere of diameter l0. Two geometries:
//   plane:  a particle a against the surface patch of a face particle b, one with an outward normal n
//           along a lattice axis (a wall's or a rigid or fixed body's face; particle_contact.hpp),
//           a's centre at least l0/2 in front of b's: overlap delta = l0 - (x_a - x_b) . n (the
//           surfaces of both lie l0/2 from their centres), a sphere of radius R* = l0/2 on a plane,
//           weighted by phi = prod_d w(t_d / l0), w the quadratic B-spline (contact_hat), t the offset
//           along the surface in b's lattice frame: the weights of a lattice face sum to 1 at any t,
//           so a particle sliding along a flat wall feels one flat plane, not the bumps of the lattice;
//   sphere: any other pair (elastic particles, edges and corners): delta = l0 - |x_a - x_b|, n along
//           x_a - x_b, R* = l0/4 (two spheres of radius l0/2), phi = 1.
// Normal force on a (along n):
//   F_n = max(0, K delta^{3/2} + C delta^{1/4} (-v_n)),   K = (4/3) E* sqrt(R*) phi,
//   C = alpha(e) sqrt(m_pair K) (Tsuji 1992: a restitution independent of the impact speed),
// v_n = (v_a - v_b) . n, 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b. alpha(e) solves the
// dimensionless contact y'' = -max(0, y^{3/2} + alpha y^{1/4} y'), y(0) = 0, y'(0) = 1 for an exit
// speed e (restitution_damping(), computed here rather than read from a fitted curve).
// m_pair is the pair's share of the effective mass of the two bodies, m* phi / N, m* = M_a M_b /
// (M_a + M_b) (M: a rigid body's mass, an elastic particle's own mass, infinite for a wall) and N the
// sum of phi over all pairs between the two bodies: a face of N contacts then bounces as one Hertz
// contact of stiffness N K with the set restitution.
// Tangential force: a spring on the tangential displacement xi (kept per pair, xi += v_t dt,
// projected on the tangent plane) with Mindlin's stiffness k_t = 8 G* sqrt(R* delta) phi,
// 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b, and a damper alpha sqrt(m_pair k_t):
//   F_t = -k_t xi - gamma_t v_t,   capped at mu F_n (slip: xi is reset so that k_t |xi| = mu F_n).
// The plane's elastic force derives from the potential U = 2/5 K delta^{5/2} (K with phi), so it has
// a part along the surface where phi varies, -2/5 K0 delta^{5/2} grad phi (K0 = K / phi; it cancels
// over a flat face, where the weights sum to 1), and the plane side takes the force at the other
// particle's centre (the torque (x_a - x_b) x (-F) about its own): the law is then conservative for
// a rotating body too, and the pair keeps angular momentum.
// The force on b is -(F_n n + F_t): every pair acts on both particles, equal and opposite.
// 2D: a particle is a slab of spheres one l0 thick, so the forces are per metre of span (K / l0).
#pragma once

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpsfsi {

/// Contact of the scene (one set of pair properties for every pair of bodies).
struct ContactParams {
  Real restitution = 0.5;           ///< e of a normal impact, in (0, 1]
  Real friction_coefficient = 0.0;  ///< Coulomb mu (0: frictionless)
  /// The contact's step limit: dt <= t_c / steps_per_contact with t_c Hertz's contact time of the
  /// lightest particle at the fastest approach (contact_stable_dt).
  Real steps_per_contact = 40;
  friend bool operator==(const ContactParams&, const ContactParams&) = default;
  void validate() const {
    if (!(restitution > 0 && restitution <= 1))
      throw std::invalid_argument("contact restitution must lie in (0, 1], got " + std::to_string(restitution));
    if (!(friction_coefficient >= 0))
      throw std::invalid_argument("contact friction coefficient must be >= 0");
    if (!(steps_per_contact >= 5)) throw std::invalid_argument("contact steps_per_contact must be >= 5");
  }
};

/// Elastic constants a body brings to its contacts.
struct ContactMaterial {
  Real youngs_modulus_pa = 0;
  Real poisson_ratio = 0;
  friend bool operator==(const ContactMaterial&, const ContactMaterial&) = default;
};

/// E* = 1 / ((1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b) [Pa].
inline Real effective_youngs_modulus_pa(const ContactMaterial& a, const ContactMaterial& b) {
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus_pa +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus_pa);
}
/// G* = 1 / ((2 - nu_a)/G_a + (2 - nu_b)/G_b), G = E / (2 (1 + nu)) [Pa].
inline Real effective_shear_modulus_pa(const ContactMaterial& a, const ContactMaterial& b) {
  const Real Ga = a.youngs_modulus_pa / (2 * (1 + a.poisson_ratio));
  const Real Gb = b.youngs_modulus_pa / (2 * (1 + b.poisson_ratio));
  return 1.0 / ((2 - a.poisson_ratio) / Ga + (2 - b.poisson_ratio) / Gb);
}

/// e of the dimensionless contact y'' = -max(0, y^{3/2} + alpha y^{1/4} y') from y = 0, y' = 1: the
/// exit speed |y'| once the force has vanished (classical RK4, step 1e-3 of the contact time ~3.2).
inline Real restitution_of_damping(Real alpha) {
  auto acc = [alpha](Real y, Real v) {
    const Real yy = std::max(y, Real(0));
    return -std::max(Real(0), yy * std::sqrt(yy) + alpha * std::sqrt(std::sqrt(yy)) * v);
  };
  Real y = 0, v = 1;
  const Real h = 1e-3;
  for (int s = 0; s < 1000000; ++s) {
    const Real k1y = v, k1v = acc(y, v);
    const Real k2y = v + 0.5 * h * k1v, k2v = acc(y + 0.5 * h * k1y, v + 0.5 * h * k1v);
    const Real k3y = v + 0.5 * h * k2v, k3v = acc(y + 0.5 * h * k2y, v + 0.5 * h * k2v);
    const Real k4y = v + h * k3v, k4v = acc(y + h * k3y, v + h * k3v);
    y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // released: moving apart with no force left (the elastic part falls faster than the damping)
    if (v < 0 && (y <= 0 || acc(y, v) == 0)) return -v;
  }
  return 0;
}

/// alpha with restitution_of_damping(alpha) = e (bisection; 0 for e = 1).
inline Real restitution_damping(Real e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution must lie in (0, 1]");
  if (e >= 1) return 0;
  Real lo = 0, hi = 1;
  while (restitution_of_damping(hi) > e) hi *= 2;
  for (int k = 0; k < 60 && hi - lo > 1e-12 * hi; ++k) {
    const Real mid = 0.5 * (lo + hi);
    (restitution_of_damping(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Hertz's contact time of a sphere-plane contact without damping: t_c = 3.2184 (m / K)^{2/5} v^{-1/5}
/// for F = K delta^{3/2} (= 2.868 (m^2 / (R* E*^2 v))^{1/5} with K = 4/3 E* sqrt(R*)) [s].
inline Real hertz_contact_time_s(Real mass_kg, Real K, Real speed_m_s) {
  return 3.21838 * std::pow(mass_kg / K, 0.4) * std::pow(speed_m_s, -0.2);
}
/// Hertz's peak force of that impact, K delta_max^{3/2} with delta_max = (5 m v^2 / (4 K))^{2/5} [N].
inline Real hertz_peak_force_n(Real mass_kg, Real K, Real speed_m_s) {
  const Real d = std::pow(1.25 * mass_kg * speed_m_s * speed_m_s / K, 0.4);
  return K * d * std::sqrt(d);
}

/// The weight of one lattice patch along one axis: the quadratic B-spline of s (in l0), 3/4 - s^2 for
/// |s| <= 1/2, (3/2 - |s|)^2 / 2 up to |s| = 3/2, and its derivative. The weights of the patches k l0
/// apart sum to 1 at any s and reproduce s itself (sum_k k w(s - k) = s): the patches' forces act
/// where the particle is, so a flat face gives no torque; the slope is continuous and vanishes at the
/// edge (a hat's would jump there, and a pair at the edge of its patch would feel a tangential force
/// for nothing).
inline Real contact_hat(Real s) {
  const Real a = std::abs(s);
  if (a <= 0.5) return 0.75 - a * a;
  if (a < 1.5) return 0.5 * (1.5 - a) * (1.5 - a);
  return 0;
}
inline Real contact_hat_slope(Real s) {
  const Real a = std::abs(s), sg = s < 0 ? -1 : 1;
  if (a <= 0.5) return -2 * s;
  if (a < 1.5) return -sg * (1.5 - a);
  return 0;
}
/// How far along a face a patch's weight reaches [l0].
inline constexpr Real kContactPatchReach = 1.5;

/// One pair's normal and tangential law (the file's comment), for a geometry already known.
struct ContactPairInput {
  Real overlap_m = 0;         ///< delta > 0
  Real stiffness = 0;         ///< K = 4/3 E* sqrt(R*) phi (2D: / l0) [N / m^{3/2}; 2D: per metre]
  Real shear_stiffness = 0;   ///< 8 G* sqrt(R*) phi (2D: / l0), so that k_t = this sqrt(delta)
  Real pair_mass_kg = 0;      ///< m_pair
  Real alpha = 0;             ///< restitution_damping(e)
  Real friction = 0;          ///< mu
};
struct ContactPairForce {
  Real normal_n = 0;          ///< F_n >= 0 (along n, on a)
  Real elastic_energy_j = 0;  ///< 2/5 K delta^{5/2} + k_t |xi|^2 / 2
  bool slipping = false;
};

/// F_n and F_t on a for the normal approach speed -v_n, tangential velocity v_t and the stored
/// tangential displacement xi (updated in place on slip); f_t receives F_t.
template <int Dim>
inline ContactPairForce contact_pair_force(const ContactPairInput& in, Real v_n, const Vec<Dim>& v_t, Vec<Dim>& xi,
                                           Vec<Dim>& f_t) {
  ContactPairForce out;
  const Real d = in.overlap_m, sd = std::sqrt(d);
  const Real elastic = in.stiffness * d * sd;
  const Real C = in.alpha * std::sqrt(in.pair_mass_kg * in.stiffness);
  out.normal_n = std::max(Real(0), elastic - C * std::sqrt(sd) * v_n);
  out.elastic_energy_j = 0.4 * elastic * d;
  f_t = Vec<Dim>::Zero();
  if (in.friction <= 0 || out.normal_n <= 0) {
    xi = Vec<Dim>::Zero();
    return out;
  }
  const Real kt = in.shear_stiffness * sd;
  const Real gt = in.alpha * std::sqrt(in.pair_mass_kg * kt);
  f_t = -kt * xi - gt * v_t;
  const Real cap = in.friction * out.normal_n, ft = f_t.norm();
  if (ft > cap) {  // slip: the force on the Coulomb cone, the spring holding what the cone allows
    f_t *= cap / ft;
    xi = -(f_t + gt * v_t) / kt;
    out.slipping = true;
  }
  out.elastic_energy_j += 0.5 * kt * xi.squaredNorm();
  return out;
}

}  // namespace mpsfsi
