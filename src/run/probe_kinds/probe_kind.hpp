// SPDX-License-Identifier: MIT
// A probe kind: one quantity sampled into probes.csv (ProbeSampler, src/run/probes.hpp, holds one
// kind object per [[probe]] of the scene). Each kind is a small class in a header of this folder:
// its columns (the unit it gives the ProbeKind constructor), what it needs (ProbeNeeds), a bind
// step that resolves the typed handles of the model fields it reads once, sample(), and for an
// integrating kind accumulate() and its saved state. The one table, probe_kind_table.cpp (the one
// file that includes the kind headers), creates them by name.
//
// Adding a probe kind (kinetic_energy.hpp is the worked example):
//   1. src/run/probe_kinds/NAME.hpp: the class, derived from ProbeKind<Dim> and constructed from a
//      ProbeSetup<Dim> (passing its unit on; throwing std::invalid_argument for a probe it cannot
//      sample), its doc comment giving the formula and unit;
//   2. probe_kind_table.cpp: its #include and one row {"NAME", make<NameProbe<Dim>, Dim>};
//   3. src/scene/scene_schema.cpp: "NAME" among the choices of probe.quantity and a sentence in its
//      doc (then regenerate the key table of docs/scenes.md: MPSFSI_UPDATE_DOCS=1 ./unit_scene, and
//      the list of expected names in tests/unit/scene/bad/unknown_probe_quantity.toml).
// A kind with its own rules on probe.body or another key also adds them to the checks of
// src/scene/scene_parser.cpp.
#pragma once

#include "core/parallel.hpp"
#include "core/periodic_axes.hpp"
#include "core/particles.hpp"
#include "io/probe_writer.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mpsfsi {

/// What a probe kind needs of the run around it.
struct ProbeNeeds {
  bool solid_model = false;    ///< reads the solid model's fields: a scene without a solid body cannot run it
  bool strain_output = false;  ///< reads "green_lagrange_strain": update the solid's output fields before sample()
  bool accumulator = false;    ///< integrates over the steps: accumulate() after every step, state saved in checkpoints
};

/// What a kind is built from: the scene, its [[probe]] and the values the sampler derives from it.
template <int Dim>
struct ProbeSetup {
  const Scene& scene;
  const ProbeSpec& spec;
  Vec<Dim> position;        ///< spec.position_m
  Real radius = 0;          ///< spec.radius_m, or 1.5 l0 where it is 0
  std::int32_t body = -1;   ///< index of spec.body in scene.bodies; -1 where none is named
  bool solid_body = false;  ///< that body is a solid body
  PeriodicAxes periodic{};  ///< the domain's periodic axes: distances to the probe through the nearest image

  /// For the kinds that act on a body (force, impulse, max_pressure): itself, or throws where no
  /// body is named.
  [[nodiscard]] const ProbeSetup& with_body() const {
    if (body < 0) throw std::invalid_argument("probe '" + spec.name + "': no body named '" + spec.body + "'");
    return *this;
  }
};

/// One column per component: NAME_x, NAME_y[, NAME_z].
inline std::vector<ProbeTable::Column> component_columns(const std::string& name, const std::string& unit, int dim) {
  static constexpr const char* axis[] = {"_x", "_y", "_z"};
  std::vector<ProbeTable::Column> cols;
  for (int d = 0; d < dim; ++d) cols.push_back({name + axis[d], unit});
  return cols;
}

/// One probe of the scene: the base of every kind (see the top of this file).
template <int Dim>
class ProbeKind {
 public:
  virtual ~ProbeKind() = default;
  ProbeKind(const ProbeKind&) = delete;
  ProbeKind& operator=(const ProbeKind&) = delete;

  [[nodiscard]] const ProbeSpec& spec() const { return spec_; }
  /// Its columns of probes.csv (name, SI unit), in the order sample() appends the values: NAME, or
  /// one per component NAME_x, NAME_y[, NAME_z], in the unit its constructor gave.
  [[nodiscard]] virtual std::vector<ProbeTable::Column> columns() const {
    if (per_component_) return component_columns(spec_.name, unit_, Dim);
    return {{spec_.name, unit_}};
  }
  [[nodiscard]] virtual ProbeNeeds needs() const { return {}; }
  /// Resolves the typed handles of the model fields it reads, once, after the models registered
  /// them (a field that is not registered stays an invalid handle: the kind reads 0 or falls back).
  virtual void bind(const ParticleSystem<Dim>& ps) { (void)ps; }
  /// Appends one value per column at simulated time time_s.
  virtual void sample(const ParticleSystem<Dim>& ps, Real time_s, std::vector<Real>& out) const = 0;
  /// needs().accumulator: after every step of dt_s.
  virtual void accumulate(const ParticleSystem<Dim>& ps, Real dt_s) {
    (void)ps;
    (void)dt_s;
  }
  /// needs().accumulator: the running state (key -> value) for checkpoints, and back.
  virtual void save_state(std::map<std::string, Real>& out) const { (void)out; }
  virtual void restore_state(const std::map<std::string, Real>& values) { (void)values; }
  /// A kind at a material point of the solid: true where no solid particle has its reference position
  /// there (it would read 0, or stay behind the body, for the whole run).
  [[nodiscard]] virtual bool misses_material_point(const ParticleSystem<Dim>& ps) const {
    (void)ps;
    return false;
  }

 protected:
  /// unit: the SI unit of its column NAME, or (per_component) of its columns NAME_x, NAME_y[, NAME_z].
  ProbeKind(const ProbeSetup<Dim>& s, std::string unit, bool per_component = false)
      : spec_(s.spec), position_(s.position), radius_(s.radius), body_(s.body), periodic_(s.periodic),
        unit_(std::move(unit)), per_component_(per_component) {}
  [[nodiscard]] Real radius2() const { return radius_ * radius_; }
  /// b - a through the nearest periodic image (the plain difference without periodic axes).
  [[nodiscard]] Vec<Dim> separation(const Vec<Dim>& a, const Vec<Dim>& b) const {
    return periodic_.separation<Dim>(a, b);
  }
  [[nodiscard]] bool near(const Vec<Dim>& x) const { return separation(position_, x).squaredNorm() < radius2(); }

  ProbeSpec spec_;
  Vec<Dim> position_;
  Real radius_ = 0;
  std::int32_t body_ = -1;  ///< scene body index, -1 where none is named
  PeriodicAxes periodic_;
  std::string unit_;
  bool per_component_ = false;
};

/// (sum, count) of a mean taken in one reduction.
using SumCount = Eigen::Matrix<Real, 2, 1>;

/// A material point of the solid: the solid particles (of one body, or of all) whose reference
/// (t = 0) position X lies within radius of a point X0, wherever the body has moved.
template <int Dim>
class MaterialPoint {
 public:
  MaterialPoint(const Vec<Dim>& X0, Real radius, std::int32_t body, const PeriodicAxes& periodic = {})
      : X0_(X0), radius_(radius), body_(body), periodic_(periodic) {}
  /// The solid's reference positions ("solid_reference_position"); none without the solid model.
  void bind(const ParticleSystem<Dim>& ps) {
    reference_ = ps.fields().find("solid_reference_position") >= 0
                     ? ps.fields().template handle<Vec<Dim>>("solid_reference_position")
                     : FieldHandle<Vec<Dim>>{};
  }
  [[nodiscard]] FieldHandle<Vec<Dim>> reference() const { return reference_; }
  /// Solid particle i (of the body, if one is named) belongs to the point.
  [[nodiscard]] bool contains(std::int32_t body_i, const Vec<Dim>& X_i) const {
    return (body_ < 0 || body_i == body_) && periodic_.separation<Dim>(X0_, X_i).squaredNorm() < radius_ * radius_;
  }
  /// Mean displacement x - X of its particles, and their count (0 without the solid model).
  [[nodiscard]] std::pair<Vec<Dim>, Index> displacement(const ParticleSystem<Dim>& ps) const {
    if (!reference_.valid()) return {Vec<Dim>::Zero(), 0};
    const auto x = ps[ps.position];
    const auto X = ps[reference_];
    const auto b = ps[ps.body];
    const Range solid = ps.range(Kind::Solid);
    using Sum = Eigen::Matrix<Real, Dim + 1, 1>;
    const Sum acc = reduce_sum<Sum>(solid.begin, solid.end, Sum::Zero(), [&](Index i) -> Sum {
      Sum v = Sum::Zero();
      if (contains(b[i], X[i])) {
        // x - X through the nearest periodic image (x wraps at a periodic face, X does not).
        v.template head<Dim>() = periodic_.separation<Dim>(X[i], x[i]);
        v[Dim] = 1;
      }
      return v;
    });
    const auto n = static_cast<Index>(acc[Dim]);
    return {n > 0 ? Vec<Dim>(acc.template head<Dim>() / acc[Dim]) : Vec<Dim>::Zero(), n};
  }

 private:
  Vec<Dim> X0_;
  Real radius_ = 0;
  std::int32_t body_ = -1;
  PeriodicAxes periodic_;
  FieldHandle<Vec<Dim>> reference_;
};

/// The table (probe_kind_table.cpp): the kind named setup.spec.quantity. Throws
/// std::invalid_argument for a name the table lacks, or a probe its kind rejects.
template <int Dim>
[[nodiscard]] std::unique_ptr<ProbeKind<Dim>> make_probe_kind(const ProbeSetup<Dim>& setup);

/// The names of the table, in its order.
[[nodiscard]] std::vector<std::string> probe_kind_names();

}  // namespace mpsfsi
