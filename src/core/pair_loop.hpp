// SPDX-License-Identifier: MIT
// The pair loop every MPS operator shares: visit the neighbours j of particle i that lie inside an
// influence radius, with r_ij = x_j - x_i, r = |r_ij| and r^2 computed once.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"

#include <cmath>
#include <span>

namespace mpsfsi {

/// Call fn(j, r_ij, r, r2) for every neighbour j of i with 0 < r < re. Coincident pairs (r = 0)
/// are skipped: every operator that divides by r or r^2 would be undefined for them.
template <int Dim, class Fn>
inline void for_each_pair_within(std::span<const Vec<Dim>> x, const NeighborList& nl, Index i, Real re, Fn&& fn) {
  for (const Index j : nl[i]) {
    const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
    const Real r2 = rij.squaredNorm();
    const Real r = std::sqrt(r2);
    if (r >= re || r2 == 0) continue;
    fn(j, rij, r, r2);
  }
}

}  // namespace mpsfsi
