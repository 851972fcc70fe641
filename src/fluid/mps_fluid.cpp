// SPDX-License-Identifier: MIT
#include "fluid/mps_fluid.hpp"

#include "core/lattice.hpp"
#include "core/numerical_failure.hpp"
#include "core/parallel.hpp"
#include "fluid/artificial_viscosity.hpp"
#include "fluid/boundary_pressure.hpp"
#include "fluid/dynamic_stabilisation.hpp"
#include "fluid/free_surface.hpp"
#include "fluid/particle_collision.hpp"
#include "fluid/ppe_solver.hpp"
#include "fluid/ppe_source.hpp"
#include "fluid/predictor.hpp"
#include "fluid/pressure_gradient.hpp"
#include "fluid/weakly_compressible.hpp"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace mpsfsi {

namespace {

/// Accumulates steady_clock time into one of the phase counters.
class PhaseTimer {
 public:
  explicit PhaseTimer(Real& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() { sink_ += std::chrono::duration<Real>(std::chrono::steady_clock::now() - start_).count(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  Real& sink_;
  std::chrono::steady_clock::time_point start_;
};

template <class T>
void resize_scratch(std::vector<T>& v, std::size_t n) {
  if (v.size() != n) v.resize(n);
}

}  // namespace

template <int Dim>
MpsFluid<Dim>::MpsFluid(ParticleSystem<Dim>& particles, FluidParams params, Real l0)
    : ps_(particles), params_(std::move(params)), l0_(l0) {
  params_.validate();
  if (!(l0 > 0) || !std::isfinite(l0)) throw std::invalid_argument("MpsFluid: particle spacing l0 must be > 0");
  kernels_ = FluidKernels::from(params_, l0_);
  auto& f = ps_.fields();
  const std::string name = "ppe_role";
  role_field_ = f.find(name) >= 0
                    ? f.template handle<std::uint8_t>(name)
                    : f.template add<std::uint8_t>(
                          FieldInfo{name, "1", true, false,
                                    "fluid PPE role: 0 inner, 1 free surface (p = 0), 2 isolated, 3 wall/solid row, "
                                    "4 excluded (dummy, hydrostatic)"},
                          std::uint8_t{4});
}

template <int Dim>
Real MpsFluid<Dim>::particle_mass() const {
  return mpsfsi::particle_mass<Dim>(params_.density_kg_m3, l0_);
}

template <int Dim>
void MpsFluid<Dim>::initialize(NeighborSearch<Dim>& search, bool hydrostatic_pressure) {
  if (!ps_.ranges_valid()) throw std::logic_error("MpsFluid::initialize: particle kinds are not sorted (call sort_by_kind)");
  const auto x = ps_[ps_.position];
  search.build(std::span<const VecD>(x.data(), x.size()), kernels_.max_re(), nl_);
  reference_ = measure_fluid_reference<Dim>(std::span<const VecD>(x.data(), x.size()), ps_.range(Kind::Fluid), nl_,
                                           kernels_, l0_);
  if (hydrostatic_pressure) {
    const VecD g = params_.gravity<Dim>();
    const Real gn = g.norm();
    auto p = ps_[ps_.pressure];
    if (gn > 0) {
      const VecD up = -g / gn;
      const Range fl = ps_.range(Kind::Fluid);
      const Real h_top = reduce_max(fl.begin, fl.end, [&](Index i) { return up.dot(x[i]); });
      for_each_index(0, ps_.size(), [&](Index i) {
        p[i] = std::max(Real{0}, params_.density_kg_m3 * gn * (h_top - up.dot(x[i])));
      });
    } else {
      std::fill(p.begin(), p.end(), Real{0});
    }
  }
  if (params_.pressure_model == PressureModel::WeaklyCompressible) {
    // The number density is the state of the weakly compressible model: start it where the
    // equation of state gives the initial pressure (n0 at p = 0).
    const EquationOfState eos = equation_of_state();
    const auto p = ps_[ps_.pressure];
    auto n = ps_[ps_.number_density];
    const Range fl = ps_.range(Kind::Fluid);
    for_each_index(fl.begin, fl.end, [&](Index i) { n[i] = eos.number_density(std::max(Real{0}, p[i])); });
  }
  last_max_acceleration_ = params_.gravity<Dim>().norm();
  initialized_ = true;
}

template <int Dim>
Real MpsFluid<Dim>::stable_dt(const FluidTimeStepLimits& limits) const {
  Real dt = limits.max_dt_s;
  const auto u = ps_[ps_.velocity];
  const Range fl = ps_.range(Kind::Fluid);
  const Real umax = reduce_max(fl.begin, fl.end, [&](Index i) { return u[i].norm(); }, 0.0);
  if (umax > 0) dt = std::min(dt, limits.courant_number * l0_ / umax);
  const Real amax = std::max(last_max_acceleration_, params_.gravity<Dim>().norm());
  if (amax > 0) dt = std::min(dt, limits.acceleration_factor * std::sqrt(l0_ / amax));
  // The pair viscosity's coefficient is (d + 2) nu_art (artificial_viscosity.hpp).
  const Real nu = params_.kinematic_viscosity_m2_s + (Dim + 2) * artificial_viscosity_m2_s();
  if (nu > 0) dt = std::min(dt, limits.viscous_factor * l0_ * l0_ / nu);
  if (params_.pressure_model == PressureModel::WeaklyCompressible)
    dt = std::min(dt, limits.acoustic_courant_number * l0_ / (params_.sound_speed_m_s + umax));
  return dt;
}

template <int Dim>
Real MpsFluid<Dim>::artificial_viscosity_m2_s() const {
  if (params_.pressure_model != PressureModel::WeaklyCompressible) return 0;
  // Monaghan's (1992) artificial viscosity alpha h c0 acts like nu = alpha h c0 / (2 (d + 2)); h -> l0.
  return params_.artificial_viscosity * params_.sound_speed_m_s * l0_ / (2 * (Dim + 2));
}

template <int Dim>
EquationOfState MpsFluid<Dim>::equation_of_state() const {
  return EquationOfState{params_.density_kg_m3, params_.sound_speed_m_s, params_.eos_exponent,
                         reference_.number_density.n0};
}

// ---- one step ----------------------------------------------------------------------------------------

template <int Dim>
FluidStepStats MpsFluid<Dim>::step(Real dt, NeighborSearch<Dim>& search) {
  if (!initialized_) throw std::logic_error("MpsFluid::step called before initialize()");
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("MpsFluid::step: dt must be > 0");
  FluidStepStats stats;
  const auto t0 = std::chrono::steady_clock::now();

  begin_step();                                    // r^n, u^n saved; kind ranges
  search_neighbors(dt, search, stats);             // CSR list at r^n, radius max re + skin
  if (params_.source == PpeSource::HsEcs)
    start_of_step_density_rate();                  // n^k, (Dn/Dt)^k for the ECS terms
  predict(dt);                                     // u* = u^n + dt (nu lap u + g), r* = r^n + dt u*
  collide(dt, stats);                              // Lee et al. (2011) pairwise collision on u*, r*
  ensure_neighbors_cover_prediction(search, stats);  // rebuild at r* if a particle outran the skin
  if (params_.pressure_model == PressureModel::Projection) {
    detect_free_surface(stats, ps_[ps_.number_density]);  // n*, N, NPCD at r* -> PPE roles
    assemble_pressure_equation(dt, stats);         // source term and SPD matrix
    solve_pressure_equation(stats);                // PCG, warm start from p^n
    finish_pressure(stats);                        // clamp p < 0, dummy pressure
  } else {
    weakly_compressible_pressure(dt, stats);       // n^{n+1} by continuity + diffusion, p = EOS(n)
  }
  correct(dt);                                     // pressure gradient -> u^{n+1}, r^{n+1}
  stabilise(dt, stats);                            // Tsuruta et al. (2013) dynamic stabilisation
  finish_stats(dt, stats);                         // diagnostics, ppe_role field

  time_s_ += dt;
  ++steps_;
  auto& tm = stats.timings;
  tm.total_s = std::chrono::duration<Real>(std::chrono::steady_clock::now() - t0).count();
  tm.other_s = std::max(Real{0}, tm.total_s - tm.neighbor_search_s - tm.ppe_assembly_s - tm.ppe_solve_s);
  return stats;
}

template <int Dim>
void MpsFluid<Dim>::begin_step() {
  if (!ps_.ranges_valid()) throw std::logic_error("MpsFluid::step: particle kinds are not contiguous");
  const Index n = ps_.size();
  fluid_ = ps_.range(Kind::Fluid);
  end_non_dummy_ = ps_.range(Kind::Dummy).begin;
  for (auto* v : {&x_n_, &u_n_, &du_, &accel_, &source_velocity_}) resize_scratch(*v, n);
  for (auto* v : {&n_k_, &dndt_k_, &dndt_star_, &divergence_, &source_, &p_hat_, &centroid_deviation_})
    resize_scratch(*v, n);
  resize_scratch(neighbor_count_, n);
  resize_scratch(fluid_nearby_, n);
  resize_scratch(roles_, n);
  if (params_.pressure_model == PressureModel::WeaklyCompressible) {
    resize_scratch(n_sum_, n);
    resize_scratch(pressure_roles_, n);
  }
  const auto x = ps_[ps_.position];
  const auto u = ps_[ps_.velocity];
  for_each_index(0, n, [&](Index i) {
    x_n_[i] = x[i];
    u_n_[i] = u[i];
  });
  solid_pair_fluid_momentum_ = VecD::Zero();
  if (!solid_inverse_mass_.empty()) {
    const auto solid = static_cast<std::size_t>(ps_.range(Kind::Solid).size());
    if (solid_inverse_mass_.size() != solid)
      throw std::logic_error("MpsFluid: set_solid_pair_reaction was given " + std::to_string(solid_inverse_mass_.size()) +
                             " inverse masses for " + std::to_string(solid) + " solid particles");
    solid_impulse_.assign(solid, VecD::Zero());
  }
}

template <int Dim>
std::optional<SolidPairReaction<Dim>> MpsFluid<Dim>::solid_pair_reaction() {
  if (solid_inverse_mass_.empty()) return std::nullopt;
  return SolidPairReaction<Dim>{ps_.range(Kind::Solid), solid_inverse_mass_, particle_mass(),
                                std::span<VecD>(solid_impulse_.data(), solid_impulse_.size()),
                                &solid_pair_fluid_momentum_};
}

template <int Dim>
void MpsFluid<Dim>::search_neighbors(Real dt, NeighborSearch<Dim>& search, FluidStepStats& stats) {
  PhaseTimer timer(stats.timings.neighbor_search_s);
  // Verlet list: built at x^b with radius max re + skin, it holds every pair within max re as long
  // as no particle has moved more than skin / 2 since x^b. This step's predictor moves a particle by
  // at most about dt (|u|max + dt |g|) (bounded again exactly after the predictor and collision, in
  // ensure_neighbors_cover_prediction). Skin: twice that with a safety factor, and at least
  // neighbor_skin_min_l0 l0, so that a list built at small dt (the weakly compressible model) serves
  // many steps. Rows are sorted by j and every loop cuts at its own re, so a reused list gives the
  // same sums, bit for bit, as a fresh one.
  const Index n = ps_.size();
  const Real umax = reduce_max(fluid_.begin, fluid_.end, [&](Index i) { return u_n_[i].norm(); }, 0.0);
  const Real gn = params_.gravity<Dim>().norm();
  const Real step_move = params_.neighbor_skin_safety * dt * (umax + dt * gn) + 1e-6 * l0_;
  if (list_valid_ && static_cast<Index>(x_list_.size()) == n) {
    const Real drift = reduce_max(0, n, [&](Index i) { return (x_n_[i] - x_list_[i]).squaredNorm(); }, 0.0);
    if (2 * (std::sqrt(drift) + step_move) < list_skin_) return;
  }
  list_skin_ = std::max(2 * step_move, params_.neighbor_skin_min_l0 * l0_);
  search.build(std::span<const VecD>(x_n_.data(), x_n_.size()), kernels_.max_re() + list_skin_, nl_);
  x_list_ = x_n_;
  list_valid_ = true;
  stats.neighbor_list_built = true;
}

template <int Dim>
void MpsFluid<Dim>::start_of_step_density_rate() {
  // n^k and (Dn/Dt)^k at r^n, u^n (OpenMps evaluates the ECS inputs before the predictor).
  const std::span<const VecD> x(x_n_.data(), x_n_.size());
  number_density<Dim>(x, nl_, kernels_.number_density, Range{0, end_non_dummy_}, n_k_);
  number_density_rate<Dim>(x, std::span<const VecD>(u_n_.data(), u_n_.size()), nl_, kernels_.number_density,
                           end_non_dummy_, dndt_k_, fluid_);
}

template <int Dim>
void MpsFluid<Dim>::predict(Real dt) {
  auto x = ps_[ps_.position];
  auto u = ps_[ps_.velocity];
  const ViscousLaplacian<Dim> lap{kernels_.laplacian, reference_.laplacian.n0, reference_.laplacian.lambda0,
                                  params_.laplacian};
  const auto reaction = solid_pair_reaction();
  predict_velocity<Dim>(std::span<const VecD>(x_n_.data(), x_n_.size()),
                        std::span<const VecD>(u_n_.data(), u_n_.size()), nl_, lap, params_.kinematic_viscosity_m2_s,
                        params_.gravity<Dim>(), dt, fluid_, u, reaction ? &*reaction : nullptr);
  if (const Real nu_art = artificial_viscosity_m2_s(); nu_art > 0) {
    // explicit, at (r^n, u^n) like the viscous term; accel_ is free until the corrector
    artificial_viscosity_acceleration<Dim>(std::span<const VecD>(x_n_.data(), x_n_.size()),
                                           std::span<const VecD>(u_n_.data(), u_n_.size()), nl_, kernels_.laplacian,
                                           reference_.laplacian.n0, reference_.laplacian.lambda0, nu_art, fluid_,
                                           std::span<VecD>(accel_.data(), accel_.size()));
    for_each_index(fluid_.begin, fluid_.end, [&](Index i) { u[i] += dt * accel_[i]; });
  }
  add_explicit_terms<Dim>({std::span<const VecD>(x_n_.data(), x_n_.size()), std::span<const VecD>(u_n_.data(), u_n_.size()),
                           nl_, fluid_, dt, l0_},
                          params_.terms, u);  // the optional terms of fluid_terms.hpp (sponge layer, ...)
  advance_positions<Dim>(std::span<const VecD>(x_n_.data(), x_n_.size()), std::span<const VecD>(u.data(), u.size()), dt,
                         fluid_, x);
}

template <int Dim>
void MpsFluid<Dim>::collide(Real dt, FluidStepStats& stats) {
  if (!params_.collision) return;
  const CollisionParams cp{params_.collision_distance_l0 * l0_, params_.collision_coefficient,
                           params_.collision_with_boundaries};
  const auto reaction = solid_pair_reaction();
  stats.collision_count = apply_particle_collision<Dim>(ps_[ps_.position], ps_[ps_.velocity], nl_, fluid_, cp, dt, du_,
                                                        reaction ? &*reaction : nullptr);
}

template <int Dim>
void MpsFluid<Dim>::ensure_neighbors_cover_prediction(NeighborSearch<Dim>& search, FluidStepStats& stats) {
  const auto x = ps_[ps_.position];
  const Index n = ps_.size();
  // Every pair within re at r* was within re + 2 d_max at x^b (d: displacement since the build).
  predicted_displacement_ =
      std::sqrt(reduce_max(0, n, [&](Index i) { return (x[i] - x_list_[i]).squaredNorm(); }, 0.0));
  if (2 * predicted_displacement_ < list_skin_) return;
  PhaseTimer timer(stats.timings.neighbor_search_s);
  search.build(std::span<const VecD>(x.data(), x.size()), kernels_.max_re() * (1 + 1e-9), nl_);
  for_each_index(0, n, [&](Index i) { x_list_[i] = x[i]; });
  list_skin_ = kernels_.max_re() * 1e-9;  // no margin left: the next step builds again
  stats.neighbor_list_rebuilt = true;
}

template <int Dim>
void MpsFluid<Dim>::detect_free_surface(FluidStepStats& stats, std::span<Real> n) {
  const auto x = ps_[ps_.position];
  const NeighborhoodStats nb{n, neighbor_count_, centroid_deviation_, fluid_nearby_};
  neighborhood_statistics<Dim>(std::span<const VecD>(x.data(), x.size()), nl_, kernels_.number_density,
                               kernels_.laplacian.re, fluid_, end_non_dummy_, nb);
  const SurfaceThresholds t{reference_.number_density.n0,
                            reference_.number_density.neighbor_count,
                            params_.surface_number_density_ratio,
                            params_.surface_confirmation,
                            params_.surface_neighbor_ratio,
                            params_.surface_centroid_deviation_l0 * l0_,
                            params_.isolated_neighbor_count};
  classify_ppe_roles(fluid_, end_non_dummy_, ps_.size(), nb, t, roles_);
  const Index total = ps_.size();
  stats.surface_count =
      reduce_sum<Index>(0, total, Index{0}, [&](Index i) { return roles_[i] == PpeRole::Surface ? Index{1} : Index{0}; });
  stats.isolated_count = reduce_sum<Index>(fluid_.begin, fluid_.end, Index{0},
                                           [&](Index i) { return roles_[i] == PpeRole::Isolated ? Index{1} : Index{0}; });
}

template <int Dim>
void MpsFluid<Dim>::assemble_pressure_equation(Real dt, FluidStepStats& stats) {
  PhaseTimer timer(stats.timings.ppe_assembly_s);
  const auto xs = ps_[ps_.position];
  const std::span<const VecD> x(xs.data(), xs.size());
  source_velocity<Dim>(ps_[ps_.velocity], fluid_, params_.gravity<Dim>(), dt, source_velocity_);
  const std::span<const VecD> u(source_velocity_.data(), source_velocity_.size());
  const auto n = ps_[ps_.number_density];
  const Real rho = params_.density_kg_m3;
  const std::span<const PpeRole> roles(roles_.data(), roles_.size());
  const Real s_c = params_.compressibility_1_pa * rho / (dt * dt);
  const bool incremental = params_.compressibility_form == CompressibilityForm::Incremental && s_c > 0;
  // The incremental compressibility's equation of state: volumetric strain -alpha_c p, i.e.
  // n = n0 (1 + K alpha_c p) with K the number density's strain sensitivity (mps_operators.hpp). The
  // density terms of the source aim at that, not at n0 (ppe_source.hpp, mixed_source).
  const auto p_old = ps_[ps_.pressure];
  const std::span<const Real> eos_pressure = incremental ? std::span<const Real>(p_old.data(), p_old.size())
                                                         : std::span<const Real>{};
  const Real k_eos = reference_.number_density.strain_sensitivity * params_.compressibility_1_pa;
  if (params_.source == PpeSource::Mixed) {
    velocity_divergence<Dim>(x, u, nl_, kernels_.gradient, reference_.gradient.n0, roles, divergence_, fluid_);
    mixed_source(roles, divergence_, std::span<const Real>(n.data(), n.size()), reference_.number_density.n0, rho, dt,
                 params_.mixed_source_gamma, source_, eos_pressure, k_eos);
  } else {
    number_density_rate<Dim>(x, u, nl_, kernels_.number_density, end_non_dummy_, dndt_star_, fluid_);
    hs_ecs_source(roles, dndt_star_, n_k_, dndt_k_, reference_.number_density.n0, rho, dt, source_, eos_pressure, k_eos);
  }
  if (incremental) {
    // <lap p> - s (p - p^n) = RHS  <=>  <lap p> - s p = RHS - s p^n: p^n is the pressure field now.
    for_each_index(0, ps_.size(), [&](Index i) {
      if (is_ppe_unknown(roles_[i])) source_[i] -= s_c * p_old[i];
    });
  }
  const PpeMatrixTerms<Dim> terms{kernels_.laplacian,
                                  reference_.laplacian.n0,
                                  reference_.laplacian.lambda0,
                                  params_.laplacian,
                                  s_c,
                                  rho,
                                  params_.gravity<Dim>()};
  assemble_ppe<Dim>(x, nl_, roles, source_, {}, terms, ppe_);
  stats.ppe_unknowns = static_cast<Index>(ppe_.particle_of_row.size());
  stats.boundary_rows = static_cast<Index>(std::count_if(ppe_.particle_of_row.begin(), ppe_.particle_of_row.end(),
                                                         [&](Index i) { return roles_[i] == PpeRole::Boundary; }));
}

template <int Dim>
void MpsFluid<Dim>::solve_pressure_equation(FluidStepStats& stats) {
  PhaseTimer timer(stats.timings.ppe_solve_s);
  const auto p = ps_[ps_.pressure];
  const Index rows = static_cast<Index>(ppe_.particle_of_row.size());
  p_unknowns_.resize(rows);
  for_each_index(0, rows, [&](Index k) { p_unknowns_[k] = p[ppe_.particle_of_row[k]]; });  // warm start p^n
  const PpeSolveStats s = solve_ppe(ppe_.matrix, ppe_.rhs, params_.preconditioner, params_.ppe_relative_tolerance,
                                    params_.ppe_max_iterations, p_unknowns_,
                                    boomer_amg_settings(params_.amg_coarsening, params_.amg_strong_threshold, Dim));
  stats.ppe_iterations = s.iterations;
  stats.ppe_relative_residual = s.relative_residual;
  stats.ppe_converged = s.converged;
  if (!p_unknowns_.allFinite()) fail("the PPE solution is not finite", "finite pressure");
  if (!s.converged && params_.fail_on_ppe_nonconvergence) {
    std::ostringstream what, limit;
    what << "the pressure Poisson equation did not converge: relative residual " << s.relative_residual << " after "
         << s.iterations << " iterations (" << rows << " unknowns)";
    limit << "relative residual <= " << params_.ppe_relative_tolerance << " within " << params_.ppe_max_iterations
          << " iterations";
    fail(what.str(), limit.str());
  }
}

template <int Dim>
void MpsFluid<Dim>::finish_pressure(FluidStepStats& stats) {
  auto p = ps_[ps_.pressure];
  const Index n = ps_.size();
  for_each_index(0, n, [&](Index i) {
    if (roles_[i] == PpeRole::Surface || roles_[i] == PpeRole::Isolated) p[i] = 0;  // Dirichlet / no row
  });
  const Index rows = static_cast<Index>(ppe_.particle_of_row.size());
  for_each_index(0, rows, [&](Index k) { p[ppe_.particle_of_row[k]] = p_unknowns_[k]; });
  const std::span<const PpeRole> roles(roles_.data(), roles_.size());
  if (params_.clamp_negative_pressure) stats.clamped_count = clamp_negative_pressure(roles, p);
  const auto x = ps_[ps_.position];
  extrapolate_excluded_pressure<Dim>(std::span<const VecD>(x.data(), x.size()), nl_, roles, kernels_.gradient,
                                     params_.density_kg_m3, params_.gravity<Dim>(), params_.clamp_negative_pressure, p);
}

template <int Dim>
void MpsFluid<Dim>::weakly_compressible_pressure(Real dt, FluidStepStats& stats) {
  const auto xs = ps_[ps_.position];
  const std::span<const VecD> x(xs.data(), xs.size());
  // Roles as the projection model finds them (isolated fluid, interface rows for the coupling's
  // counts, the "ppe_role" output), from the summation density at r* in scratch: n itself is state.
  detect_free_surface(stats, std::span<Real>(n_sum_.data(), n_sum_.size()));

  PhaseTimer timer(stats.timings.ppe_assembly_s);  // the profile's "pressure" part for this model
  const auto us = ps_[ps_.velocity];
  auto n = ps_[ps_.number_density];
  const Real n0 = reference_.number_density.n0;
  const std::span<const PpeRole> roles(roles_.data(), roles_.size());
  // The rate at (r^n, u^n) makes the update symplectic Euler (n from the old velocity, u from the new
  // pressure; e.g. Monaghan 2005, Rep. Prog. Phys. 68, §8): fluid at rest stays at rest. At (r*, u*)
  // the predictor's g dt is seen without the pressure that cancels it, so a resting particle next to
  // a wall compresses every step and the still column rises off its floor at |g| dt (docs/fluid.md §15).
  if (params_.continuity_at_start_of_step)
    number_density_rate<Dim>(std::span<const VecD>(x_n_.data(), x_n_.size()), std::span<const VecD>(u_n_.data(), u_n_.size()),
                             nl_, kernels_.number_density, fluid_.end, dndt_star_, fluid_);
  else
    number_density_rate<Dim>(x, std::span<const VecD>(us.data(), us.size()), nl_, kernels_.number_density,
                             fluid_.end, dndt_star_, fluid_);
  const Real kappa = params_.number_density_diffusion * params_.sound_speed_m_s * l0_;
  number_density_diffusion<Dim>(x, nl_, std::span<const Real>(n.data(), n.size()), roles, fluid_, kernels_.laplacian,
                                n0, reference_.laplacian.n0, reference_.laplacian.lambda0,
                                kappa, params_.gravity<Dim>(), params_.sound_speed_m_s, divergence_);
  const EquationOfState eos = equation_of_state();
  auto p = ps_[ps_.pressure];
  for_each_index(fluid_.begin, fluid_.end, [&](Index i) {
    if (roles_[i] == PpeRole::Isolated) {
      n[i] = n0;  // a lone droplet carries no pressure and rejoins at rest density
      p[i] = 0;
      return;
    }
    n[i] += dt * (dndt_star_[i] + divergence_[i]);
    // Free surface: the Dirichlet p = 0 of Koshizuka & Oka (1996), as in the explicit MPS of Oochi,
    // Koshizuka & Sakai (2010) and Shakibaeinia & Jin (2010). The repulsive gradient p_j - phat_i sees
    // differences only, so without it nothing fixes the absolute pressure level: the surface layer,
    // half supported by its one-sided stencil, sinks, raises n there and the level (docs/fluid.md §15).
    if (params_.free_surface_dirichlet && roles_[i] == PpeRole::Surface) n[i] = n0;
    p[i] = eos.pressure(n[i]);
  });
  for (Index i = fluid_.begin; i < fluid_.end; ++i)
    if (!std::isfinite(n[i]) || !(n[i] > 0)) fail("the number density left (0, inf) in the continuity update", "0 < n < inf", i);
  // Every non-fluid particle takes the fluid's pressure by hydrostatic extrapolation.
  for_each_index(0, ps_.size(), [&](Index i) {
    pressure_roles_[i] = fluid_.contains(i) ? (roles_[i] == PpeRole::Isolated ? PpeRole::Isolated : PpeRole::Inner)
                                            : PpeRole::Excluded;
  });
  const std::span<const PpeRole> pr(pressure_roles_.data(), pressure_roles_.size());
  if (params_.clamp_negative_pressure) stats.clamped_count = clamp_negative_pressure(pr, p);
  extrapolate_excluded_pressure<Dim>(x, nl_, pr, kernels_.gradient, params_.density_kg_m3, params_.gravity<Dim>(),
                                     params_.clamp_negative_pressure, p);
}

template <int Dim>
void MpsFluid<Dim>::stabilise(Real dt, FluidStepStats& stats) {
  if (!params_.dynamic_stabilisation) return;
  const DynamicStabilisationParams dp{params_.dynamic_stabilisation_distance_l0 * l0_, reference_.number_density.n0};
  const auto reaction = solid_pair_reaction();
  stats.stabilised_count = apply_dynamic_stabilisation<Dim>(ps_[ps_.position], ps_[ps_.velocity], nl_, fluid_, dp, dt,
                                                            du_, reaction ? &*reaction : nullptr);
}

template <int Dim>
void MpsFluid<Dim>::correct(Real dt) {
  auto x = ps_[ps_.position];
  auto u = ps_[ps_.velocity];
  const auto p = ps_[ps_.pressure];
  PressureGradientTerms terms{kernels_.gradient, reference_.gradient.n0, params_.gradient, params_.density_kg_m3,
                              params_.gc_min_rcond};
  if (pressure_coupling_) terms.coupled = ps_.range(Kind::Solid);  // fluid-solid pairs come from the hook
  pressure_gradient_acceleration<Dim>(std::span<const VecD>(x.data(), x.size()), nl_,
                                      std::span<const Real>(p.data(), p.size()), fluid_, terms, p_hat_, accel_);
  if (pressure_coupling_) {
    // The momentum budget of a coupled step needs the fluid gradient's own net impulse apart from
    // the coupling's (one reduction; fluid-only runs skip it).
    pressure_gradient_impulse_ = (particle_mass() * dt) * reduce_sum<VecD>(fluid_.begin, fluid_.end, VecD::Zero(),
                                                                          [&](Index i) { return accel_[i]; });
    pressure_coupling_(dt, std::span<VecD>(accel_.data(), accel_.size()));
  }
  apply_pressure_correction<Dim>(accel_, dt, fluid_, u, x);
}

template <int Dim>
void MpsFluid<Dim>::finish_stats(Real dt, FluidStepStats& stats) {
  const auto u = ps_[ps_.velocity];
  const auto n = ps_[ps_.number_density];
  const Real n0 = reference_.number_density.n0;
  const Index fb = fluid_.begin, fe = fluid_.end;
  stats.max_speed_m_s = reduce_max(fb, fe, [&](Index i) { return u[i].norm(); }, 0.0);
  if (!std::isfinite(stats.max_speed_m_s)) {
    Index bad = fb;
    while (bad < fe && u[bad].allFinite()) ++bad;
    fail("a fluid velocity is not finite after the pressure correction", "finite velocity", bad);
  }
  stats.max_acceleration_m_s2 = reduce_max(fb, fe, [&](Index i) { return (u[i] - u_n_[i]).norm() / dt; }, 0.0);
  last_max_acceleration_ = stats.max_acceleration_m_s2;
  const Real inf = std::numeric_limits<Real>::infinity();
  const Real max_ratio =
      reduce_max(fb, fe, [&](Index i) { return roles_[i] == PpeRole::Isolated ? -inf : n[i] / n0; });
  const Real min_ratio =
      -reduce_max(fb, fe, [&](Index i) { return roles_[i] == PpeRole::Isolated ? -inf : -n[i] / n0; });
  stats.max_number_density_ratio = std::isfinite(max_ratio) ? max_ratio : 1;
  stats.min_number_density_ratio = std::isfinite(min_ratio) ? min_ratio : 1;
  // (count, sum of n/n0) of the inner fluid in one reduction.
  using CountSum = Eigen::Matrix<Real, 2, 1>;
  const CountSum inner = reduce_sum<CountSum>(fb, fe, CountSum::Zero(), [&](Index i) -> CountSum {
    return roles_[i] == PpeRole::Inner ? CountSum(1.0, n[i] / n0) : CountSum::Zero();
  });
  stats.mean_inner_number_density_ratio = inner[0] > 0 ? inner[1] / inner[0] : 1;
  auto role_out = ps_[role_field_];
  for_each_index(0, ps_.size(), [&](Index i) { role_out[i] = static_cast<std::uint8_t>(roles_[i]); });
}

template <int Dim>
void MpsFluid<Dim>::fail(const std::string& what, const std::string& limit, std::int64_t particle) const {
  FailureSite site;
  site.time_s = time_s_;
  site.step = steps_;
  if (particle >= 0 && particle < static_cast<std::int64_t>(ps_.size())) {
    const Index i = static_cast<Index>(particle);
    site.particle = particle;
    site.particle_id = ps_[ps_.id][i];
    site.kind = std::string(kind_name(ps_[ps_.kind][i]));
    std::ostringstream pos;
    pos << ps_[ps_.position][i].transpose();
    site.position = pos.str();
  }
  throw NumericalFailure(site, what, limit);
}

template class MpsFluid<2>;
template class MpsFluid<3>;

}  // namespace mpsfsi
