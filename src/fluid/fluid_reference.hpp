// SPDX-License-Identifier: MIT
// Kernels of the fluid and the reference values n0, lambda0, N0 measured on the initial lattice.
//
// MPS normalises every operator with values of an interior particle of the initial arrangement
// (Koshizuka & Oka 1996), wall and dummy particles included, never with continuous integrals, so
// that the discrete operators are exact on the reference lattice (method.md §1.1, §4).
#pragma once

#include "core/mps_operators.hpp"
#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"
#include "fluid/fluid_params.hpp"

#include <limits>
#include <span>

namespace mpsfsi {

/// The three kernels of the fluid (they differ only in radius).
struct FluidKernels {
  Weight number_density;  ///< re_n: n, N, surface detection, Dn/Dt
  Weight gradient;        ///< re_grad: pressure gradient, divergence, collision-free diagnostics
  Weight laplacian;       ///< re_lap: PPE matrix, viscous term

  static FluidKernels from(const FluidParams& p, Real l0) {
    return {Weight{p.weight, p.re_number_density_l0 * l0}, Weight{p.weight, p.re_gradient_l0 * l0},
            Weight{p.weight, p.re_laplacian_l0 * l0}};
  }
  [[nodiscard]] Real max_re() const {
    return std::max(number_density.re, std::max(gradient.re, laplacian.re));
  }
};

struct FluidReference {
  ReferenceDensity number_density;  ///< n0, lambda0, N0 with re_n (N0: neighbours within re_n)
  ReferenceDensity gradient;        ///< n0 with re_grad
  ReferenceDensity laplacian;       ///< n0, lambda0 with re_lap
  Index particle = std::numeric_limits<Index>::max();  ///< reference particle (index at measurement)
  bool from_ideal_lattice = false;  ///< true when no fluid particle had a full neighbourhood
};

/// Reference values from the arrangement x (all kinds; nl built with radius >= kernels.max_re()).
///
/// Choice of the reference particle: among fluid particles, those with the largest neighbour count
/// within max re are the ones with a complete neighbourhood (fluid, wall and dummy particles all
/// count); among them the particle whose n (re_n) is the median is taken, which is robust to a few
/// odd particles. If even that count is below the count of the ideal lattice of spacing l0 (a fluid
/// body thinner than 2 re), the ideal-lattice values are used and from_ideal_lattice is set.
template <int Dim>
FluidReference measure_fluid_reference(std::span<const Vec<Dim>> x, Range fluid, const NeighborList& nl,
                                       const FluidKernels& kernels, Real l0);

/// Reference values of the ideal square/cubic lattice of spacing l0.
template <int Dim>
FluidReference ideal_lattice_reference(const FluidKernels& kernels, Real l0);

}  // namespace mpsfsi
