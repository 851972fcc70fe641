// SPDX-License-Identifier: MIT
// Compressed (CSR) neighbour list and the neighbour-search interface.
#pragma once

#include "core/periodic_axes.hpp"
#include "core/types.hpp"

#include <span>
#include <vector>

namespace mpsfsi {

/// Neighbours of every particle i within a radius, excluding i itself, in CSR form:
/// the neighbours of i are indices[offsets[i] .. offsets[i+1]), sorted ascending.
struct NeighborList {
  std::vector<std::size_t> offsets;  ///< size() + 1 entries
  std::vector<Index> indices;
  Real radius = 0;                   ///< search radius [m] the list was built for
  PeriodicAxes periodic;             ///< the periodic axes the list was built with (none: open)
  bool wraps = false;                ///< periodic.any(), kept beside it for the pair loops' one test

  /// r_ij = x_j - x_i through the nearest periodic image (core/periodic_axes.hpp); the plain
  /// difference when no axis is periodic. Every pair term takes its separation from here.
  template <int Dim>
  [[nodiscard]] Vec<Dim> separation(const Vec<Dim>& xi, const Vec<Dim>& xj) const {
    if (!wraps) [[likely]]
      return xj - xi;
    return periodic.minimum_image<Dim>(xj - xi);
  }
  void set_periodic(const PeriodicAxes& axes) {
    periodic = axes;
    wraps = axes.any();
  }

  [[nodiscard]] Index size() const { return offsets.empty() ? 0 : static_cast<Index>(offsets.size() - 1); }
  [[nodiscard]] std::span<const Index> operator[](Index i) const {
    return {indices.data() + offsets[i], indices.data() + offsets[i + 1]};
  }
  [[nodiscard]] std::size_t count(Index i) const { return offsets[i + 1] - offsets[i]; }
  [[nodiscard]] std::size_t total_pairs() const { return indices.size(); }
};

/// Fixed-radius neighbour search over a set of points.
template <int Dim>
class NeighborSearch {
 public:
  virtual ~NeighborSearch() = default;
  /// Rebuild `out` for all points: all j != i with |x_j - x_i| < radius (strict), sorted.
  virtual void build(std::span<const Vec<Dim>> points, Real radius, NeighborList& out) = 0;
  /// All point indices j with |x_j - q| < radius, sorted, for the points of the last build().
  virtual void query(const Vec<Dim>& q, Real radius, std::vector<Index>& out) const = 0;
  /// Periodic axes for the following builds and queries (distances through the nearest image; the
  /// list records them). Searches that do not support them throw std::invalid_argument.
  virtual void set_periodic(const PeriodicAxes& axes) = 0;
  [[nodiscard]] virtual const char* name() const = 0;
};

}  // namespace mpsfsi
