// SPDX-License-Identifier: MIT
#include "run/restart.hpp"

#include "run/health_monitor.hpp"
#include "run/run_statistics.hpp"
#include "scene/scene_parser.hpp"

#include <algorithm>
#include <stdexcept>

namespace mpsfsi {

JsonValue FailureRecord::json() const {
  JsonValue f = JsonValue::object();
  f.set("message", message);
  JsonValue good = JsonValue::object();
  good.set("time_s", last_good_time_s);
  good.set("step", last_good_step);
  good.set("checkpoint", std::string("failure_last_good.h5"));
  if (!last_good_vtk.empty()) good.set("vtk", last_good_vtk);
  f.set("last_good_state", good);
  JsonValue bad = JsonValue::object();
  bad.set("time_s", failing_time_s);
  bad.set("step", failing_step);
  bad.set("vtk", std::string("failure_state.vtu"));
  f.set("failing_state", bad);
  return f;
}

template <int Dim>
CheckpointState RunState<Dim>::capture(const RunProgress& clock, Real dt) {
  CheckpointState state;
  state.time_s = clock.time_s;
  state.step = clock.steps;
  state.dt_s = dt;
  state.resolved_scene = scene_.resolved_toml;
  state.integers[HistoryArchive<Dim>::kBaselineMarker] = 1;  // this state carries the run's baselines
  HistoryArchive<Dim> archive(state, ps_, false, "");
  exchange_history(archive);
  return state;
}

template <int Dim>
void RunState<Dim>::exchange_history(HistoryArchive<Dim>& archive) {
  for (auto& m : models_) m->exchange_history(archive);
  if (stats_) stats_->exchange_history(archive);
  if (health_) health_->exchange_history(archive);
}

template <int Dim>
bool RunState<Dim>::same_scene(const std::string& resolved_scene) const {
  // Equal as scenes, not as text: a checkpoint written before a key was added (with its default)
  // still belongs to the same scene. Where it came from and the end time (a run may be extended)
  // do not count.
  Scene saved;
  try {
    saved = parse_scene_string(resolved_scene, "checkpoint");
  } catch (const std::exception&) {
    return false;  // a resolved scene this version cannot read is not this run's scene
  }
  Scene now = without_origin(scene_);
  saved = without_origin(saved);
  saved.end_time_s = now.end_time_s;
  return saved == now;
}

template <int Dim>
CheckpointState RunState<Dim>::restore(const std::filesystem::path& path) {
  CheckpointState state = read_checkpoint<Dim>(path, ps_);
  if (!same_scene(state.resolved_scene))
    throw std::invalid_argument(path.string() + ": the checkpoint was written by a different scene (or different "
                                "--set values); expected the scene of the run that wrote it (only "
                                "simulation.end_time_s may change)");
  HistoryArchive<Dim> archive(state, ps_, true, path.string());
  exchange_history(archive);
  restored_from_ = path;
  restored_clock_ = CheckpointState{state.time_s, state.step, state.dt_s, {}, {}, {}, {}};
  baselines_continued_ = archive.baselines();
  restart_warning_.clear();
  if (!baselines_continued_) {
    // A checkpoint of an older version: the budgets of summary.json restart here, as they did then.
    for (auto& m : models_) m->start_budget();
    if (health_) health_->restart_energy_budget(models_);
    restart_warning_ = path.string() +
                       ": the checkpoint holds no baselines of the run (written by an older version): the energy "
                       "budget E(0), W_in(0), the initial momenta and solid totals and the statistics of "
                       "summary.json count from the restart at t = " +
                       std::to_string(state.time_s) + " s, step " + std::to_string(state.step) +
                       ", not from t = 0";
  }
  return state;
}

template <int Dim>
JsonValue RunState<Dim>::restart_record() const {
  JsonValue r = JsonValue::object();
  r.set("checkpoint", restored_from_.string());
  r.set("time_s", restored_clock_.time_s);
  r.set("step", restored_clock_.step);
  r.set("baselines", std::string(baselines_continued_ ? "continued from the checkpoint (since t = 0)"
                                                      : "restarted at the checkpoint"));
  if (!restart_warning_.empty()) r.set("warning", restart_warning_);
  return r;
}

template <int Dim>
void RunState<Dim>::keep_last_good(const RunProgress& clock, Real last_dt) {
  last_good_state_ = capture(clock, last_dt);
  last_good_fields_.take(ps_.fields());
}

template <int Dim>
RunProgress RunState<Dim>::restore_last_good() {
  if (!last_good_fields_.taken()) throw std::logic_error("RunState::restore_last_good: no last good state kept");
  last_good_fields_.restore(ps_.fields());  // every field, the models' restart_* copies included
  // The same exchange as capture(): every model's history and the run's baselines and running
  // figures (statistics, health), so a rejected try leaves no trace in summary.json but its entry in the retry log.
  HistoryArchive<Dim> archive(last_good_state_, ps_, true, "the last good state", true);
  exchange_history(archive);
  return RunProgress{last_good_state_.step, last_good_state_.time_s};
}

template <int Dim>
void RunState<Dim>::update_output_fields() {
  for (auto& m : models_) m->update_output_fields();
}

template <int Dim>
FailureRecord RunState<Dim>::write_failure(const std::string& message, const RunProgress& clock,
                                           Real failing_step_end_s, const std::filesystem::path& out_dir,
                                           VtkSeriesWriter<Dim>* vtk) {
  FailureRecord r;
  r.message = message;
  const bool completed_step = clock.steps > last_good_state_.step;  // the failure came from the after-step checks
  r.failing_time_s = completed_step ? clock.time_s : failing_step_end_s;
  r.failing_step = last_good_state_.step + 1;
  r.last_good_time_s = last_good_state_.time_s;
  r.last_good_step = last_good_state_.step;
  update_output_fields();
  write_vtu_file<Dim>(out_dir / "failure_state.vtu", ps_, r.failing_time_s, r.failing_step);
  if (!last_good_fields_.taken()) return r;
  FieldSnapshot failing;
  failing.take(ps_.fields());
  last_good_fields_.restore(ps_.fields());
  update_output_fields();
  if (vtk) {
    if (vtk->entries().empty() || vtk->entries().back().time_s != last_good_state_.time_s)
      vtk->write(ps_, last_good_state_.time_s, last_good_state_.step);
    r.last_good_vtk = vtk->entries().back().file;
  }
  write_checkpoint<Dim>(out_dir / "failure_last_good.h5", ps_, last_good_state_);
  failing.restore(ps_.fields());
  update_output_fields();
  r.last_good_written = true;
  return r;
}

ProbeTable resume_probe_table(const std::filesystem::path& csv, const std::vector<ProbeTable::Column>& columns,
                              Real time_s) {
  if (!std::filesystem::exists(csv)) return ProbeTable(columns);
  ProbeTable old = ProbeTable::read(csv);
  const auto& a = old.columns();
  const bool same = a.size() == columns.size() && std::equal(a.begin(), a.end(), columns.begin(), [](const auto& x, const auto& y) {
                      return x.name == y.name && x.unit == y.unit;
                    });
  if (!same) throw std::invalid_argument(csv.string() + ": its columns differ from the scene's probes");
  old.drop_rows_after(time_s);
  return old;
}

template class RunState<2>;
template class RunState<3>;

}  // namespace mpsfsi
