// SPDX-License-Identifier: MIT
// The MPS fluid step: one semi-implicit projection step of Koshizuka & Oka (1996) with the
// Tanaka-Masunaga / Khayyer-Gotoh enhancements chosen in FluidParams (method.md §1, §7), or, with
// FluidParams::pressure_model = WeaklyCompressible, the explicit weakly compressible step (the same
// predictor, collision, gradient and stabilisation; pressure from weakly_compressible.hpp instead of
// the PPE; docs/fluid.md §15). One class for both pressure models, named for what it is (it was
// ProjectionFluid): the two share every term file and differ only in the pressure phase of step().
//
// Usage (the time loop owns the particles and the neighbour search):
//   MpsFluid<2> fluid(particles, params, l0);   // registers the field "ppe_role"
//   fluid.initialize(search, /*hydrostatic_pressure=*/true);
//   while (t < t_end) {
//     const Real dt = fluid.stable_dt(limits);
//     const FluidStepStats s = fluid.step(dt, search);  // moves fluid particles, writes p and n
//     t += dt;
//   }
// The particle container may be reordered between steps (kinds stay contiguous): the fluid keeps
// no per-particle state outside registered fields.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/particles.hpp"
#include "core/types.hpp"
#include "fluid/fluid_params.hpp"
#include "fluid/solid_pair_reaction.hpp"
#include "fluid/fluid_reference.hpp"
#include "fluid/ppe_assembly.hpp"
#include "fluid/ppe_role.hpp"
#include "fluid/weakly_compressible.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace mpsfsi {

/// Wall-clock seconds (std::chrono::steady_clock) spent in each phase of one step.
struct FluidStepTimings {
  Real neighbor_search_s = 0;
  Real ppe_assembly_s = 0;  ///< source term + matrix
  Real ppe_solve_s = 0;     ///< preconditioner set-up + CG
  Real other_s = 0;         ///< predictor, collision, surface detection, corrector, diagnostics
  Real total_s = 0;
};

struct FluidStepStats {
  int ppe_iterations = 0;
  Real ppe_relative_residual = 0;  ///< |b - A p| / |b| of the accepted pressure
  bool ppe_converged = true;
  Index ppe_unknowns = 0;          ///< inner fluid + boundary rows
  Index boundary_rows = 0;         ///< wall / solid rows among the unknowns
  Index surface_count = 0;         ///< Dirichlet p = 0 particles (fluid and boundary)
  Index isolated_count = 0;        ///< fluid particles with too few neighbours
  Index collision_count = 0;       ///< fluid particles whose velocity the collision model changed
  Index stabilised_count = 0;      ///< fluid particles moved by dynamic stabilisation
  Index clamped_count = 0;         ///< negative pressures set to 0
  Real min_number_density_ratio = 1;  ///< min n*/n0 over non-isolated fluid
  Real mean_inner_number_density_ratio = 1;  ///< mean n*/n0 over inner (not surface) fluid: the volume measure
  Real max_number_density_ratio = 1;  ///< max n*/n0 over non-isolated fluid
  Real max_speed_m_s = 0;             ///< max |u^{n+1}| over fluid
  Real max_acceleration_m_s2 = 0;     ///< max |u^{n+1} - u^n| / dt over fluid
  bool neighbor_list_built = false;   ///< the Verlet list was built at r^n (not reused from an earlier step)
  bool neighbor_list_rebuilt = false; ///< the skin was exceeded and the list rebuilt at r*
  FluidStepTimings timings;
};

template <int Dim>
class MpsFluid {
 public:
  using VecD = Vec<Dim>;

  /// Registers the output field "ppe_role" (uint8, see PpeRole; not checkpointed: recomputed every
  /// step). Throws std::invalid_argument for bad parameters or l0 <= 0.
  MpsFluid(ParticleSystem<Dim>& particles, FluidParams params, Real l0);

  /// Measures n0, lambda0 and N0 on the current (initial) arrangement and, when asked, sets the
  /// hydrostatic pressure p = rho |g| (h_top - h) (h: height against gravity, h_top: highest fluid
  /// particle) on every particle as the first warm start. Call once, before the first step, with
  /// kinds sorted (ParticleSystem::sort_by_kind).
  void initialize(NeighborSearch<Dim>& search, bool hydrostatic_pressure = false);

  /// One projection step of length dt [s]. Throws NumericalFailure when the PPE does not converge
  /// (if params.fail_on_ppe_nonconvergence) or a value becomes non-finite.
  FluidStepStats step(Real dt, NeighborSearch<Dim>& search);

  /// Largest stable step: min(C l0/max|u|, c sqrt(l0/max|a|), f l0^2/nu, max_dt), where max|a| is
  /// that of the last step but at least |g|.
  [[nodiscard]] Real stable_dt(const FluidTimeStepLimits& limits) const;

  /// Fluid-solid coupling hook (src/interface/coupled_step.hpp, docs/coupling.md). When set, the
  /// corrector leaves out every pair of a fluid particle with a Kind::Solid particle (and gives the
  /// fluid particles next to the solid the symmetric-sum form, see pressure_gradient.hpp), then calls
  /// add_acceleration(dt, accel) between the pressure gradient and the velocity/position update, with
  /// the pressure of this step in the pressure field and the fluid at r*. accel has one entry per
  /// particle; only fluid entries are used. An empty function removes the coupling.
  using PressureCoupling = std::function<void(Real dt, std::span<VecD> accel)>;
  void set_pressure_coupling(PressureCoupling add_acceleration) { pressure_coupling_ = std::move(add_acceleration); }

  /// Makes the explicit pair terms with Kind::Solid partners (collision, viscosity, dynamic
  /// stabilisation) act on both particles (solid_pair_reaction.hpp): `inverse_mass_1_kg` holds 1/m
  /// per solid particle (in range(Solid) order; 0 for a clamped or prescribed particle). Empty:
  /// solid partners are immovable like walls (fluid-only use).
  void set_solid_pair_reaction(std::vector<Real> inverse_mass_1_kg) { solid_inverse_mass_ = std::move(inverse_mass_1_kg); }
  /// The momentum those pair terms gave each solid particle in the last step, J_s [N s; 2D: N s/m]
  /// (range(Solid) order; empty without set_solid_pair_reaction).
  [[nodiscard]] std::span<const VecD> solid_pair_impulse() const { return solid_impulse_; }
  /// sum_f m_f du_f of the same pairs, measured on the fluid side in the last step (= -sum_s J_s).
  [[nodiscard]] const VecD& solid_pair_fluid_momentum() const { return solid_pair_fluid_momentum_; }
  /// dt sum_f m_f a_f of the fluid's own pressure gradient in the last step (its fluid-fluid and
  /// fluid-wall pairs, not the coupling's) [N s; 2D: N s/m]: with no walls, the momentum error of a
  /// gradient that is not antisymmetric (GC, docs/fluid.md §9), zero to round-off
  /// for the symmetric sum. Computed only while a pressure coupling is set (zero otherwise).
  [[nodiscard]] const VecD& pressure_gradient_net_impulse() const { return pressure_gradient_impulse_; }

  [[nodiscard]] const FluidParams& params() const { return params_; }
  [[nodiscard]] const FluidKernels& kernels() const { return kernels_; }
  [[nodiscard]] const FluidReference& reference() const { return reference_; }
  [[nodiscard]] Real particle_spacing() const { return l0_; }
  /// Tait's equation of state of the weakly compressible model (n0 of the number-density kernel).
  [[nodiscard]] EquationOfState equation_of_state() const;
  /// nu_art = alpha c0 l0 / (2 (d + 2)) of the weakly compressible model's pair viscosity
  /// (artificial_viscosity.hpp) [m^2/s]; 0 for the projection model.
  [[nodiscard]] Real artificial_viscosity_m2_s() const;
  /// m = rho l0^d [kg] (per unit depth in 2D).
  [[nodiscard]] Real particle_mass() const;
  [[nodiscard]] FieldHandle<std::uint8_t> ppe_role_field() const { return role_field_; }
  /// Neighbour list of the last step (built at r^n, radius max re + skin, or at r* after a rebuild).
  [[nodiscard]] const NeighborList& neighbors() const { return nl_; }
  /// Time [s] and number of steps taken so far (used in failure messages).
  [[nodiscard]] Real time() const { return time_s_; }
  [[nodiscard]] std::int64_t steps() const { return steps_; }
  /// Sets the clock back (time and step count as read from time() and steps() before a step), for a
  /// caller that restores the particle state to re-do that step (src/interface/coupled_step.hpp).
  void set_clock(Real time_s, std::int64_t steps) {
    time_s_ = time_s;
    steps_ = steps;
  }
  /// max |u^{n+1} - u^n| / dt of the last step, which the next stable_dt uses (checkpointed, so a
  /// restarted run picks the same step).
  [[nodiscard]] Real last_max_acceleration() const { return last_max_acceleration_; }
  void set_last_max_acceleration(Real a_m_s2) { last_max_acceleration_ = a_m_s2; }

 private:
  // The terms of one step, in order.
  void begin_step();
  void search_neighbors(Real dt, NeighborSearch<Dim>& search, FluidStepStats& stats);
  void start_of_step_density_rate();
  void predict(Real dt);
  void collide(Real dt, FluidStepStats& stats);
  void ensure_neighbors_cover_prediction(NeighborSearch<Dim>& search, FluidStepStats& stats);
  void detect_free_surface(FluidStepStats& stats, std::span<Real> n_star);  ///< n* written to n_star
  void assemble_pressure_equation(Real dt, FluidStepStats& stats);
  void solve_pressure_equation(FluidStepStats& stats);
  void finish_pressure(FluidStepStats& stats);
  void weakly_compressible_pressure(Real dt, FluidStepStats& stats);
  void correct(Real dt);
  void stabilise(Real dt, FluidStepStats& stats);
  void finish_stats(Real dt, FluidStepStats& stats);

  [[noreturn]] void fail(const std::string& what, const std::string& limit, std::int64_t particle = -1) const;

  ParticleSystem<Dim>& ps_;
  FluidParams params_;
  Real l0_;
  FluidKernels kernels_;
  FluidReference reference_;
  FieldHandle<std::uint8_t> role_field_;
  bool initialized_ = false;
  Real time_s_ = 0;
  std::int64_t steps_ = 0;
  Real last_max_acceleration_ = 0;
  PressureCoupling pressure_coupling_;
  std::vector<Real> solid_inverse_mass_;  ///< empty: no reaction on the solid
  std::vector<VecD> solid_impulse_;
  VecD solid_pair_fluid_momentum_ = VecD::Zero();
  VecD pressure_gradient_impulse_ = VecD::Zero();
  [[nodiscard]] std::optional<SolidPairReaction<Dim>> solid_pair_reaction();

  // per-step scratch (recomputed every step, so reordering between steps is harmless)
  NeighborList nl_;
  Real list_skin_ = 0;
  bool list_valid_ = false;         ///< nl_ was built here (false after construction: first step builds)
  std::vector<VecD> x_list_;        ///< positions at the last build of nl_
  Real predicted_displacement_ = 0;
  Range fluid_{};
  Index end_non_dummy_ = 0;
  std::vector<VecD> x_n_, u_n_, du_, accel_, source_velocity_;
  std::vector<Real> n_k_, dndt_k_, dndt_star_, divergence_, source_, p_hat_, centroid_deviation_;
  std::vector<std::int32_t> neighbor_count_;
  std::vector<std::uint8_t> fluid_nearby_;
  std::vector<Real> n_sum_;                ///< weakly compressible: summation density at r* (roles only)
  std::vector<PpeRole> pressure_roles_;    ///< weakly compressible: fluid roles, everything else Excluded
  std::vector<PpeRole> roles_;  ///< copied to the "ppe_role" field at the end of the step
  PpeSystem ppe_;
  Eigen::VectorXd p_unknowns_;
};

extern template class MpsFluid<2>;
extern template class MpsFluid<3>;

}  // namespace mpsfsi
