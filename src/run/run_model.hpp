// SPDX-License-Identifier: MIT
// One model of the time loop as the run layer sees it (fluid, solid, coupling, probes): what limits
// the step, how it advances, which health checks apply to it, the history it keeps outside the
// particle fields, its part of the energy budget and its section of summary.json. The Simulation
// (simulation.cpp) holds a list of these, built once from the scene (run_models.hpp), and loops
// over it; it never asks which models exist.
//
// Adding a model: a RunModel subclass in run_models.{hpp,cpp} and one line in make_run_models().
#pragma once

#include "core/neighbor_list.hpp"
#include "core/particles.hpp"
#include "core/types.hpp"
#include "io/checkpoint.hpp"
#include "io/json_writer.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mpsfsi {

template <int Dim>
class HealthMonitor;
template <int Dim>
class RunStatistics;

/// What a model's step needs from the loop.
template <int Dim>
struct StepContext {
  NeighborSearch<Dim>& search;
  RunStatistics<Dim>& stats;
  HealthMonitor<Dim>& health;
};

/// The history of a model outside the particle fields, named once: the same function saves it into
/// a CheckpointState (checkpoints, the last good state) and restores it from one (restart).
///   void exchange_history(HistoryArchive<Dim>& a) override {
///     Real t = model.time();
///     a.scalar("model_time_s", t);
///     if (a.loading()) model.set_time(t);
///   }
template <int Dim>
class HistoryArchive {
 public:
  /// loading: read from `state` (a missing key is an error naming `source`); else write into it.
  /// rejected_try: loading the last good state after a rejected try, within the same run (not a
  /// restart): what only records the run's history (the retry log) is then kept as it is.
  HistoryArchive(CheckpointState& state, ParticleSystem<Dim>& particles, bool loading, std::string source,
                 bool rejected_try = false)
      : state_(state), ps_(particles), loading_(loading), rejected_try_(rejected_try), source_(std::move(source)) {}
  [[nodiscard]] bool loading() const { return loading_; }
  [[nodiscard]] bool rejected_try() const { return rejected_try_; }
  [[nodiscard]] const CheckpointState& state() const { return state_; }

  /// The run's baselines (E(0), W_in(0), the initial momenta and totals, the running statistics of
  /// summary.json: the items named kBaselinePrefix...) travel in this state: always when saving; when
  /// loading, only if the checkpoint holds them (a checkpoint written before they were carried does
  /// not: the restart then starts its budgets afresh, RunState::restore). An item exchanged only
  /// `if (a.baselines())`.
  static constexpr const char* kBaselinePrefix = "baseline.";
  static constexpr const char* kBaselineMarker = "baseline.version";
  [[nodiscard]] bool baselines() const { return !loading_ || state_.integers.count(kBaselineMarker) > 0; }

  void scalar(const std::string& key, Real& value) { exchange(state_.scalars, key, value); }
  void integer(const std::string& key, std::int64_t& value) { exchange(state_.integers, key, value); }
  void text(const std::string& key, std::string& value) { exchange(state_.texts, key, value); }
  /// Loading a key that older checkpoints lack (and that is saved only while it matters): its value,
  /// or `fallback` when the state does not hold it.
  [[nodiscard]] Real scalar_or(const std::string& key, Real fallback) const { return find_or(state_.scalars, key, fallback); }
  [[nodiscard]] std::int64_t integer_or(const std::string& key, std::int64_t fallback) const {
    return find_or(state_.integers, key, fallback);
  }
  [[nodiscard]] std::string text_or(const std::string& key, const std::string& fallback) const {
    return find_or(state_.texts, key, fallback);
  }
  /// values[k] of particle begin + k of range r, carried by the checkpoint field `field` (registered
  /// by the model when it was built, so that checkpoints and the last good state hold it).
  template <class T>
  void particles(FieldHandle<T> field, Range r, std::vector<T>& values) {
    const auto f = ps_[field];
    if (loading_) {
      values.assign(f.begin() + r.begin, f.begin() + r.end);
    } else {
      for (Index i = r.begin; i < r.end; ++i) f[i] = values[static_cast<std::size_t>(i - r.begin)];
    }
  }

 private:
  template <class T>
  static T find_or(const std::map<std::string, T>& map, const std::string& key, const T& fallback) {
    const auto it = map.find(key);
    return it != map.end() ? it->second : fallback;
  }
  template <class T>
  void exchange(std::map<std::string, T>& map, const std::string& key, T& value) {
    if (!loading_) {
      map[key] = value;
      return;
    }
    const auto it = map.find(key);
    if (it == map.end()) throw std::runtime_error(source_ + ": checkpoint lacks '" + key + "'");
    value = it->second;
  }

  CheckpointState& state_;
  ParticleSystem<Dim>& ps_;
  bool loading_;
  bool rejected_try_;
  std::string source_;
};

/// Figures of the run the summary sections read (set by the loop).
struct RunProgress {
  std::int64_t steps = 0;
  Real time_s = 0;
};

template <int Dim>
class RunModel {
 public:
  virtual ~RunModel() = default;

  /// Largest stable step of this model [s] for the scene's limits (infinity: no limit of its own).
  [[nodiscard]] virtual Real stable_dt(const TimeStepSpec& /*limits*/) const {
    return std::numeric_limits<Real>::infinity();
  }
  /// Advance by dt [s]. A model driven by another one (the fluid and the solid inside the coupled
  /// step) does nothing here.
  virtual void advance(Real /*dt*/, StepContext<Dim>& /*ctx*/) {}
  /// Health checks of this model before a step of dt (from the state at its start) and after it
  /// (each throws NumericalFailure).
  virtual void check_before_step(Real /*dt*/, const HealthMonitor<Dim>& /*health*/) const {}
  virtual void check_after_step(Real /*dt*/, StepContext<Dim>& /*ctx*/) const {}
  /// After a step that passed every health check: why the model asks for the step to be redone
  /// with a smaller dt from the last good state, if it does (the coupling: sub-iterations that did
  /// not converge); empty when the step is fine. See Simulation's step rejection and retry.
  [[nodiscard]] virtual std::string step_rejection(Real /*dt*/) const { return {}; }
  /// The model's history outside the particle fields (see HistoryArchive).
  virtual void exchange_history(HistoryArchive<Dim>& /*archive*/) {}
  /// At the start of a run and after a restart: the reference values of the summary's budgets.
  virtual void start_budget() {}
  /// Energy stored in the model besides kinetic and gravitational (strain, hourglass) [J; 2D: J/m].
  [[nodiscard]] virtual Real stored_energy_j() const { return 0; }
  /// Work put in since t = 0 by constraints and loads [J; 2D: J/m].
  [[nodiscard]] virtual Real work_in_j() const { return 0; }
  /// Fill the model's output fields (stresses, strain, ...) from the current state, before output.
  virtual void update_output_fields() {}
  /// Its section of summary.json, if it has one: {key, value}.
  [[nodiscard]] virtual std::optional<std::pair<std::string, JsonValue>> summary(const RunProgress& /*run*/) const {
    return std::nullopt;
  }
};

/// The models of a run, in the order fluid, solid, coupling, probes: the order in which they
/// advance, are checked, and write their sections of summary.json. Destroyed last to first (a
/// model may refer to the ones before it: the coupling to the fluid and the solid).
template <int Dim>
class RunModels : public std::vector<std::unique_ptr<RunModel<Dim>>> {
 public:
  RunModels() = default;
  RunModels(RunModels&&) noexcept = default;
  RunModels& operator=(RunModels&&) noexcept = default;
  RunModels(const RunModels&) = delete;
  RunModels& operator=(const RunModels&) = delete;
  ~RunModels() {
    while (!this->empty()) this->pop_back();
  }
};

}  // namespace mpsfsi
