// SPDX-License-Identifier: MIT
#include "run/simulation.hpp"

#include "core/cell_list_search.hpp"
#include "core/numerical_failure.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "io/checkpoint.hpp"
#include "io/probe_writer.hpp"
#include "io/vtk_writer.hpp"
#include "run/build_particles.hpp"
#include "run/health_monitor.hpp"
#include "run/model_setup.hpp"
#include "run/output_schedule.hpp"
#include "run/probes.hpp"
#include "run/progress.hpp"
#include "run/restart.hpp"
#include "run/run_models.hpp"
#include "run/run_report.hpp"
#include "run/run_statistics.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>

namespace mpsfsi {

namespace {

/// The one time loop: choose the step, advance every model, check health, sample and write. The
/// parts it drives live in their own files: model set-up (model_setup.hpp, run_models.hpp), the
/// health checks and energy budget (health_monitor.hpp), summary.json (run_report.hpp), and
/// checkpoints, restart and the last good state (restart.hpp).
template <int Dim>
class Simulation {
 public:
  Simulation(const Scene& scene, const RunOptions& options)
      : scene_(scene), options_(options), schedule_(scene.end_time_s, scene.output.interval_s),
        probe_schedule_(scene.end_time_s, scene.output.probe_interval_s, true),
        checkpoint_schedule_(scene.end_time_s, scene.output.checkpoint_interval_s) {
    build_particles<Dim>(scene_, particles_);
    search_.set_periodic(periodic_);  // every neighbour list of the run: pairs through the nearest image
    probes_ = ProbeSampler<Dim>(scene_);  // rejects unknown probe kinds, before any model is built
    models_ = make_run_models<Dim>(scene_, particles_, search_, probes_);
    models_.push_back(std::make_unique<StepRetryModel<Dim>>(scene_.time_step));  // last: its summary section too
    retry_ = static_cast<StepRetryModel<Dim>*>(models_.back().get());
    probes_.bind(particles_);  // the models registered their fields: the probes resolve their handles once
    check_probes_have_their_models();
  }

  void run() {
    std::filesystem::create_directories(options_.out_dir);
    vtk_ = std::make_unique<VtkSeriesWriter<Dim>>(options_.out_dir);
    checkpoints_ = std::make_unique<CheckpointRotation>(options_.out_dir, scene_.output.checkpoints_kept);
    probe_table_ = ProbeTable(probes_.columns());
    ProgressLine progress(scene_.end_time_s, options_.progress);
    const std::vector<Real> masses = particle_masses<Dim>(scene_);
    stats_.start(particles_, masses);
    for (auto& m : models_) m->start_budget();
    health_.start_energy_budget(masses, models_);  // E(0), W_in(0) at t = 0 (a restart continues them)

    if (options_.restart_from.empty()) {
      sample_probes();
      write_output();
    } else {
      restore_checkpoint(options_.restart_from);  // the state, probes, VTK series and baselines at the checkpoint
      probe_table_.write_atomically(options_.out_dir / "probes.csv");
    }
    StepContext<Dim> ctx{search_, stats_, health_};
    try {
      while (!schedule_.finished(clock_.time_s)) {
        const Real dt = take_step(ctx);
        if (probe_schedule_.due(clock_.time_s)) sample_probes();
        if (schedule_.due(clock_.time_s)) write_output();
        if (checkpoint_schedule_.due(clock_.time_s)) write_checkpoint(dt);
        progress.update(clock_.time_s, clock_.steps, stats_.solver_line());
        if (options_.stop_requested && *options_.stop_requested) {
          const std::filesystem::path ckpt = write_checkpoint(dt);
          progress.finish();
          write_output();
          report_.write(options_.out_dir / "summary.json", "interrupted", progress.wall_seconds());
          throw RunInterrupted("interrupted at t = " + std::to_string(clock_.time_s) + " s, step " +
                               std::to_string(clock_.steps) + "; checkpoint " + ckpt.string() + " (continue with --restart " +
                               ckpt.string() + ")");
        }
      }
    } catch (const NumericalFailure& failure) {
      progress.finish();
      const FailureRecord record = write_failure_output(failure);  // the last good state and the failing one
      report_.write(options_.out_dir / "summary.json", "numerical_failure", progress.wall_seconds(), &record);
      throw;
    }
    progress.update(clock_.time_s, clock_.steps, stats_.solver_line(), true);
    progress.finish();
    report_.write(options_.out_dir / "summary.json", "completed", progress.wall_seconds());
    if (options_.progress) std::fprintf(stderr, "%s\n", stats_.profile_line(progress.wall_seconds()).c_str());
  }

 private:
  /// Largest stable step of the models, capped by the user maximum (and after a retried step by the
  /// retry cap) and clipped so that output times are hit exactly; a fixed step as given.
  Real choose_dt() {
    if (scene_.time_step.fixed_dt_s > 0) return schedule_.clip(clock_.time_s, scene_.time_step.fixed_dt_s);
    Real dt = scene_.time_step.max_dt_s;
    for (const auto& m : models_) dt = std::min(dt, m->stable_dt(scene_.time_step));
    models_dt_ = dt;
    stable_dt_ = std::min(dt, retry_->cap_s());
    return schedule_.clip(clock_.time_s, stable_dt_);
  }

  /// One accepted step: choose dt, keep the last good state, the before-step checks, then advance
  /// and check. Step rejection and retry (docs/reliability.md): a NumericalFailure from the step or
  /// its after-step checks, or a model that rejects the step (the coupling's sub-iterations did not
  /// converge), puts the last good state back and tries again with dt * time_step.retry_factor, at
  /// most time_step.max_retries times (adaptive step only); then a failure stops the run (the
  /// failing state of the last try and the last good state are written), and a step the coupling
  /// still rejects is accepted as before. Returns the dt taken.
  Real take_step(StepContext<Dim>& ctx) {
    Real dt = choose_dt();
    keep_last_good_state();
    failing_step_end_s_ = clock_.time_s + dt;
    health_.check_time_step(stable_dt_);
    for (const auto& m : models_) m->check_before_step(dt, health_);
    std::int32_t leaving_id = -1;  // the particle that left the domain on the last try, if one did
    for (int retry = 0;; ++retry) {
      failing_step_end_s_ = clock_.time_s + dt;
      std::string rejection;
      try {
        advance(dt, ctx);
        health_.check_after_step(dt, models_, ctx);
      } catch (const NumericalFailure& failure) {
        // The same particle leaving the domain again on the shorter try is not a step-size failure
        // but a particle that is leaving (a splash over the domain's edge): a shorter step can only
        // delay its exit. Stop at once with that diagnosis rather than shrink dt towards zero
        // (measured, the weakly compressible gate at 1.25 mm: 16 retries down to dt = 5.6e-9 s,
        // where the DS velocity (d - r) / (2 n0 dt) then blew the energy up).
        const bool left = failure.what_broke() == kParticleLeftTheDomain;
        if ((left && failure.site().particle_id == leaving_id) || !retry_->may_retry(retry, dt)) throw;
        leaving_id = left ? failure.site().particle_id : -1;
        rejection = failure.what();
      }
      const bool failed = !rejection.empty();
      if (!failed) {
        leaving_id = -1;  // a try that no health check failed (the coupling may still reject it)
        for (const auto& m : models_)
          if (rejection.empty()) rejection = m->step_rejection(dt);
      }
      if (rejection.empty() || (!failed && !retry_->may_retry(retry, dt))) {
        retry_->accepted(dt, retry, !rejection.empty(), models_dt_);
        last_dt_ = dt;
        return dt;
      }
      const Real next = retry_->retry_dt(dt);
      const RunProgress tried = last_good_clock_;
      restore_last_good_state();
      retry_->record_retry(tried.time_s, tried.steps + 1, dt, rejection, next, failed);
      if (options_.progress)
        std::fprintf(stderr, "\nstep %lld at t = %.6g s rejected with dt = %.4g s, retried with %.4g s: %s\n",
                     static_cast<long long>(tried.steps + 1), tried.time_s, dt, next, rejection.c_str());
      dt = next;
    }
  }

  /// One step of the single time loop: every model in order (fluid, solid — or the coupled step
  /// that drives both —, then the probes' running sums). A scene without a fluid or solid model
  /// only advances time: no physics is run that the scene does not declare.
  void advance(Real dt, StepContext<Dim>& ctx) {
    for (auto& m : models_) m->advance(dt, ctx);
    if (periodic_.any()) {
      // A particle that left through a periodic face comes back through the other (every pair term
      // already took the nearest image; this keeps the coordinates in the box).
      auto x = particles_[particles_.position];
      for_each_index(0, particles_.size(), [&](Index i) { x[i] = periodic_.wrap<Dim>(x[i]); });
    }
    clock_.time_s = schedule_.advance(clock_.time_s, dt);
    ++clock_.steps;
    stats_.record_step(dt);
  }

  /// Probes that sample the solid need a solid body; material-point probes need a particle there.
  void check_probes_have_their_models() const {
    const bool has_solid = particles_.count(Kind::Solid) > 0;
    for (std::size_t k = 0; k < scene_.probes.size(); ++k) {
      const ProbeSpec& p = scene_.probes[k];
      if (probes_.needs(k).solid_model && !has_solid)
        throw std::invalid_argument(scene_.file + ":" + std::to_string(p.source_line) + ": probe '" + p.name +
                                    "' samples the solid, but the scene has no solid body");
    }
    for (const std::string& name : probes_.empty_material_probes(particles_)) {
      const auto it = std::find_if(scene_.probes.begin(), scene_.probes.end(), [&](const ProbeSpec& p) { return p.name == name; });
      throw std::invalid_argument(scene_.file + ":" + std::to_string(it->source_line) + ": probe '" + name +
                                  "': no solid particle has its reference position within radius_m of position_m; "
                                  "expected a point on the solid body (or a larger radius_m)");
    }
  }

  void update_output_fields() {
    for (auto& m : models_) m->update_output_fields();
  }

  void sample_probes() {
    const ProfileTimer<Dim> timer{stats_, "probes"};
    if (probes_.needs_strain()) update_output_fields();
    probe_table_.add_row(clock_.time_s, probes_.sample(particles_, clock_.time_s));
  }

  void write_output() {
    const ProfileTimer<Dim> timer{stats_, "output"};
    update_output_fields();
    if (scene_.output.vtk) vtk_->write(particles_, clock_.time_s, clock_.steps);
    probe_table_.write_atomically(options_.out_dir / "probes.csv");
    report_.write(options_.out_dir / "summary.json", "running", 0);
  }

  std::filesystem::path write_checkpoint(Real dt) {
    const ProfileTimer<Dim> timer{stats_, "output"};
    return checkpoints_->write(particles_, state_.capture(clock_, dt));
  }

  /// Before every step: the state of the last good step, which a NumericalFailure in the step writes
  /// and a retry restores, and the running figures the step will add to (only accepted steps count).
  void keep_last_good_state() {
    const ProfileTimer<Dim> timer{stats_, "last_good_state"};
    state_.keep_last_good(clock_, last_dt_);
    last_good_clock_ = clock_;
  }

  /// A rejected step: the last good state, the clock and the running figures back.
  void restore_last_good_state() {
    const ProfileTimer<Dim> timer{stats_, "last_good_state"};
    const RunProgress kept = state_.restore_last_good();
    clock_.time_s = kept.time_s;
    clock_.steps = kept.steps;
  }

  FailureRecord write_failure_output(const NumericalFailure& failure) {
    const ProfileTimer<Dim> timer{stats_, "output"};
    FailureRecord record = state_.write_failure(failure.what(), clock_, failing_step_end_s_, options_.out_dir,
                                                scene_.output.vtk ? vtk_.get() : nullptr);
    if (record.last_good_written) probe_table_.write_atomically(options_.out_dir / "probes.csv");
    return record;
  }

  /// Continue from a checkpoint of this scene: particle fields, the models' history, the clocks,
  /// the output schedules, probes.csv (rows after the checkpoint dropped) and the VTK series.
  void restore_checkpoint(const std::filesystem::path& path) {
    const CheckpointState state = state_.restore(path);
    clock_.time_s = state.time_s;
    clock_.steps = state.step;
    last_dt_ = state.dt_s;
    schedule_.resume(clock_.time_s);
    probe_schedule_.resume(clock_.time_s);
    checkpoint_schedule_.resume(clock_.time_s);
    vtk_ = std::make_unique<VtkSeriesWriter<Dim>>(VtkSeriesWriter<Dim>::resume(options_.out_dir, clock_.time_s));
    probe_table_ = resume_probe_table(options_.out_dir / "probes.csv", probes_.columns(), clock_.time_s);
    report_.set_restart(state_.restart_record());
    if (!state_.restart_warning().empty()) std::fprintf(stderr, "mpsfsi: warning: %s\n", state_.restart_warning().c_str());
  }

  const Scene& scene_;
  RunOptions options_;
  ParticleSystem<Dim> particles_;
  CellListSearch<Dim> search_;
  PeriodicAxes periodic_ = periodic_axes(scene_);
  ProbeSampler<Dim> probes_;
  RunModels<Dim> models_;  ///< fluid, solid, coupling, probes, step retry (run_models.hpp)
  StepRetryModel<Dim>* retry_ = nullptr;  ///< the last of models_
  RunProgress clock_;      ///< simulated time and completed steps
  RunProgress last_good_clock_;  ///< the clock of the last good state
  Real last_dt_ = 0;
  Real stable_dt_ = std::numeric_limits<Real>::infinity();  ///< the models' step before clipping, with the retry cap (adaptive step)
  Real models_dt_ = std::numeric_limits<Real>::infinity();  ///< the models' step without the retry cap
  Real failing_step_end_s_ = 0;
  OutputSchedule schedule_;
  OutputSchedule probe_schedule_;
  OutputSchedule checkpoint_schedule_;
  ProbeTable probe_table_;
  std::unique_ptr<VtkSeriesWriter<Dim>> vtk_;
  std::unique_ptr<CheckpointRotation> checkpoints_;
  RunStatistics<Dim> stats_;
  HealthMonitor<Dim> health_{scene_, particles_, clock_};
  RunState<Dim> state_{scene_, particles_, models_, &stats_, &health_};
  RunReport<Dim> report_{scene_, particles_, stats_, models_, health_, clock_};
};

}  // namespace

void check_scene_setup(const Scene& scene) {
  RunOptions options;
  options.progress = false;
  if (scene.dimension == 2) {
    const Simulation<2> sim(scene, options);
  } else {
    const Simulation<3> sim(scene, options);
  }
}

void run_scene(const Scene& scene, const RunOptions& options) {
  if (options.threads > 0) set_thread_count(options.threads);
  if (scene.dimension == 2) {
    Simulation<2> sim(scene, options);
    sim.run();
  } else {
    Simulation<3> sim(scene, options);
    sim.run();
  }
}

}  // namespace mpsfsi
