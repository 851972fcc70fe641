// SPDX-License-Identifier: MIT
// O(N^2) reference neighbour search: the ground truth the fast searches are tested against.
#pragma once

#include "core/neighbor_list.hpp"

namespace mpsfsi {

template <int Dim>
class BruteForceSearch final : public NeighborSearch<Dim> {
 public:
  void build(std::span<const Vec<Dim>> points, Real radius, NeighborList& out) override {
    points_.assign(points.begin(), points.end());
    const Index n = static_cast<Index>(points.size());
    out.radius = radius;
    out.set_periodic(periodic_);
    out.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
    out.indices.clear();
    const Real r2 = radius * radius;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j < n; ++j)
        if (j != i && out.separation<Dim>(points[i], points[j]).squaredNorm() < r2) out.indices.push_back(j);
      out.offsets[i + 1] = out.indices.size();
    }
  }
  void query(const Vec<Dim>& q, Real radius, std::vector<Index>& out) const override {
    out.clear();
    const Real r2 = radius * radius;
    for (Index j = 0; j < static_cast<Index>(points_.size()); ++j)
      if (periodic_.minimum_image<Dim>(points_[j] - q).squaredNorm() < r2) out.push_back(j);
  }
  void set_periodic(const PeriodicAxes& axes) override { periodic_ = axes; }
  [[nodiscard]] const char* name() const override { return "brute_force"; }

 private:
  std::vector<Vec<Dim>> points_;
  PeriodicAxes periodic_;
};

}  // namespace mpsfsi
