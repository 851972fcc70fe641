// SPDX-License-Identifier: MIT
// The run layer's view of each physics model (run_model.hpp): the fluid, the elastic solid, the
// coupled step and the probes' running sums. Each holds its physics object, records its step
// statistics, applies its health checks, and names its history and summary section once.
#pragma once

#include "fluid/mps_fluid.hpp"
#include "interface/coupled_step.hpp"
#include "run/probes.hpp"
#include "run/run_model.hpp"
#include "run/run_statistics.hpp"
#include "solid/elastic_solid.hpp"

#include <memory>

namespace mpsfsi {

template <int Dim>
class FluidRunModel final : public RunModel<Dim> {
 public:
  FluidRunModel(const Scene& scene, std::unique_ptr<MpsFluid<Dim>> fluid);
  [[nodiscard]] MpsFluid<Dim>& fluid() { return *fluid_; }
  /// The coupled step advances this fluid (advance() then does nothing).
  void set_driven() { driven_ = true; }

  [[nodiscard]] Real stable_dt(const TimeStepSpec& limits) const override;
  void advance(Real dt, StepContext<Dim>& ctx) override;
  /// Statistics of one fluid step (by advance() or by the coupled step).
  void after_step(const FluidStepStats& st, StepContext<Dim>& ctx);
  void check_after_step(Real dt, StepContext<Dim>& ctx) const override;
  void exchange_history(HistoryArchive<Dim>& archive) override;

 private:
  const Scene& scene_;
  std::unique_ptr<MpsFluid<Dim>> fluid_;
  bool driven_ = false;
  Real last_max_number_density_ratio_ = 1;
  Real last_max_speed_m_s_ = 0;  ///< max |u| over the fluid at the end of the last step
};

template <int Dim>
class SolidRunModel final : public RunModel<Dim> {
 public:
  /// has_fluid: the progress line shows the fluid's figures, not the solid's.
  SolidRunModel(ParticleSystem<Dim>& particles, std::unique_ptr<ElasticSolid<Dim>> solid, bool has_fluid);
  [[nodiscard]] ElasticSolid<Dim>& solid() { return *solid_; }
  void set_driven() { driven_ = true; }
  /// Solid sub-steps taken in this run (since t = 0, through restarts).
  [[nodiscard]] std::int64_t run_substeps() const { return substeps_; }

  void advance(Real dt, StepContext<Dim>& ctx) override;
  /// Statistics, checks and the energy budget of one solid step (by advance() or the coupled step).
  void after_step(const SolidStepStats& st, StepContext<Dim>& ctx);
  void check_before_step(Real dt, const HealthMonitor<Dim>& health) const override;
  void exchange_history(HistoryArchive<Dim>& archive) override;
  void start_budget() override;
  [[nodiscard]] Real stored_energy_j() const override {
    return last_totals_.strain_energy_j + last_totals_.hourglass_energy_j + last_totals_.joint_energy_j;
  }
  [[nodiscard]] Real work_in_j() const override { return last_totals_.constraint_work_j + last_totals_.load_work_j; }
  void update_output_fields() override { solid_->update_output_fields(); }
  [[nodiscard]] std::optional<std::pair<std::string, JsonValue>> summary(const RunProgress& run) const override;

 private:
  void exchange_rigid_bodies(HistoryArchive<Dim>& a, typename ElasticSolid<Dim>::IntegratorState& is);
  void exchange_contact(HistoryArchive<Dim>& a, typename ElasticSolid<Dim>::IntegratorState& is);
  ParticleSystem<Dim>& ps_;
  std::unique_ptr<ElasticSolid<Dim>> solid_;
  bool has_fluid_;
  bool driven_ = false;
  FieldHandle<Real> work_field_;  ///< checkpoint copy of the per-particle external work
  std::int64_t substeps_ = 0;
  SolidTotals<Dim> initial_totals_, last_totals_;
  RunningStat energy_;
  Real balance_error_ = 0;
};

/// A cap on the next step [s] that, once set, grows back by a factor per accepted step and is
/// dropped once above a limit: the retry cap and the coupling's residual cap. It is in the history
/// only while it holds, so that the checkpoints of a run it never capped are those of before.
class GrowingStepCap {
 public:
  [[nodiscard]] Real value_s() const { return value_s_; }
  [[nodiscard]] bool holds() const { return std::isfinite(value_s_); }
  void set(Real cap_s) { value_s_ = cap_s; }
  void grow(Real factor, Real drop_at_s) {
    if (!holds()) return;
    value_s_ *= factor;
    if (value_s_ >= drop_at_s) value_s_ = std::numeric_limits<Real>::infinity();
  }
  template <int Dim>
  void exchange(HistoryArchive<Dim>& a, const std::string& key) {
    if (a.loading())
      value_s_ = a.scalar_or(key, std::numeric_limits<Real>::infinity());
    else if (holds())
      a.scalar(key, value_s_);
  }

 private:
  Real value_s_ = std::numeric_limits<Real>::infinity();
};

template <int Dim>
class CouplingRunModel final : public RunModel<Dim> {
 public:
  /// Couples the two models (they become driven by it); both must outlive it.
  /// l0: the particle spacing [m]; spec: the [coupling] table (its rejection residual and step
  /// residual target); ts: the [time_step] table (the cap's growth factor and the largest step).
  CouplingRunModel(ParticleSystem<Dim>& particles, FluidRunModel<Dim>& fluid, SolidRunModel<Dim>& solid,
                   const CouplingSpec& spec, Real l0, const TimeStepSpec& ts);

  /// The coupling's own limits (docs/coupling.md §9), the smaller of:
  /// - the residual cap: a step that ended unconverged (coupling.sub_iterations_max passes) with an
  ///   interface residual r above coupling.step_residual_target r* caps the next step at
  ///   dt max(1/2, r*/r) (the residual taken as first order in dt), which then grows back by
  ///   time_step.retry_growth_factor per step; so the step shrinks before the residual reaches
  ///   coupling.rejection_residual and the step has to be retried;
  /// - the interface acceleration: dt <= c_s sqrt(l0 / |a_s|max) with c_s =
  ///   time_step.interface_acceleration_factor (default off) and |a_s|max = max |v_s^{n+1} - v_s^n| / dt
  ///   of the solid particles over the last step (the solid's response inside one fluid step).
  [[nodiscard]] Real stable_dt(const TimeStepSpec& limits) const override;
  void advance(Real dt, StepContext<Dim>& ctx) override;
  /// The sub-iterations ran to coupling.sub_iterations_max passes and the accepted residual is still
  /// above coupling.tolerance (only with sub-iterations: the staggered scheme never converges).
  [[nodiscard]] std::string step_rejection(Real dt) const override;
  void exchange_history(HistoryArchive<Dim>& archive) override;
  void start_budget() override { momentum_initial_ = coupled_->total_linear_momentum(); }
  [[nodiscard]] std::optional<std::pair<std::string, JsonValue>> summary(const RunProgress& run) const override;

 private:
  ParticleSystem<Dim>& ps_;
  FluidRunModel<Dim>& fluid_;
  SolidRunModel<Dim>& solid_;
  std::unique_ptr<CoupledStep<Dim>> coupled_;
  CouplingSpec params_;
  FieldHandle<Vec<Dim>> vbar_field_, force_prev_field_;  ///< checkpoint copies of the coupling history
  Vec<Dim> momentum_initial_ = Vec<Dim>::Zero();
  Real l0_;
  Real cap_growth_;              ///< time_step.retry_growth_factor
  Real max_dt_s_;                ///< time_step.max_dt_s: a cap above it is dropped
  GrowingStepCap residual_cap_;  ///< the residual cap (coupling.step_residual_target)
  std::int64_t residual_capped_steps_ = 0;  ///< accepted steps whose dt the residual cap set (history once > 0)
  int last_passes_ = 1;          ///< passes of the last step
  Real last_residual_ = 0;       ///< interface residual of its accepted pass
  Real last_max_solid_acceleration_ = 0;  ///< max |v_s^{n+1} - v_s^n| / dt of the last step [m/s^2] (history)
  std::vector<Vec<Dim>> v_start_;         ///< solid velocities at the start of the step
};

/// Step rejection and retry (docs/reliability.md): the cap on the step after a retried one, and the
/// log of every retry for summary.json "time_step_retries". The loop (simulation.cpp) does the
/// retries; this model keeps what they leave behind: the cap (in the history, so that a restart
/// continues bit for bit; written only while a cap holds) and the log.
template <int Dim>
class StepRetryModel final : public RunModel<Dim> {
 public:
  explicit StepRetryModel(const TimeStepSpec& ts) : ts_(ts) {}

  /// May a step rejected at its `retry`-th try (0: the first) with step dt be tried again? Only
  /// with the adaptive step, at most time_step.max_retries times, and not below time_step.min_dt_s.
  [[nodiscard]] bool may_retry(int retry, Real dt) const;
  [[nodiscard]] Real retry_dt(Real dt) const { return ts_.retry_factor * dt; }
  /// The cap on the next step [s] (infinity: none).
  [[nodiscard]] Real cap_s() const { return cap_.value_s(); }
  /// A rejected try: logged (time and step of the try, its dt, why, the dt tried next).
  void record_retry(Real time_s, std::int64_t step, Real dt_s, const std::string& reason, Real next_dt_s, bool failure);
  /// An accepted step of dt after `retries` retries (unconverged: accepted although the coupling
  /// still asked for a retry, the retries being spent); models_dt_s: the step the models allow.
  void accepted(Real dt_s, int retries, bool unconverged, Real models_dt_s);

  void exchange_history(HistoryArchive<Dim>& archive) override;
  [[nodiscard]] std::optional<std::pair<std::string, JsonValue>> summary(const RunProgress& run) const override;

 private:
  static constexpr std::size_t kLogLimit = 1000;  ///< log entries kept in summary.json (the counts are exact)
  const TimeStepSpec& ts_;
  GrowingStepCap cap_;
  std::int64_t retries_ = 0, steps_retried_ = 0, unconverged_accepted_ = 0;
  Real smallest_dt_s_ = std::numeric_limits<Real>::infinity();  ///< smallest accepted dt of a retried step
  /// The log, one line per logged try (time, step, dt tried, dt retried, cause, reason;
  /// tab-separated, numbers to 17 digits): the checkpoints carry it, so that a restarted run's
  /// summary.json holds the whole log; summary() turns it into JSON.
  std::string log_text_;
  std::size_t logged_ = 0;  ///< lines of log_text_
};

/// The probes' running sums (impulse): integrated after every step, carried by checkpoints.
template <int Dim>
class ProbeRunModel final : public RunModel<Dim> {
 public:
  ProbeRunModel(const ParticleSystem<Dim>& particles, ProbeSampler<Dim>& probes) : ps_(particles), probes_(probes) {}
  void advance(Real dt, StepContext<Dim>& ctx) override;
  void exchange_history(HistoryArchive<Dim>& archive) override;

 private:
  const ParticleSystem<Dim>& ps_;
  ProbeSampler<Dim>& probes_;
};

/// The models of the scene, in the order fluid, solid, coupling, probes (run_model.hpp).
template <int Dim>
RunModels<Dim> make_run_models(const Scene& scene, ParticleSystem<Dim>& particles, NeighborSearch<Dim>& search,
                               ProbeSampler<Dim>& probes);

extern template class FluidRunModel<2>;
extern template class FluidRunModel<3>;
extern template class SolidRunModel<2>;
extern template class SolidRunModel<3>;
extern template class CouplingRunModel<2>;
extern template class CouplingRunModel<3>;
extern template class ProbeRunModel<2>;
extern template class ProbeRunModel<3>;
extern template class StepRetryModel<2>;
extern template class StepRetryModel<3>;

}  // namespace mpsfsi
