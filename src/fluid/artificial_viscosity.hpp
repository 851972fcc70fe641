// SPDX-License-Identifier: MIT
// Artificial viscosity of the weakly compressible model (weakly_compressible.hpp, docs/fluid.md §15):
// the MPS analogue of Monaghan's (1992) pair viscosity, acting only between fluid particles that
// approach each other, along the line between them:
//   a_i = nu_art (d + 2) (2d / (lambda0 n0)) sum_{j fluid, u_ij . r_ij < 0} (u_ij . e_ij) e_ij w_ij,
//   nu_art = alpha c0 l0 / (2 (d + 2)),   u_ij = u_j - u_i,  e_ij = r_ij / |r_ij|.
// Pair terms are equal and opposite (momentum is conserved) and remove kinetic energy of the
// relative normal motion only: shear flow, rigid motion and receding pairs feel nothing, so the
// acoustic noise of the explicit pressure is damped without the wall drag of a plain viscosity
// (a Laplacian viscosity nu_art slowed the Lobovsky dam-break front by 12 % at 0.3 s). The factor
// (d + 2) makes a smooth compressive flow feel nu_art like Monaghan's term does (the projected
// kernel sum gives (lap u + 2 grad div u) / (d + 2)).
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"

#include <span>

namespace mpsfsi {

/// accel[i] = a_i above for i in `fluid` (0 elsewhere in `fluid`'s range); positions and velocities
/// at one instant.
template <int Dim>
void artificial_viscosity_acceleration(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, const NeighborList& nl,
                                       const Weight& w, Real n0, Real lambda0, Real nu_art_m2_s, Range fluid,
                                       std::span<Vec<Dim>> accel);

}  // namespace mpsfsi
