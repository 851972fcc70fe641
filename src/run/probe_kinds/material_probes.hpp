// SPDX-License-Identifier: MIT
// Probe kinds at a material point of the solid (MaterialPoint: the solid particles whose reference
// position lies within radius_m of position_m, of probe.body where one is named): displacement,
// deflection and strain.
#pragma once

#include "run/build_particles.hpp"
#include "run/probe_kinds/probe_kind.hpp"

#include <stdexcept>

namespace mpsfsi::probe_kinds {

/// Base of the material-point kinds: the point, bound to the solid's reference positions.
template <int Dim>
class MaterialPointProbe : public ProbeKind<Dim> {
 public:
  [[nodiscard]] ProbeNeeds needs() const override { return {.solid_model = true}; }
  void bind(const ParticleSystem<Dim>& ps) override { point_.bind(ps); }
  [[nodiscard]] bool misses_material_point(const ParticleSystem<Dim>& ps) const override {
    return point_.displacement(ps).second == 0;
  }

 protected:
  MaterialPointProbe(const ProbeSetup<Dim>& s, std::string unit, bool per_component = false)
      : ProbeKind<Dim>(s, std::move(unit), per_component), point_(s.position, s.radius, s.body, s.periodic) {}
  MaterialPoint<Dim> point_;
};

/// The probe's direction, normalised (deflection, strain).
template <int Dim>
Vec<Dim> unit_direction(const ProbeSpec& spec) {
  Vec<Dim> n = to_vec<Dim>(spec.direction);
  if (!(n.norm() > 0)) throw std::invalid_argument("probe '" + spec.name + "': direction is zero");
  n.normalize();
  return n;
}

/// displacement: mean displacement x - X of the solid particles whose reference position X lies
/// within radius_m of the probe point (a material point), one column per component [m].
template <int Dim>
class DisplacementProbe final : public MaterialPointProbe<Dim> {
 public:
  explicit DisplacementProbe(const ProbeSetup<Dim>& s) : MaterialPointProbe<Dim>(s, "m", true) {}
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const Vec<Dim> d_m = this->point_.displacement(ps).first;
    for (int d = 0; d < Dim; ++d) out.push_back(d_m[d]);
  }
};

/// deflection: (mean displacement - rigid_velocity_m_s t) . direction of the displacement particles
/// (the material point less the prescribed rigid motion, along the unit direction) [m].
template <int Dim>
class DeflectionProbe final : public MaterialPointProbe<Dim> {
 public:
  explicit DeflectionProbe(const ProbeSetup<Dim>& s)
      : MaterialPointProbe<Dim>(s, "m"), direction_(unit_direction<Dim>(s.spec)),
        rigid_velocity_(to_vec<Dim>(s.spec.rigid_velocity_m_s)) {}
  void sample(const ParticleSystem<Dim>& ps, Real time_s, std::vector<Real>& out) const override {
    const auto [d_m, n] = this->point_.displacement(ps);
    out.push_back(n > 0 ? (d_m - rigid_velocity_ * time_s).dot(direction_) : 0.0);
  }

 private:
  Vec<Dim> direction_;
  Vec<Dim> rigid_velocity_;
};

/// strain: mean of direction . E . direction over the particles of the material point, E the
/// Green-Lagrange strain (F^T F - I)/2 of the solid's output field "green_lagrange_strain" (updated
/// before sampling: needs().strain_output) [1].
template <int Dim>
class StrainProbe final : public MaterialPointProbe<Dim> {
 public:
  explicit StrainProbe(const ProbeSetup<Dim>& s) : MaterialPointProbe<Dim>(s, "1"), direction_(unit_direction<Dim>(s.spec)) {}
  [[nodiscard]] ProbeNeeds needs() const override { return {.solid_model = true, .strain_output = true}; }
  void bind(const ParticleSystem<Dim>& ps) override {
    MaterialPointProbe<Dim>::bind(ps);
    strain_ = ps.fields().find("green_lagrange_strain") >= 0 ? ps.fields().template handle<Mat<Dim>>("green_lagrange_strain")
                                                             : FieldHandle<Mat<Dim>>{};
  }
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    SumCount acc = SumCount::Zero();
    if (strain_.valid() && this->point_.reference().valid()) {
      const auto E = ps[strain_];
      const auto X = ps[this->point_.reference()];
      const auto body = ps[ps.body];
      const Range solid = ps.range(Kind::Solid);
      acc = reduce_sum<SumCount>(solid.begin, solid.end, SumCount::Zero(), [&](Index i) -> SumCount {
        return this->point_.contains(body[i], X[i]) ? SumCount(direction_.dot(E[i] * direction_), 1.0) : SumCount::Zero();
      });
    }
    out.push_back(acc[1] > 0 ? acc[0] / acc[1] : 0.0);
  }

 private:
  Vec<Dim> direction_;
  FieldHandle<Mat<Dim>> strain_;
};

}  // namespace mpsfsi::probe_kinds
