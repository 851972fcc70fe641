// SPDX-License-Identifier: MIT
// Force probe kinds: the fluid pressure force on a wall or solid body, and its time integral.
#pragma once

#include "core/lattice.hpp"
#include "core/mps_operators.hpp"
#include "interface/coupling_force.hpp"
#include "run/probe_kinds/probe_kind.hpp"

#include <cmath>
#include <stdexcept>

namespace mpsfsi::probe_kinds {

/// The fluid pressure force on the probe's body (force and impulse). On a solid body with the
/// coupling on: the coupling force F_C actually applied to it in the last step, the sum of the
/// solid's field "solid_external_force" over the body (src/interface/coupling_force.hpp: the pair
/// sum evaluated once in the corrector). Otherwise the same pair sum at the current state,
/// fluid_pressure_force_on_body (src/interface/coupling_force.hpp): over fluid particles i and body
/// particles j (wall, dummy, solid) of V_i (d/n0) (p_i + p_j) r_ij w_ij / r^2 with the gradient
/// kernel, the antisymmetric pair form whose lattice sum is exactly p A for a uniform p.
/// With probe.mirror = "x" the body is the half of a mirror-symmetric one: the whole body feels
/// twice the force along the plane and none across it.
template <int Dim>
class BodyForce {
 public:
  explicit BodyForce(const ProbeSetup<Dim>& s)
      : body_(s.body), solid_body_(s.solid_body), mirror_x_(s.spec.mirror == "x"),
        volume_(particle_volume<Dim>(s.scene.particle_spacing_m)),
        weight_{s.scene.mps.weight, s.scene.mps.re_gradient_l0 * s.scene.particle_spacing_m},
        n0_(lattice_reference_density<Dim>(s.scene.particle_spacing_m, weight_).n0), periodic_(s.periodic) {}
  void bind(const ParticleSystem<Dim>& ps) {
    external_force_ = solid_body_ && ps.fields().find("solid_external_force") >= 0
                          ? ps.fields().template handle<Vec<Dim>>("solid_external_force")
                          : FieldHandle<Vec<Dim>>{};
  }
  [[nodiscard]] Vec<Dim> operator()(const ParticleSystem<Dim>& ps) const { return mirrored(unmirrored(ps)); }

 private:
  [[nodiscard]] Vec<Dim> unmirrored(const ParticleSystem<Dim>& ps) const {
    const auto b = ps[ps.body];
    if (external_force_.valid()) {
      const auto f = ps[external_force_];
      const Range solid = ps.range(Kind::Solid);
      return reduce_sum<Vec<Dim>>(solid.begin, solid.end, Vec<Dim>::Zero(),
                                  [&](Index i) -> Vec<Dim> { return b[i] == body_ ? f[i] : Vec<Dim>::Zero(); });
    }
    const Range fluid = ps.range(Kind::Fluid);
    std::vector<Index> particles;  // the body's (wall, dummy or solid)
    for (Index i = 0; i < ps.size(); ++i)
      if (!fluid.contains(i) && b[i] == body_) particles.push_back(i);
    return fluid_pressure_force_on_body<Dim>(ps[ps.position], ps[ps.pressure], fluid, particles, volume_, weight_, n0_,
                                             periodic_);
  }
  [[nodiscard]] Vec<Dim> mirrored(Vec<Dim> f) const {
    if (mirror_x_) {
      f *= 2;
      f[0] = 0;
    }
    return f;
  }

  std::int32_t body_ = -1;
  bool solid_body_ = false;
  bool mirror_x_ = false;
  Real volume_ = 0;  ///< V_i = l0^d
  Weight weight_;    ///< gradient kernel of the scene
  Real n0_ = 1;      ///< its lattice n0
  PeriodicAxes periodic_;  ///< the pairs through the nearest periodic image
  FieldHandle<Vec<Dim>> external_force_;  ///< F_C of a solid body (valid with the solid model)
};

/// Base of the force kinds: a probe on a wall or solid body (required), with its BodyForce.
template <int Dim>
class BodyForceProbe : public ProbeKind<Dim> {
 public:
  void bind(const ParticleSystem<Dim>& ps) override { force_.bind(ps); }

 protected:
  BodyForceProbe(const ProbeSetup<Dim>& s, std::string unit) : ProbeKind<Dim>(s.with_body(), std::move(unit), true), force_(s) {}
  BodyForce<Dim> force_;
};

/// force: fluid pressure force on a wall or solid body (BodyForce), one column per component
/// (NAME_x, NAME_y[, NAME_z]) [N/m in 2D, N in 3D].
template <int Dim>
class ForceProbe final : public BodyForceProbe<Dim> {
 public:
  explicit ForceProbe(const ProbeSetup<Dim>& s) : BodyForceProbe<Dim>(s, Dim == 2 ? "N/m" : "N") {}
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const Vec<Dim> f = this->force_(ps);
    for (int d = 0; d < Dim; ++d) out.push_back(f[d]);
  }
};

/// impulse: sum over steps of force dt (accumulate(), called after every step), one column per
/// component [N s/m in 2D, N s in 3D]; on a solid body cheap (the F_C sum), on a wall body it
/// rebuilds a cell list every step. Its running sum is checkpointed as probe_impulse.NAME.d.
template <int Dim>
class ImpulseProbe final : public BodyForceProbe<Dim> {
 public:
  explicit ImpulseProbe(const ProbeSetup<Dim>& s) : BodyForceProbe<Dim>(s, Dim == 2 ? "N s/m" : "N s") {}
  [[nodiscard]] ProbeNeeds needs() const override { return {.accumulator = true}; }
  void sample(const ParticleSystem<Dim>&, Real, std::vector<Real>& out) const override {
    for (int d = 0; d < Dim; ++d) out.push_back(impulse_[d]);
  }
  void accumulate(const ParticleSystem<Dim>& ps, Real dt_s) override { impulse_ += this->force_(ps) * dt_s; }
  void save_state(std::map<std::string, Real>& out) const override {
    for (int d = 0; d < Dim; ++d) out[key(d)] = impulse_[d];
  }
  void restore_state(const std::map<std::string, Real>& values) override {
    for (int d = 0; d < Dim; ++d) {
      const auto it = values.find(key(d));
      if (it == values.end())
        throw std::runtime_error("checkpoint lacks the running sum of impulse probe '" + this->spec_.name + "'");
      impulse_[d] = it->second;
    }
  }

 private:
  [[nodiscard]] std::string key(int d) const { return "probe_impulse." + this->spec_.name + "." + std::to_string(d); }
  Vec<Dim> impulse_ = Vec<Dim>::Zero();  ///< the running integral
};

}  // namespace mpsfsi::probe_kinds
