// SPDX-License-Identifier: MIT
// Particle number density at r* and the two-stage free-surface detection (method.md §1.2, §1.4).
//
//   n*_i = sum_{j != i} w(|r*_ij|)                     (kernel re_n; every kind counts)
//   N_i  = #{ j : |r*_ij| < re_n }
//   NPCD_i = | sum_j w_ij r_ij | / sum_j w_ij          (Tsukamoto et al. 2016 centroid deviation)
//
// Stage 1 (Koshizuka & Oka 1996): candidate when n*_i < beta n0.
// Stage 2 confirms the candidate: N_i < ratio N0 (Lee et al. 2011, the polymps rule) or
// NPCD_i > delta l0 (Tsukamoto et al. 2016), or nothing.
// Fluid with N_i < isolated_neighbor_count is Isolated (no PPE row, ballistic).
// Wall and solid particles take part in the PPE only when a fluid particle lies within re_lap;
// otherwise they (and every dummy) are Excluded.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"
#include "fluid/fluid_params.hpp"
#include "fluid/ppe_role.hpp"

#include <cstdint>
#include <span>

namespace mpsfsi {

/// Per-particle neighbourhood data at r*, for all non-dummy particles.
struct NeighborhoodStats {
  std::span<Real> number_density;         ///< n*_i
  std::span<std::int32_t> neighbor_count; ///< N_i
  std::span<Real> centroid_deviation;     ///< NPCD_i [m]
  std::span<std::uint8_t> fluid_nearby;   ///< 1 when a fluid particle lies within re_lap
};

/// Fills `out` for every particle in [0, end_non_dummy); dummies (and beyond) get n = 0, N = 0.
template <int Dim>
void neighborhood_statistics(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w_n, Real re_lap,
                             Range fluid, Index end_non_dummy, const NeighborhoodStats& out);

struct SurfaceThresholds {
  Real n0 = 0;                    ///< reference number density (re_n)
  Real neighbor_count0 = 0;       ///< N0 (re_n)
  Real beta = 0.97;
  SurfaceConfirmation confirmation = SurfaceConfirmation::NeighborCount;
  Real neighbor_ratio = 0.85;
  Real centroid_deviation_m = 0;  ///< delta l0
  int isolated_neighbor_count = 4;
};

/// Role of every particle (kinds given by their ranges: fluid first, then solid, wall, dummy).
void classify_ppe_roles(Range fluid, Index end_non_dummy, Index size, const NeighborhoodStats& stats,
                        const SurfaceThresholds& t, std::span<PpeRole> roles);

}  // namespace mpsfsi
