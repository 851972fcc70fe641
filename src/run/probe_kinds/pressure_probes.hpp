// SPDX-License-Identifier: MIT
// Pressure probe kinds: pressure at a fixed point, pressure at a point attached to a solid body,
// and max_pressure over a body's wetted surface.
#pragma once

#include "fluid/ppe_role.hpp"
#include "run/probe_kinds/probe_kind.hpp"

#include <cmath>
#include <limits>
#include <span>

namespace mpsfsi::probe_kinds {

/// The wet particles of a solid body: PPE role Boundary (the interface rows) or Surface, from the
/// fluid's "ppe_role" field (none without the fluid model).
template <int Dim>
class WetSurface {
 public:
  void bind(const ParticleSystem<Dim>& ps) {
    role_ = ps.fields().find("ppe_role") >= 0 ? ps.fields().template handle<std::uint8_t>("ppe_role")
                                              : FieldHandle<std::uint8_t>{};
  }
  struct View {
    std::span<const std::int32_t> body;
    std::span<const std::uint8_t> role;  ///< empty without the fluid model
    /// Particle i of body b is wet (boundary_only: an interface particle, role Boundary).
    [[nodiscard]] bool wet(Index i, std::int32_t b, bool boundary_only) const {
      if (role.empty() || body[i] != b) return false;
      const auto r = static_cast<PpeRole>(role[i]);
      return r == PpeRole::Boundary || (!boundary_only && r == PpeRole::Surface);
    }
  };
  [[nodiscard]] View view(const ParticleSystem<Dim>& ps) const {
    return {ps[ps.body], role_.valid() ? ps[role_] : std::span<const std::uint8_t>{}};
  }

 private:
  FieldHandle<std::uint8_t> role_;
};

/// pressure: mean pressure of the fluid and wall particles within radius_m of the probe point
/// (sensors average over an area; radius 0 means 1.5 l0); a probe with nobody in range reads 0 (a
/// dry sensor) [Pa].
template <int Dim>
class PressureProbe final : public ProbeKind<Dim> {
 public:
  explicit PressureProbe(const ProbeSetup<Dim>& s) : ProbeKind<Dim>(s, "Pa") {}
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const auto x = ps[ps.position];
    const auto p = ps[ps.pressure];
    // One reduction per range accumulates (sum of p, count) together.
    SumCount acc = SumCount::Zero();
    for (Range r : {ps.range(Kind::Fluid), ps.range(Kind::Wall)})
      acc += reduce_sum<SumCount>(r.begin, r.end, SumCount::Zero(), [&](Index i) -> SumCount {
        return this->near(x[i]) ? SumCount(p[i], 1.0) : SumCount::Zero();
      });
    out.push_back(acc[1] > 0 ? acc[0] / acc[1] : 0.0);
  }
};

/// pressure on a solid body (probe.body given): position_m is a reference position on the body; the
/// probe point moves with the mean displacement of the body's particles within radius_m of it, and
/// the mean is taken over fluid particles and the body's wet particles (PPE role Boundary or
/// Surface) within radius_m of the moved point [Pa].
template <int Dim>
class AttachedPressureProbe final : public ProbeKind<Dim> {
 public:
  explicit AttachedPressureProbe(const ProbeSetup<Dim>& s)
      : ProbeKind<Dim>(s, "Pa"), point_(s.position, s.radius, s.body, s.periodic) {}
  void bind(const ParticleSystem<Dim>& ps) override {
    point_.bind(ps);
    surface_.bind(ps);
  }
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const auto x = ps[ps.position];
    const auto p = ps[ps.pressure];
    const Range fluid = ps.range(Kind::Fluid), solid = ps.range(Kind::Solid);
    const Vec<Dim> at = this->position_ + point_.displacement(ps).first;
    const Real r2 = this->radius2();
    const auto surface = surface_.view(ps);
    auto near_at = [&](Index i) { return (x[i] - at).squaredNorm() < r2; };
    SumCount acc = reduce_sum<SumCount>(fluid.begin, fluid.end, SumCount::Zero(), [&](Index i) -> SumCount {
      return near_at(i) ? SumCount(p[i], 1.0) : SumCount::Zero();
    });
    acc += reduce_sum<SumCount>(solid.begin, solid.end, SumCount::Zero(), [&](Index i) -> SumCount {
      return near_at(i) && surface.wet(i, this->body_, false) ? SumCount(p[i], 1.0) : SumCount::Zero();
    });
    out.push_back(acc[1] > 0 ? acc[0] / acc[1] : 0.0);
  }
  [[nodiscard]] bool misses_material_point(const ParticleSystem<Dim>& ps) const override {
    return point_.displacement(ps).second == 0;
  }

 private:
  MaterialPoint<Dim> point_;
  WetSurface<Dim> surface_;
};

/// max_pressure: max over the body's interface particles (PPE role Boundary) of the mean pressure of
/// its wet particles within radius_m of it (a sensor-sized mean, not a single particle); 0 while the
/// body is dry [Pa].
template <int Dim>
class MaxPressureProbe final : public ProbeKind<Dim> {
 public:
  explicit MaxPressureProbe(const ProbeSetup<Dim>& s) : ProbeKind<Dim>(s.with_body(), "Pa") {}
  void bind(const ParticleSystem<Dim>& ps) override { surface_.bind(ps); }
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const auto x = ps[ps.position];
    const auto p = ps[ps.pressure];
    const Range solid = ps.range(Kind::Solid);
    const auto surface = surface_.view(ps);
    std::vector<Index> wet_all, rows;
    for (Index i = solid.begin; i < solid.end; ++i) {
      if (!surface.wet(i, this->body_, false)) continue;
      wet_all.push_back(i);
      if (surface.wet(i, this->body_, true)) rows.push_back(i);
    }
    const Real r2 = this->radius2();
    const Real lowest = -std::numeric_limits<Real>::infinity();
    const Real pmax = reduce_max(0, static_cast<Index>(rows.size()), [&](Index k) -> Real {
      const Index i = rows[static_cast<std::size_t>(k)];
      Real sum = 0, count = 0;
      for (const Index j : wet_all)
        if (this->separation(x[i], x[j]).squaredNorm() < r2) {
          sum += p[j];
          count += 1;
        }
      return sum / count;
    }, lowest);
    out.push_back(std::isfinite(pmax) ? pmax : 0.0);
  }

 private:
  WetSurface<Dim> surface_;
};

/// pressure: at a fixed point, or attached to the solid body probe.body names.
template <int Dim>
std::unique_ptr<ProbeKind<Dim>> make_pressure_probe(const ProbeSetup<Dim>& s) {
  if (s.body >= 0) return std::make_unique<AttachedPressureProbe<Dim>>(s);
  return std::make_unique<PressureProbe<Dim>>(s);
}

}  // namespace mpsfsi::probe_kinds
