// SPDX-License-Identifier: MIT
// Interface detection (method.md §3.1, docs/coupling.md). The fluid already classifies every solid
// particle each step, at r* (src/fluid/free_surface.cpp classify_ppe_roles):
//   - a solid particle with a fluid neighbour within the Laplacian radius gets PpeRole::Boundary: a
//     PPE row with the same stencil as a wall particle, its pressure solved (Surface if it lies on
//     the free surface: p = 0);
//   - a deeper solid particle gets PpeRole::Excluded: it counts in the number density like a dummy,
//     has no row, and its pressure is extrapolated hydrostatically from its PPE neighbours after the
//     solve (src/fluid/boundary_pressure.cpp).
// The interface layer reuses that classification (no second detection) and adds only the count of
// each class, for the step statistics.
#pragma once

#include "core/types.hpp"
#include "fluid/ppe_role.hpp"

#include <cstdint>
#include <span>

namespace mpsfsi {

struct InterfaceCounts {
  Index interface_rows = 0;  ///< solid particles with a PPE row (PpeRole::Boundary)
  Index surface = 0;         ///< solid particles on the free surface (p = 0)
  Index deep = 0;            ///< solid particles acting as dummies (PpeRole::Excluded)
};

/// Counts the roles of the particles in `solid` from the fluid's "ppe_role" field.
InterfaceCounts count_interface_roles(std::span<const std::uint8_t> ppe_role, Range solid);

}  // namespace mpsfsi
