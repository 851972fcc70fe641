// SPDX-License-Identifier: MIT
// k-d tree neighbour search (Bentley 1975) through nanoflann: the alternative to the cell list
// for strongly non-uniform particle sets. nanoflann stays out of this header (pimpl).
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace mpsfsi {

/// Fixed-radius search with a nanoflann k-d tree over a copy of the points.
///
/// build() rebuilds the tree, then fills the CSR list with a parallel count pass, a prefix sum and
/// a parallel fill pass (each particle writes only its own row, then sorts it). The tree is
/// searched with a radius widened by 1e-12 (relative) and every candidate is re-tested with the
/// exact |x_j - x_i|^2 < r^2 of the brute-force reference, so the result does not depend on
/// rounding inside the tree's pruning.
template <int Dim>
class KdTreeSearch final : public NeighborSearch<Dim> {
 public:
  /// leaf_max_size: points per tree leaf (nanoflann's main tuning knob).
  explicit KdTreeSearch(std::size_t leaf_max_size = 16);
  ~KdTreeSearch() override;
  KdTreeSearch(const KdTreeSearch&) = delete;
  KdTreeSearch& operator=(const KdTreeSearch&) = delete;
  KdTreeSearch(KdTreeSearch&&) noexcept;
  KdTreeSearch& operator=(KdTreeSearch&&) noexcept;

  /// all j != i with |x_j - x_i| < radius, rows sorted. Throws std::invalid_argument for a negative
  /// or non-finite radius and std::domain_error for a non-finite position.
  void build(std::span<const Vec<Dim>> points, Real radius, NeighborList& out) override;
  /// all j with |x_j - q| < radius, sorted ascending.
  void query(const Vec<Dim>& q, Real radius, std::vector<Index>& out) const override;
  /// Not supported: throws std::invalid_argument when an axis is periodic (use the cell list).
  void set_periodic(const PeriodicAxes& axes) override;
  [[nodiscard]] const char* name() const override { return "kd_tree"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template class KdTreeSearch<2>;
extern template class KdTreeSearch<3>;

}  // namespace mpsfsi
