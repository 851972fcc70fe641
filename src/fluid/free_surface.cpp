// SPDX-License-Identifier: MIT
#include "fluid/free_surface.hpp"

#include "core/parallel.hpp"

#include <cmath>

namespace mpsfsi {

template <int Dim>
void neighborhood_statistics(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w_n, Real re_lap,
                             Range fluid, Index end_non_dummy, const NeighborhoodStats& out) {
  const Real re2 = w_n.re * w_n.re;
  const Real rl2 = re_lap * re_lap;
  for_each_index(0, end_non_dummy, [&](Index i) {
    Real n = 0;
    std::int32_t count = 0;
    Vec<Dim> centroid = Vec<Dim>::Zero();
    bool fluid_nearby = false;
    for (const Index j : nl[i]) {
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 < rl2 && fluid.contains(j)) fluid_nearby = true;
      if (r2 >= re2) continue;
      const Real w = w_n.value(std::sqrt(r2));
      n += w;
      ++count;
      centroid += w * rij;
    }
    out.number_density[i] = n;
    out.neighbor_count[i] = count;
    out.centroid_deviation[i] = n > 0 ? centroid.norm() / n : 0;
    out.fluid_nearby[i] = fluid_nearby ? 1 : 0;
  });
  for_each_index(end_non_dummy, static_cast<Index>(nl.size()), [&](Index i) {
    out.number_density[i] = 0;
    out.neighbor_count[i] = 0;
    out.centroid_deviation[i] = 0;
    out.fluid_nearby[i] = 0;
  });
}

void classify_ppe_roles(Range fluid, Index end_non_dummy, Index size, const NeighborhoodStats& stats,
                        const SurfaceThresholds& t, std::span<PpeRole> roles) {
  auto on_surface = [&](Index i) {
    if (!(stats.number_density[i] < t.beta * t.n0)) return false;  // stage 1: number-density candidate
    switch (t.confirmation) {                                       // stage 2: confirmation
      case SurfaceConfirmation::NeighborCount: return stats.neighbor_count[i] < t.neighbor_ratio * t.neighbor_count0;
      case SurfaceConfirmation::CentroidDeviation: return stats.centroid_deviation[i] > t.centroid_deviation_m;
      case SurfaceConfirmation::None: return true;
    }
    return true;
  };
  for_each_index(0, size, [&](Index i) {
    PpeRole r;
    if (fluid.contains(i)) {
      if (stats.neighbor_count[i] < t.isolated_neighbor_count) r = PpeRole::Isolated;
      else r = on_surface(i) ? PpeRole::Surface : PpeRole::Inner;
    } else if (i < end_non_dummy && stats.fluid_nearby[i] != 0) {
      r = on_surface(i) ? PpeRole::Surface : PpeRole::Boundary;
    } else {
      r = PpeRole::Excluded;
    }
    roles[i] = r;
  });
}

template void neighborhood_statistics<2>(std::span<const Vec<2>>, const NeighborList&, const Weight&, Real, Range,
                                         Index, const NeighborhoodStats&);
template void neighborhood_statistics<3>(std::span<const Vec<3>>, const NeighborList&, const Weight&, Real, Range,
                                         Index, const NeighborhoodStats&);

}  // namespace mpsfsi
