// SPDX-License-Identifier: MIT
// Pressure-gradient corrector of the projection step (method.md §1.2, §1.3 step 3):
//   a_i = -(1/rho) <grad p>_i,   u^{n+1} = u* + dt a_i,   r^{n+1} = r* + dt (u^{n+1} - u*) = r* + dt^2 a_i
// for every fluid particle (Isolated ones included: their own p is 0, and receiving the pair terms of
// their few neighbours keeps the pair forces equal and opposite; with neighbours at p ~ 0 that is
// ballistic motion). Every kind enters the sum with its pressure (walls from the PPE, dummies
// extrapolated), with
//   <grad p>_i = (d/n0) sum_j s_ij r_ij w_ij / r^2,
//   s_ij = (p_i + p_j) - (phat_i + phat_j)   CMPS, Khayyer & Gotoh (2008)
//        = p_i + p_j                         symmetric sum (antisymmetric, no local-minimum shift)
//        = p_j - phat_i                      Koshizuka & Oka (1996)
// and the GC form (1/n0) sum_j (p_j - p_i) w_ij C_i r_ij / r^2 (Khayyer & Gotoh 2011), which falls back
// to the Koshizuka form where C_i is ill-conditioned. phat_i = min(p_i, p_j : r_ij < re).
// The CMPS and symmetric-sum pair terms are symmetric in (i, j) and multiply r_ij, so the force of j
// on i is exactly minus the force of i on j: fluid linear momentum is conserved to round-off.
// Fluid-solid coupling (terms.coupled, docs/coupling.md): a fluid particle with a neighbour in the
// `coupled` range (the elastic solid) takes the symmetric-sum form p_i + p_j for ALL its neighbours
// (consistent for a linear p on a full neighbourhood, whatever the kinds), and the pairs with coupled
// particles are skipped here: src/interface/coupling_force evaluates them once, adds them to this
// acceleration and gives the solid the opposite force. (Mixing a difference form for fluid pairs
// with the sum form for solid pairs would leave a spurious 2 p_i sum_solid r_ij w / r^2.) Empty
// range (default): unchanged behaviour.
// Caution, measured (docs/fluid.md): on a regular lattice the CMPS term is constant for a linear p,
// so CMPS returns a zero gradient in a hydrostatic interior.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"
#include "fluid/fluid_params.hpp"

#include <span>

namespace mpsfsi {

struct PressureGradientTerms {
  Weight weight;  ///< gradient kernel (re_grad)
  Real n0 = 0;    ///< n0 of the gradient kernel
  PressureGradientForm form = PressureGradientForm::Antisymmetric;
  Real density_kg_m3 = 1000;
  Real gc_min_rcond = 0.2;
  Range coupled{};  ///< particles whose pair terms with fluid the coupling supplies (empty: none)
};

/// accel[i] = -(1/rho) <grad p>_i for i in `fluid`. p_hat is scratch with one entry per particle.
template <int Dim>
void pressure_gradient_acceleration(std::span<const Vec<Dim>> x, const NeighborList& nl, std::span<const Real> p,
                                    Range fluid, const PressureGradientTerms& terms, std::span<Real> p_hat,
                                    std::span<Vec<Dim>> accel);

/// u[i] += dt a[i], x[i] += dt^2 a[i] for i in `fluid`.
template <int Dim>
void apply_pressure_correction(std::span<const Vec<Dim>> accel, Real dt, Range fluid, std::span<Vec<Dim>> u,
                               std::span<Vec<Dim>> x);

}  // namespace mpsfsi
