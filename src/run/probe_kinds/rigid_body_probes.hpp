// SPDX-License-Identifier: MIT
// The rigid_body probe kind: the motion of a solid body as a whole (issue 19; docs/rigid_bodies.md).
#pragma once

#include "run/probe_kinds/probe_kind.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace mpsfsi::probe_kinds {

/// rigid_body: the rigid motion of the solid body named by probe.body, from its particles (every
/// particle of a body has the same mass): with r0 = X - <X> (reference) and r = x - <x> (current),
/// - centre c = <x> [m]: NAME_x, NAME_y[, NAME_z];
/// - orientation: 2D the angle theta = atan2(sum r0 x r, sum r0 . r) in (-pi, pi] [rad]: NAME_angle;
///   3D the rotation vector (axis times angle) of R = H S^-1, H = sum r r0^T, S = sum r0 r0^T [rad]:
///   NAME_rot_x, NAME_rot_y, NAME_rot_z (both exact for a rigid motion; for an elastic body the
///   best fit in the least-squares sense, not orthogonalised);
/// - velocity V = <v> [m/s]: NAME_vx, NAME_vy[, NAME_vz];
/// - angular velocity omega from sum r x v = J omega, J = sum (|r|^2 1 - r r^T) [rad/s]: NAME_omega
///   (2D, about z) or NAME_omega_x, NAME_omega_y, NAME_omega_z;
/// - the torque of the external (fluid) force about c, sum r x f_ext [N m; 2D N m/m]: NAME_torque or
///   NAME_torque_x, _y, _z (the force itself is the force probe).
/// position_m and radius_m are not used.
template <int Dim>
class RigidBodyProbe final : public ProbeKind<Dim> {
 public:
  explicit RigidBodyProbe(const ProbeSetup<Dim>& s) : ProbeKind<Dim>(s.with_body(), "") {
    if (!s.solid_body) throw std::invalid_argument("probe '" + s.spec.name + "': rigid_body needs a solid body");
  }
  [[nodiscard]] ProbeNeeds needs() const override { return {.solid_model = true}; }
  [[nodiscard]] std::vector<ProbeTable::Column> columns() const override {
    const std::string& n = this->spec_.name;
    static constexpr const char* axis[] = {"_x", "_y", "_z"};
    std::vector<ProbeTable::Column> c;
    for (int d = 0; d < Dim; ++d) c.push_back({n + axis[d], "m"});
    if constexpr (Dim == 2) {
      c.push_back({n + "_angle", "rad"});
    } else {
      for (int d = 0; d < 3; ++d) c.push_back({n + "_rot" + axis[d], "rad"});
    }
    for (int d = 0; d < Dim; ++d) c.push_back({n + "_v" + std::string(axis[d] + 1), "m/s"});
    if constexpr (Dim == 2) {
      c.push_back({n + "_omega", "rad/s"});
      c.push_back({n + "_torque", "N m/m"});
    } else {
      for (int d = 0; d < 3; ++d) c.push_back({n + "_omega" + axis[d], "rad/s"});
      for (int d = 0; d < 3; ++d) c.push_back({n + "_torque" + axis[d], "N m"});
    }
    return c;
  }
  void bind(const ParticleSystem<Dim>& ps) override {
    auto find = [&](const char* name) {
      return ps.fields().find(name) >= 0 ? ps.fields().template handle<Vec<Dim>>(name) : FieldHandle<Vec<Dim>>{};
    };
    reference_ = find("solid_reference_position");
    external_force_ = find("solid_external_force");
  }
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const Range s = ps.range(Kind::Solid);
    const auto b = ps[ps.body];
    const auto x = ps[ps.position];
    const auto v = ps[ps.velocity];
    Vec<Dim> X0 = Vec<Dim>::Zero(), c = Vec<Dim>::Zero(), V = Vec<Dim>::Zero();
    Index n = 0;
    const bool have_X = reference_.valid();
    for (Index i = s.begin; i < s.end; ++i) {
      if (b[i] != this->body_) continue;
      if (have_X) X0 += ps[reference_][i];
      c += x[i];
      V += v[i];
      ++n;
    }
    if (n == 0) {
      out.insert(out.end(), columns().size(), 0.0);
      return;
    }
    X0 /= static_cast<Real>(n);
    c /= static_cast<Real>(n);
    V /= static_cast<Real>(n);
    Mat<Dim> H = Mat<Dim>::Zero(), S = Mat<Dim>::Zero();
    Mat<3> J = Mat<3>::Zero();
    Vec<3> Lr = Vec<3>::Zero(), T = Vec<3>::Zero();
    for (Index i = s.begin; i < s.end; ++i) {
      if (b[i] != this->body_) continue;
      const Vec<Dim> r = x[i] - c;
      const Vec<Dim> r0 = have_X ? Vec<Dim>(ps[reference_][i] - X0) : r;
      H += r * r0.transpose();
      S += r0 * r0.transpose();
      Vec<3> r3 = Vec<3>::Zero(), v3 = Vec<3>::Zero(), f3 = Vec<3>::Zero();
      r3.template head<Dim>() = r;
      v3.template head<Dim>() = v[i];
      if (external_force_.valid()) f3.template head<Dim>() = ps[external_force_][i];
      J += r3.squaredNorm() * Mat<3>::Identity() - r3 * r3.transpose();
      Lr += r3.cross(v3);
      T += r3.cross(f3);
    }
    for (int d = 0; d < Dim; ++d) out.push_back(c[d]);
    if constexpr (Dim == 2) {
      // sum r0 x r and sum r0 . r from H = sum r r0^T
      out.push_back(std::atan2(H(1, 0) - H(0, 1), H(0, 0) + H(1, 1)));
    } else {
      const Mat<3> R = H * S.inverse();
      const Eigen::AngleAxis<Real> aa(Eigen::Quaternion<Real>(R).normalized());
      const Vec<3> rot = aa.angle() * aa.axis();
      for (int d = 0; d < 3; ++d) out.push_back(rot[d]);
    }
    for (int d = 0; d < Dim; ++d) out.push_back(V[d]);
    if constexpr (Dim == 2) {
      out.push_back(J(2, 2) > 0 ? Lr.z() / J(2, 2) : 0.0);
      out.push_back(T.z());
    } else {
      const Vec<3> w = J.determinant() > 0 ? Vec<3>(J.ldlt().solve(Lr)) : Vec<3>::Zero();
      for (int d = 0; d < 3; ++d) out.push_back(w[d]);
      for (int d = 0; d < 3; ++d) out.push_back(T[d]);
    }
  }

 private:
  FieldHandle<Vec<Dim>> reference_, external_force_;
};

}  // namespace mpsfsi::probe_kinds
