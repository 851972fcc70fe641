// SPDX-License-Identifier: MIT
// One coupled fluid-solid step (method.md §3, §7; docs/coupling.md). Staggered, one PPE per step:
//
//   1. The solid's velocity field holds vbar (the average velocity of its last sub-cycle; at the
//      start its initial velocity) while the fluid steps, so that the fluid's PPE source
//      (ppe_source.hpp source_velocity: u_b + dt g for non-fluid particles) and its collision see
//      the velocity with which the solid swept its volume.
//   2. Fluid step (ProjectionFluid::step) with the solid at its current positions x^n: predictor,
//      collision, surface detection and interface detection (solid PPE roles, interface_layer.hpp),
//      PPE solve, clamp, hydrostatic pressure of deep solid particles.
//   3. Inside the corrector (ProjectionFluid::set_pressure_coupling): the fluid-solid pressure pair
//      terms, once per pair (coupling_force.hpp): +a to the fluid, F_C = -m_f a to the solid's
//      external force field.
//   4. The solid's own end-of-step velocity is put back; solid sub-cycling over dt_f with F_C
//      fixed (solid_subcycling.hpp) gives x^{n+1} and the new vbar.
//   5. Interface work: W += sum_s F_C,s . vbar_s dt_f (the power the fluid does on the solid).
#pragma once

#include "core/neighbor_list.hpp"
#include "core/particles.hpp"
#include "core/types.hpp"
#include "fluid/projection_fluid.hpp"
#include "interface/interface_layer.hpp"
#include "solid/elastic_solid.hpp"

#include <vector>

namespace mpsfsi {

template <int Dim>
struct CoupledStepStats {
  FluidStepStats fluid;
  SolidStepStats solid;      ///< substeps: sub-steps in this fluid step
  InterfaceCounts interface;
  Index coupling_pairs = 0;  ///< fluid-solid pairs inside re_grad
  Vec<Dim> coupling_force_n = Vec<Dim>::Zero();  ///< sum_s F_C,s [N; 2D: N/m]
  Real interface_power_w = 0;                     ///< sum_s F_C,s . vbar_s [W; 2D: W/m]
};

template <int Dim>
class CoupledStep {
 public:
  using VecD = Vec<Dim>;

  /// Both models must be initialised, on the same particle system. Installs the pressure coupling
  /// hook on `fluid` (removed by the destructor).
  CoupledStep(ParticleSystem<Dim>& particles, ProjectionFluid<Dim>& fluid, ElasticSolid<Dim>& solid);
  ~CoupledStep();
  CoupledStep(const CoupledStep&) = delete;
  CoupledStep& operator=(const CoupledStep&) = delete;

  /// One fluid step of dt [s] with the solid sub-cycled inside it (steps 1-5 above).
  CoupledStepStats<Dim> advance(Real dt, NeighborSearch<Dim>& search);

  /// Sum of m u over fluid and solid [kg m/s; 2D: per metre of span].
  [[nodiscard]] VecD total_linear_momentum() const;
  /// Work done by the fluid pressure on the solid since construction [J; 2D: J/m].
  [[nodiscard]] Real interface_work_j() const { return interface_work_j_; }
  /// vbar of solid particle k = i - range(Solid).begin [m/s].
  [[nodiscard]] const std::vector<VecD>& average_solid_velocity() const { return vbar_; }

 private:
  void add_coupling(Real dt, std::span<VecD> fluid_accel);

  ParticleSystem<Dim>& ps_;
  ProjectionFluid<Dim>& fluid_;
  ElasticSolid<Dim>& solid_;
  std::vector<VecD> vbar_, v_end_, force_;
  Index last_pairs_ = 0;
  Real interface_work_j_ = 0;
};

extern template class CoupledStep<2>;
extern template class CoupledStep<3>;

}  // namespace mpsfsi
