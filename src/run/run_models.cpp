// SPDX-License-Identifier: MIT
#include "run/run_models.hpp"

#include "core/parallel.hpp"
#include "run/health_monitor.hpp"
#include "run/model_setup.hpp"
#include "solid/stable_time_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>

namespace mpsfsi {

namespace {

template <int Dim>
JsonValue json_vector(const Vec<Dim>& v) {
  JsonValue a = JsonValue::array();
  for (int d = 0; d < Dim; ++d) a.push_back(v[d]);
  return a;
}

/// The solid's totals through a checkpoint, one scalar each under `p` (the baselines of summary.json).
template <int Dim>
void exchange_totals(HistoryArchive<Dim>& a, const std::string& p, SolidTotals<Dim>& t) {
  for (int d = 0; d < Dim; ++d) a.scalar(p + "linear_momentum_kg_m_s." + std::to_string(d), t.linear_momentum_kg_m_s[d]);
  for (int d = 0; d < 3; ++d) a.scalar(p + "angular_momentum_kg_m2_s." + std::to_string(d), t.angular_momentum_kg_m2_s[d]);
  a.scalar(p + "spin_angular_momentum_kg_m2_s", t.spin_angular_momentum_kg_m2_s);
  a.scalar(p + "kinetic_energy_j", t.kinetic_energy_j);
  a.scalar(p + "strain_energy_j", t.strain_energy_j);
  a.scalar(p + "hourglass_energy_j", t.hourglass_energy_j);
  a.scalar(p + "gravity_energy_j", t.gravity_energy_j);
  a.scalar(p + "external_work_j", t.external_work_j);
  a.scalar(p + "constraint_work_j", t.constraint_work_j);
  a.scalar(p + "load_work_j", t.load_work_j);
  // The rigid bodies' springs and the contact (since issue 19): a checkpoint written before has none.
  for (auto [key, value] : {std::pair{"joint_energy_j", &t.joint_energy_j}, std::pair{"joint_work_j", &t.joint_work_j},
                            std::pair{"contact_energy_j", &t.contact_energy_j},
                            std::pair{"contact_work_j", &t.contact_work_j}}) {
    if (a.loading())
      *value = a.scalar_or(p + key, 0.0);
    else
      a.scalar(p + key, *value);
  }
}

}  // namespace

// ---- fluid ---------------------------------------------------------------------------------------

template <int Dim>
FluidRunModel<Dim>::FluidRunModel(const Scene& scene, std::unique_ptr<MpsFluid<Dim>> fluid)
    : scene_(scene), fluid_(std::move(fluid)) {}

template <int Dim>
Real FluidRunModel<Dim>::stable_dt(const TimeStepSpec& ts) const {
  FluidTimeStepLimits limits;
  limits.courant_number = ts.courant_number;
  limits.acceleration_factor = ts.acceleration_factor;
  limits.acoustic_courant_number = ts.acoustic_courant_number;
  limits.max_dt_s = ts.max_dt_s;
  Real dt = fluid_->stable_dt(limits);
  // A speed the flow reaches but the start does not show (time_step.reference_speed_m_s).
  if (ts.reference_speed_m_s > 0)
    dt = std::min(dt, ts.courant_number * scene_.particle_spacing_m / ts.reference_speed_m_s);
  return dt;
}

template <int Dim>
void FluidRunModel<Dim>::advance(Real dt, StepContext<Dim>& ctx) {
  if (!driven_) after_step(fluid_->step(dt, ctx.search), ctx);
}

template <int Dim>
void FluidRunModel<Dim>::after_step(const FluidStepStats& f, StepContext<Dim>& ctx) {
  RunStatistics<Dim>& stats = ctx.stats;
  stats.record("ppe_iterations", f.ppe_iterations);
  stats.record("ppe_relative_residual", f.ppe_relative_residual);
  stats.record("ppe_unknowns", f.ppe_unknowns);
  stats.record("surface_particles", f.surface_count);
  stats.record("isolated_particles", f.isolated_count);
  stats.record("collisions", f.collision_count);
  stats.record("stabilised", f.stabilised_count);
  stats.record("min_number_density_ratio", f.min_number_density_ratio);
  stats.record("max_number_density_ratio", f.max_number_density_ratio);
  last_max_number_density_ratio_ = f.max_number_density_ratio;
  last_max_speed_m_s_ = f.max_speed_m_s;
  stats.record_fluid_volume(f.mean_inner_number_density_ratio);
  stats.record("max_speed_m_s", f.max_speed_m_s);
  stats.add_time("neighbor_search", f.timings.neighbor_search_s);
  stats.add_time("ppe_assembly", f.timings.ppe_assembly_s);
  stats.add_time("ppe_solve", f.timings.ppe_solve_s);
  stats.add_time("fluid_other", f.timings.other_s);
  char line[160];
  std::snprintf(line, sizeof line, "PPE %d it, res %.1e  |u|max %.3g m/s  n/n0 %.3f-%.3f", f.ppe_iterations,
                f.ppe_relative_residual, f.max_speed_m_s, f.min_number_density_ratio, f.max_number_density_ratio);
  stats.set_solver_line(line);
}

template <int Dim>
void FluidRunModel<Dim>::check_after_step(Real dt, StepContext<Dim>& ctx) const {
  ctx.health.check_number_density(last_max_number_density_ratio_, fluid_->ppe_role_field(),
                                  fluid_->reference().number_density.n0);
  ctx.health.check_courant(dt, last_max_speed_m_s_, ctx.stats);
}

template <int Dim>
void FluidRunModel<Dim>::exchange_history(HistoryArchive<Dim>& a) {
  Real time_s = fluid_->time(), max_acceleration = fluid_->last_max_acceleration();
  std::int64_t steps = fluid_->steps();
  a.scalar("fluid_time_s", time_s);
  a.integer("fluid_steps", steps);
  a.scalar("fluid_last_max_acceleration_m_s2", max_acceleration);
  if (!a.loading()) return;
  fluid_->set_clock(time_s, steps);
  fluid_->set_last_max_acceleration(max_acceleration);
}

// ---- solid ---------------------------------------------------------------------------------------

template <int Dim>
SolidRunModel<Dim>::SolidRunModel(ParticleSystem<Dim>& particles, std::unique_ptr<ElasticSolid<Dim>> solid,
                                  bool has_fluid)
    : ps_(particles), solid_(std::move(solid)), has_fluid_(has_fluid) {
  work_field_ = ps_.fields().template add<Real>(
      {"restart_solid_work", "J", false, true, "solid: work of the external force on the particle (restart)"}, 0.0);
}

template <int Dim>
void SolidRunModel<Dim>::advance(Real dt, StepContext<Dim>& ctx) {
  if (!driven_) after_step(solid_->advance(dt), ctx);
}

template <int Dim>
void SolidRunModel<Dim>::after_step(const SolidStepStats& st, StepContext<Dim>& ctx) {
  RunStatistics<Dim>& stats = ctx.stats;
  substeps_ += st.substeps;
  stats.record("solid_substeps", st.substeps);
  stats.record("solid_substep_dt_s", st.substep_dt_s);
  stats.record("solid_max_speed_m_s", st.max_speed_m_s);
  stats.record("solid_min_jacobian", st.min_jacobian);
  stats.add_time("solid", st.wall_s);
  if (st.substeps > 0 && solid_->has_elastic_substeps())
    ctx.health.check_solid_step_after(st.substep_dt_s, solid_->max_wave_speed_m_s(), st.max_speed_m_s);
  ctx.health.check_solid_jacobian(st);
  const SolidTotals<Dim> t = solid_->totals();
  last_totals_ = t;
  const Real e = t.mechanical_energy_j();
  energy_.add(e);
  // the contact's loss: its work on the solid plus the change of its elastic energy (<= 0)
  const Real contact_loss = t.contact_work_j - initial_totals_.contact_work_j + t.contact_energy_j -
                            initial_totals_.contact_energy_j;
  balance_error_ = std::max(balance_error_, std::abs(e - initial_totals_.mechanical_energy_j() - t.external_work_j -
                                                     t.constraint_work_j - (t.joint_work_j - initial_totals_.joint_work_j) -
                                                     contact_loss));
  if (solid_->contact()) {
    stats.record("contact_pairs", static_cast<Real>(st.contact_pairs));
    stats.record("contact_max_overlap_m", st.contact_max_overlap_m);
  }
  if (!has_fluid_) {
    char line[160];
    std::snprintf(line, sizeof line, "solid %d x %.2e s  |v|max %.3g m/s  E %.4g J", st.substeps, st.substep_dt_s,
                  st.max_speed_m_s, e);
    stats.set_solver_line(line);
  }
}

template <int Dim>
void SolidRunModel<Dim>::check_before_step(Real dt, const HealthMonitor<Dim>& health) const {
  // The sub-step the solid will take (as ElasticSolid::advance and the coupled sub-cycling choose
  // it) against the limit, from the state at the start of the step.
  if (!solid_->has_elastic_substeps()) return;  // e.g. bodies with prescribed motion only
  const Real vmax = solid_->max_speed_m_s();
  const int n = solid_substep_count(dt, solid_->stable_dt(vmax));
  health.check_solid_step(dt / n, solid_->max_wave_speed_m_s(), vmax, true);
}

template <int Dim>
void SolidRunModel<Dim>::exchange_history(HistoryArchive<Dim>& a) {
  auto is = solid_->integrator_state();
  a.scalar("solid_time_s", is.time_s);
  a.scalar("solid_external_work_j", is.external_work_j);
  a.scalar("solid_constraint_work_j", is.constraint_work_j);
  a.scalar("solid_load_work_j", is.load_work_j);
  a.integer("solid_substeps", is.substeps);
  a.integer("run_solid_substeps", substeps_);
  a.particles(work_field_, ps_.range(Kind::Solid), is.work_j);
  exchange_rigid_bodies(a, is);
  if (solid_->contact()) exchange_contact(a, is);
  if (a.baselines()) {  // the budget of summary.json since t = 0, through restarts
    const std::string p = std::string(HistoryArchive<Dim>::kBaselinePrefix) + "solid.";
    exchange_totals(a, p + "initial.", initial_totals_);
    energy_.exchange(a, p + "mechanical_energy_j");
    a.scalar(p + "energy_balance_error_max_j", balance_error_);
  }
  if (!a.loading()) return;
  solid_->restore_integrator_state(is);
  last_totals_ = solid_->totals();  // the energy and work of the restored state
}

template <int Dim>
void SolidRunModel<Dim>::exchange_rigid_bodies(HistoryArchive<Dim>& a, typename ElasticSolid<Dim>::IntegratorState& is) {
  // Each free rigid body's state (c, V, orientation, L) and mass properties (M, C_0, I_0), so that a
  // restart continues bit for bit (the sums over its particles would come out in another order).
  const auto& bodies = solid_->rigid_bodies();
  for (std::size_t r = 0; r < bodies.size(); ++r) {
    const std::string p = "solid_rigid_body_" + std::to_string(r) + ".";
    auto vec = [&](const std::string& key, auto& v) {
      for (int d = 0; d < static_cast<int>(v.size()); ++d) a.scalar(p + key + "." + std::to_string(d), v[d]);
    };
    auto& st = is.rigid.at(r);
    auto mp = bodies[r].mass_properties();
    vec("centre_m", st.centre_m);
    vec("velocity_m_s", st.velocity_m_s);
    if (a.loading()) {
      st.damper_work_j = a.scalar_or(p + "damper_work_j", 0.0);
      st.joint_angle_rad = a.scalar_or(p + "joint_angle_rad", 0.0);
    } else {
      a.scalar(p + "damper_work_j", st.damper_work_j);
      a.scalar(p + "joint_angle_rad", st.joint_angle_rad);
    }
    a.scalar(p + "mass_kg", mp.mass_kg);
    vec("reference_centre_m", mp.reference_centre_m);
    if constexpr (Dim == 2) {
      a.scalar(p + "angle_rad", st.orientation);
      a.scalar(p + "angular_momentum_kg_m2_s", st.angular_momentum_kg_m2_s);
      a.scalar(p + "inertia_kg_m2", mp.inertia_kg_m2);
    } else {
      vec("orientation_xyzw", st.orientation.coeffs());  // Eigen's order
      vec("angular_momentum_kg_m2_s", st.angular_momentum_kg_m2_s);
      Eigen::Map<Eigen::Matrix<Real, 9, 1>> I(mp.inertia_kg_m2.data());
      vec("inertia_kg_m2", I);
    }
    if (a.loading()) solid_->set_rigid_mass_properties(r, mp);
  }
}

template <int Dim>
void SolidRunModel<Dim>::exchange_contact(HistoryArchive<Dim>& a, typename ElasticSolid<Dim>::IntegratorState& is) {
  // The contact's work and the tangential displacement of each touching pair, as text: one line
  // "id_a id_b xi_0 .. xi_d" per pair, the numbers in hexadecimal floating point (exact).
  a.scalar("solid_contact_work_j", is.contact_work_j);
  std::string text;
  if (!a.loading()) {
    std::ostringstream out;
    out << std::hexfloat;
    for (const auto& h : is.contact) {
      out << h.id_a << ' ' << h.id_b;
      for (int d = 0; d < Dim; ++d) out << ' ' << h.xi[d];
      out << '\n';
    }
    text = out.str();
  }
  a.text("solid_contact_history", text);
  if (!a.loading()) return;
  is.contact.clear();
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    typename ParticleContact<Dim>::History h;
    l >> h.id_a >> h.id_b;
    for (int d = 0; d < Dim; ++d) {
      std::string v;
      l >> v;
      h.xi[d] = std::strtod(v.c_str(), nullptr);  // reads hexadecimal floating point exactly
    }
    if (!l) throw std::runtime_error("checkpoint: bad contact history line \"" + line + "\"");
    is.contact.push_back(h);
  }
}

template <int Dim>
void SolidRunModel<Dim>::start_budget() {
  initial_totals_ = solid_->totals();  // the energy budget of summary.json starts (or restarts) here
  last_totals_ = initial_totals_;
}

template <int Dim>
std::optional<std::pair<std::string, JsonValue>> SolidRunModel<Dim>::summary(const RunProgress& /*run*/) const {
  // Sub-steps, momentum and the energy budget (2D: per metre of span).
  const SolidTotals<Dim> t = solid_->totals();
  auto vec = [](const auto& v, int n) {
    JsonValue a = JsonValue::array();
    for (int d = 0; d < n; ++d) a.push_back(v[d]);
    return a;
  };
  auto energy = [](const SolidTotals<Dim>& e) {
    JsonValue o = JsonValue::object();
    o.set("kinetic", e.kinetic_energy_j);
    o.set("strain", e.strain_energy_j);
    o.set("hourglass", e.hourglass_energy_j);
    o.set("gravity", e.gravity_energy_j);
    if (e.joint_energy_j != 0) o.set("spring", e.joint_energy_j);
    if (e.contact_energy_j != 0) o.set("contact", e.contact_energy_j);
    o.set("total", e.mechanical_energy_j());
    return o;
  };
  JsonValue s = JsonValue::object();
  s.set("substeps", substeps_);
  s.set("wave_speed_m_s", solid_->max_wave_speed_m_s());
  s.set("linear_momentum_initial_kg_m_s", vec(initial_totals_.linear_momentum_kg_m_s, Dim));
  s.set("linear_momentum_final_kg_m_s", vec(t.linear_momentum_kg_m_s, Dim));
  if constexpr (Dim == 2) {
    s.set("angular_momentum_initial_kg_m2_s", initial_totals_.angular_momentum_kg_m2_s[2]);
    s.set("angular_momentum_final_kg_m2_s", t.angular_momentum_kg_m2_s[2]);
    s.set("spin_angular_momentum_final_kg_m2_s", t.spin_angular_momentum_kg_m2_s);
  } else {
    s.set("angular_momentum_initial_kg_m2_s", vec(initial_totals_.angular_momentum_kg_m2_s, 3));
    s.set("angular_momentum_final_kg_m2_s", vec(t.angular_momentum_kg_m2_s, 3));
  }
  s.set("energy_initial_J", energy(initial_totals_));
  s.set("energy_final_J", energy(t));
  s.set("external_work_J", t.external_work_j);
  s.set("constraint_work_J", t.constraint_work_j);
  if (t.joint_work_j != 0) s.set("damper_work_J", t.joint_work_j);
  if (const ParticleContact<Dim>* c = solid_->contact()) {
    // the contact's work on the solid since t = 0, and what it dissipated (damping and slip)
    JsonValue o = JsonValue::object();
    o.set("work_J", t.contact_work_j - initial_totals_.contact_work_j);
    o.set("dissipated_J", -(t.contact_work_j - initial_totals_.contact_work_j + t.contact_energy_j -
                            initial_totals_.contact_energy_j));
    o.set("touching_pairs_final", static_cast<std::int64_t>(solid_->contact_totals().touching_pairs));
    o.set("pair_list_builds", c->pair_list_builds());
    s.set("contact", std::move(o));
  }
  s.set("mechanical_energy_J", energy_.json());
  // max over steps of |E(t) - E(0) - W_ext(t) - W_c(t)|, W_c the work of the prescribed-velocity
  // constraints: integrator error (+ damping losses when damped)
  s.set("energy_balance_error_max_J", balance_error_);
  return std::pair{std::string("solid"), std::move(s)};
}

// ---- coupling ------------------------------------------------------------------------------------

template <int Dim>
CouplingRunModel<Dim>::CouplingRunModel(ParticleSystem<Dim>& particles, FluidRunModel<Dim>& fluid,
                                        SolidRunModel<Dim>& solid, const CouplingSpec& spec, Real l0,
                                        const TimeStepSpec& ts)
    : ps_(particles), fluid_(fluid), solid_(solid),
      coupled_(std::make_unique<CoupledStep<Dim>>(particles, fluid.fluid(), solid.solid(), spec)), params_(spec),
      l0_(l0), cap_growth_(ts.retry_growth_factor),
      max_dt_s_(ts.max_dt_s > 0 ? ts.max_dt_s : std::numeric_limits<Real>::infinity()) {
  fluid.set_driven();
  solid.set_driven();
  auto& fields = ps_.fields();
  vbar_field_ = fields.template add<Vec<Dim>>(
      {"restart_coupling_vbar", "m/s", false, true, "coupling: solid velocity averaged over the last step"},
      Vec<Dim>::Zero());
  force_prev_field_ = fields.template add<Vec<Dim>>(
      {"restart_coupling_previous_force", "N", false, true, "coupling: F_C of the last step"}, Vec<Dim>::Zero());
}

template <int Dim>
Real CouplingRunModel<Dim>::stable_dt(const TimeStepSpec& ts) const {
  if (!(last_max_solid_acceleration_ > 0) || !(ts.interface_acceleration_factor > 0)) return residual_cap_.value_s();
  return std::min(residual_cap_.value_s(),
                  ts.interface_acceleration_factor * std::sqrt(l0_ / last_max_solid_acceleration_));
}

template <int Dim>
void CouplingRunModel<Dim>::advance(Real dt, StepContext<Dim>& ctx) {
  if (residual_cap_.holds() && dt >= residual_cap_.value_s() * (1 - 1e-12)) ++residual_capped_steps_;
  const Range sr = ps_.range(Kind::Solid);
  const auto v = ps_[ps_.velocity];
  v_start_.assign(v.begin() + sr.begin, v.begin() + sr.end);
  const CoupledStepStats<Dim> st = coupled_->advance(dt, ctx.search);  // fluid, F_C, solid sub-cycles
  last_max_solid_acceleration_ = reduce_max(sr.begin, sr.end, [&](Index i) {
    return (v[i] - v_start_[static_cast<std::size_t>(i - sr.begin)]).norm() / dt; }, 0.0);
  fluid_.after_step(st.fluid, ctx);
  solid_.after_step(st.solid, ctx);
  RunStatistics<Dim>& stats = ctx.stats;
  stats.add_time("coupling", st.coupling_s);
  stats.add_time("fluid_other", -st.coupling_in_fluid_s);  // F_C ran inside the fluid corrector
  stats.record("coupling_pairs", st.coupling_pairs);
  stats.record("interface_rows", st.interface.interface_rows);
  stats.record("coupling_force_norm_n", st.coupling_force_n.norm());
  stats.record("interface_power_w", st.interface_power_w);
  stats.record("coupling_passes", st.passes);
  stats.record("coupling_interface_residual", st.interface_residual);
  // Action = reaction over every fluid-solid pair term (pressure, collision, viscosity, DS):
  // |what the fluid received + what the solid received| per step, and the exchange itself.
  stats.record("coupling_pair_momentum_kg_m_s", st.pair_momentum_to_solid_kg_m_s.norm());
  stats.record("coupling_pair_momentum_imbalance_kg_m_s",
               (st.pair_momentum_to_fluid_kg_m_s + st.pair_momentum_to_solid_kg_m_s).norm());
  last_passes_ = st.passes;
  last_residual_ = st.interface_residual;
  // The residual cap (docs/coupling.md §9). A rejected try sets it too; the retried step that is
  // accepted then sets it again from its own residual.
  const Real target = params_.step_residual_target;
  const bool unconverged = params_.sub_iterations_max > 1 && st.passes >= params_.sub_iterations_max;
  if (target > 0 && unconverged && st.interface_residual > target)
    residual_cap_.set(dt * std::max(Real(0.5), target / st.interface_residual));
  else
    residual_cap_.grow(cap_growth_, max_dt_s_);
}

template <int Dim>
std::string CouplingRunModel<Dim>::step_rejection(Real dt) const {
  if (params_.sub_iterations_max <= 1 || last_passes_ < params_.sub_iterations_max ||
      !(last_residual_ > params_.rejection_residual))
    return {};
  std::ostringstream m;
  m << "coupling sub-iterations did not converge in the step of dt = " << dt << " s: interface residual "
    << std::setprecision(4) << last_residual_ << " after " << last_passes_
    << " passes (coupling.sub_iterations_max); limit: residual <= " << params_.rejection_residual
    << " (coupling.rejection_residual)";
  return m.str();
}

template <int Dim>
void CouplingRunModel<Dim>::exchange_history(HistoryArchive<Dim>& a) {
  auto h = coupled_->history();
  const Range s = ps_.range(Kind::Solid);
  std::int64_t has_previous_force = h.previous_force.empty() ? 0 : 1;
  if (!a.loading() && h.previous_force.empty()) h.previous_force.assign(h.average_velocity.size(), Vec<Dim>::Zero());
  // The interface acceleration of the last step (the coupling's step limit): only in checkpoints
  // written since it exists; an older checkpoint continues without it for its first step.
  // The residual cap and the count of steps it set: only once it has acted, so that the checkpoints
  // of a run it never capped are those of before.
  static const std::string accel_key = "coupling_last_max_solid_acceleration_m_s2",
                           capped_key = "coupling_residual_capped_steps";
  residual_cap_.exchange(a, "coupling_residual_cap_s");
  if (a.loading()) {
    last_max_solid_acceleration_ = a.scalar_or(accel_key, 0.0);
    residual_capped_steps_ = a.integer_or(capped_key, 0);
  } else {
    a.scalar(accel_key, last_max_solid_acceleration_);
    if (residual_capped_steps_ > 0) a.integer(capped_key, residual_capped_steps_);
  }
  a.scalar("coupling_omega", h.omega);
  a.scalar("coupling_interface_work_j", h.interface_work_j);
  a.integer("coupling_has_previous_force", has_previous_force);
  a.particles(vbar_field_, s, h.average_velocity);
  a.particles(force_prev_field_, s, h.previous_force);
  if (a.baselines())
    for (int d = 0; d < Dim; ++d)
      a.scalar(std::string(HistoryArchive<Dim>::kBaselinePrefix) + "coupling.linear_momentum_initial_kg_m_s." +
                   std::to_string(d),
               momentum_initial_[d]);
  if (!a.loading()) return;
  if (has_previous_force == 0) h.previous_force.clear();
  coupled_->restore_history(h);
}

template <int Dim>
std::optional<std::pair<std::string, JsonValue>> CouplingRunModel<Dim>::summary(const RunProgress& run) const {
  // Sub-steps per fluid step, total momentum of fluid + solid and the work of the fluid pressure on
  // the solid (2D: per metre of span).
  JsonValue s = JsonValue::object();
  s.set("substeps_per_fluid_step",
        run.steps > 0 ? static_cast<Real>(solid_.run_substeps()) / static_cast<Real>(run.steps) : 0.0);
  s.set("linear_momentum_initial_kg_m_s", json_vector<Dim>(momentum_initial_));
  s.set("linear_momentum_final_kg_m_s", json_vector<Dim>(coupled_->total_linear_momentum()));
  s.set("interface_work_J", coupled_->interface_work_j());
  // The coupling's residual step limit (docs/coupling.md §9): its target and the tries it set the step of.
  s.set("step_residual_target", params_.step_residual_target);
  s.set("residual_capped_steps", residual_capped_steps_);
  return std::pair{std::string("coupling"), std::move(s)};
}

// ---- probes --------------------------------------------------------------------------------------

template <int Dim>
void ProbeRunModel<Dim>::advance(Real dt, StepContext<Dim>& ctx) {
  const ProfileTimer<Dim> timer{ctx.stats, "probes"};
  probes_.accumulate(ps_, dt);  // impulse probes integrate the force of this step
}

template <int Dim>
void ProbeRunModel<Dim>::exchange_history(HistoryArchive<Dim>& a) {
  if (a.loading()) {
    probes_.restore_accumulators(a.state().scalars);
    return;
  }
  for (auto [name, value] : probes_.accumulators()) a.scalar(name, value);
}

// ---- step rejection and retry ---------------------------------------------------------------------

template <int Dim>
bool StepRetryModel<Dim>::may_retry(int retry, Real dt) const {
  if (ts_.fixed_dt_s > 0 || retry >= ts_.max_retries) return false;  // a fixed step is the user's
  return !(ts_.min_dt_s > 0) || retry_dt(dt) >= ts_.min_dt_s;
}

template <int Dim>
void StepRetryModel<Dim>::record_retry(Real time_s, std::int64_t step, Real dt_s, const std::string& reason,
                                       Real next_dt_s, bool failure) {
  ++retries_;
  if (logged_ >= kLogLimit) return;
  ++logged_;
  std::string line_reason = reason;
  std::replace_if(line_reason.begin(), line_reason.end(), [](char ch) { return ch == '\t' || ch == '\n'; }, ' ');
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "%.17g\t%lld\t%.17g\t%.17g\t", time_s, static_cast<long long>(step), dt_s,
                next_dt_s);
  log_text_ += numbers + std::string(failure ? "health_check" : "coupling_not_converged") + "\t" + line_reason + "\n";
}

template <int Dim>
void StepRetryModel<Dim>::accepted(Real dt_s, int retries, bool unconverged, Real models_dt_s) {
  if (unconverged) ++unconverged_accepted_;
  if (retries > 0) {
    ++steps_retried_;
    smallest_dt_s_ = std::min(smallest_dt_s_, dt_s);
    cap_.set(dt_s);
  }
  cap_.grow(ts_.retry_growth_factor, models_dt_s);  // grows back per accepted step until the models' limit holds
}

template <int Dim>
void StepRetryModel<Dim>::exchange_history(HistoryArchive<Dim>& a) {
  cap_.exchange(a, "time_step_retry_cap_s");
  // The counts and the log (summary.json time_step_retries): only once a step was retried or
  // accepted unconverged. They record what happened, so the last good state after a rejected try
  // does not take them back.
  static const std::string counts = "time_step_retry_counts", smallest = "time_step_retry_smallest_dt_s",
                           log = "time_step_retry_log";
  const std::pair<const char*, std::int64_t*> count_keys[] = {
      {".retries", &retries_}, {".steps_retried", &steps_retried_}, {".unconverged_accepted", &unconverged_accepted_}};
  if (!a.loading()) {
    if (retries_ == 0 && unconverged_accepted_ == 0) return;
    for (auto [name, value] : count_keys) a.integer(counts + name, *value);
    if (std::isfinite(smallest_dt_s_)) a.scalar(smallest, smallest_dt_s_);
    a.text(log, log_text_);
    return;
  }
  if (a.rejected_try()) return;
  for (auto [name, value] : count_keys) *value = a.integer_or(counts + name, 0);
  smallest_dt_s_ = a.scalar_or(smallest, std::numeric_limits<Real>::infinity());
  log_text_ = a.text_or(log, {});
  logged_ = static_cast<std::size_t>(std::count(log_text_.begin(), log_text_.end(), '\n'));
}

template <int Dim>
std::optional<std::pair<std::string, JsonValue>> StepRetryModel<Dim>::summary(const RunProgress& /*run*/) const {
  JsonValue s = JsonValue::object();
  s.set("max_retries", static_cast<std::int64_t>(ts_.max_retries));
  s.set("retry_factor", ts_.retry_factor);
  s.set("retries", retries_);              // rejected tries (each one logged below, up to kLogLimit)
  s.set("steps_retried", steps_retried_);  // accepted steps that needed at least one retry
  s.set("unconverged_accepted", unconverged_accepted_);  // steps accepted unconverged, the retries spent
  s.set("smallest_retried_dt_s", std::isfinite(smallest_dt_s_) ? smallest_dt_s_ : 0.0);
  s.set("log_truncated", retries_ > static_cast<std::int64_t>(logged_));
  JsonValue entries = JsonValue::array();
  std::istringstream lines(log_text_);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream f(line);
    std::string time, step, dt, next, cause, reason;
    for (std::string* field : {&time, &step, &dt, &next, &cause}) std::getline(f, *field, '\t');
    std::getline(f, reason);
    JsonValue e = JsonValue::object();
    e.set("time_s", std::strtod(time.c_str(), nullptr));
    e.set("step", static_cast<std::int64_t>(std::stoll(step)));
    e.set("dt_tried_s", std::strtod(dt.c_str(), nullptr));
    e.set("cause", cause);
    e.set("reason", reason);
    e.set("dt_retried_s", std::strtod(next.c_str(), nullptr));
    entries.push_back(std::move(e));
  }
  s.set("log", entries);
  return std::pair{std::string("time_step_retries"), std::move(s)};
}

// ---- the models of a scene -----------------------------------------------------------------------

template <int Dim>
RunModels<Dim> make_run_models(const Scene& scene, ParticleSystem<Dim>& particles, NeighborSearch<Dim>& search,
                               ProbeSampler<Dim>& probes) {
  RunModels<Dim> models;
  FluidRunModel<Dim>* fluid = nullptr;
  SolidRunModel<Dim>* solid = nullptr;
  if (auto f = make_fluid<Dim>(scene, particles, search)) {
    models.push_back(std::make_unique<FluidRunModel<Dim>>(scene, std::move(f)));
    fluid = static_cast<FluidRunModel<Dim>*>(models.back().get());
  }
  if (auto s = make_solid<Dim>(scene, particles)) {
    models.push_back(std::make_unique<SolidRunModel<Dim>>(particles, std::move(s), fluid != nullptr));
    solid = static_cast<SolidRunModel<Dim>*>(models.back().get());
  }
  // Fluid and solid in one scene: the coupled step (src/interface, docs/coupling.md).
  if (fluid && solid)
    models.push_back(std::make_unique<CouplingRunModel<Dim>>(particles, *fluid, *solid, scene.coupling,
                                                             scene.particle_spacing_m, scene.time_step));
  models.push_back(std::make_unique<ProbeRunModel<Dim>>(particles, probes));
  return models;
}

template class FluidRunModel<2>;
template class FluidRunModel<3>;
template class SolidRunModel<2>;
template class SolidRunModel<3>;
template class CouplingRunModel<2>;
template class CouplingRunModel<3>;
template class ProbeRunModel<2>;
template class ProbeRunModel<3>;
template class StepRetryModel<2>;
template class StepRetryModel<3>;
template RunModels<2> make_run_models<2>(const Scene&, ParticleSystem<2>&, NeighborSearch<2>&, ProbeSampler<2>&);
template RunModels<3> make_run_models<3>(const Scene&, ParticleSystem<3>&, NeighborSearch<3>&, ProbeSampler<3>&);

}  // namespace mpsfsi
