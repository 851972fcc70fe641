// SPDX-License-Identifier: MIT
#include "fluid/dynamic_stabilisation.hpp"

#include "core/parallel.hpp"

#include <cmath>

namespace mpsfsi {

template <int Dim>
Index apply_dynamic_stabilisation(std::span<Vec<Dim>> x, std::span<Vec<Dim>> u, const NeighborList& nl, Range fluid,
                                  const DynamicStabilisationParams& params, Real dt, std::span<Vec<Dim>> du,
                                  const SolidPairReaction<Dim>* solid) {
  const Real d = params.distance_m;
  const Real d2 = d * d;
  const Real c = -1 / (2 * params.n0 * dt);
  for_each_index(fluid, [&](Index i) {
    Vec<Dim> s = Vec<Dim>::Zero();
    for (const Index j : nl[i]) {
      if (solid && solid->partner(j)) continue;  // the pass over the solid below supplies it
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= d2 || !(r2 > 0)) continue;
      const Real r = std::sqrt(r2);
      s += ((d - r) / r) * rij;
    }
    du[i] = c * s;
  });
  if (solid) {
    // Fluid-solid pairs, once each: the fluid is pushed as by a wall, du_f = c (d - r)/r r_fs, and
    // the solid gets -m_f du_f (solid_pair_reaction.hpp), from the same frozen positions.
    solid->for_each_pair(x, nl, fluid, d2, [&](Index k, Index f, const Vec<Dim>& rfs, Real r2) {
      if (!(r2 > 0)) return;
      const Real r = std::sqrt(r2);
      const Vec<Dim> change = c * (((d - r) / r) * rfs);
      du[f] += change;
      solid->react(k, change);
    });
  }
  const Index moved = reduce_sum<Index>(fluid.begin, fluid.end, Index{0},
                                        [&](Index i) { return du[i].squaredNorm() > 0 ? Index{1} : Index{0}; });
  for_each_index(fluid, [&](Index i) {
    u[i] += du[i];
    x[i] += dt * du[i];
  });
  return moved;
}

template Index apply_dynamic_stabilisation<2>(std::span<Vec<2>>, std::span<Vec<2>>, const NeighborList&, Range,
                                              const DynamicStabilisationParams&, Real, std::span<Vec<2>>,
                                              const SolidPairReaction<2>*);
template Index apply_dynamic_stabilisation<3>(std::span<Vec<3>>, std::span<Vec<3>>, const NeighborList&, Range,
                                              const DynamicStabilisationParams&, Real, std::span<Vec<3>>,
                                              const SolidPairReaction<3>*);

}  // namespace mpsfsi
