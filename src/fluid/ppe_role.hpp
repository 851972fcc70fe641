// SPDX-License-Identifier: MIT
// Role of every particle in one projection step: which particles are PPE unknowns, which carry the
// free-surface Dirichlet condition and which only extrapolate pressure (method.md §1.4, §3.1).
#pragma once

#include <cstdint>

namespace mpsfsi {

enum class PpeRole : std::uint8_t {
  Inner = 0,     ///< fluid, PPE unknown
  Surface = 1,   ///< fluid, wall or solid on the free surface: Dirichlet p = 0
  Isolated = 2,  ///< fluid with too few neighbours: no PPE row, p = 0, ballistic
  Boundary = 3,  ///< wall or interface solid with a fluid neighbour: PPE unknown, same stencil
  Excluded = 4,  ///< dummy, deep solid, wall without fluid neighbour: no row; enters the PPE with the
                 ///< hydrostatic value p_j = p_i + rho g.(x_j - x_i), pressure extrapolated after the solve
};

/// True for the particles that are unknowns of the PPE.
constexpr bool is_ppe_unknown(PpeRole r) { return r == PpeRole::Inner || r == PpeRole::Boundary; }
/// True for the particles whose pressure comes out of the PPE (unknowns and Dirichlet rows).
constexpr bool has_ppe_pressure(PpeRole r) { return is_ppe_unknown(r) || r == PpeRole::Surface; }

}  // namespace mpsfsi
