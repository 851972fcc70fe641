// SPDX-License-Identifier: MIT
// Pressure after the solve: the negative-pressure clamp and the pressure of Excluded particles
// (dummies, deep solid, walls without fluid) that enter the pressure gradient (method.md §1.4).
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"
#include "fluid/ppe_role.hpp"

#include <span>

namespace mpsfsi {

/// p_i < 0 -> 0 for every particle with a PPE pressure (standard MPS; polymps
/// setZeroOnNegativePressure). No cavitation physics: a documented limitation. Returns how many
/// values were clamped.
Index clamp_negative_pressure(std::span<const PpeRole> roles, std::span<Real> p);

/// Hydrostatic extrapolation to Excluded particles e (polymps extrapolatePressParticlesWallDummy):
///   p_e = sum_j w_ej (p_j + rho g.(x_e - x_j)) / sum_j w_ej   over j with a PPE pressure,
/// the same hydrostatic value the PPE assumed for them; p_e = 0 without such neighbours; clamped at 0
/// when `clamp`. Gather over e only, so there are no races.
template <int Dim>
void extrapolate_excluded_pressure(std::span<const Vec<Dim>> x, const NeighborList& nl, std::span<const PpeRole> roles,
                                   const Weight& w, Real rho, const Vec<Dim>& g, bool clamp, std::span<Real> p);

}  // namespace mpsfsi
