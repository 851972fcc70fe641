// SPDX-License-Identifier: MIT
#include "fluid/particle_collision.hpp"

#include "core/parallel.hpp"

namespace mpsfsi {

template <int Dim>
Index apply_particle_collision(std::span<Vec<Dim>> x, std::span<Vec<Dim>> u, const NeighborList& nl, Range fluid,
                               const CollisionParams& params, Real dt, std::span<Vec<Dim>> du,
                               const SolidPairReaction<Dim>* solid) {
  const Real d2 = params.distance_m * params.distance_m;
  for_each_index(fluid, [&](Index i) {
    Vec<Dim> change = Vec<Dim>::Zero();
    for (const Index j : nl[i]) {
      const bool partner_fluid = fluid.contains(j);
      if (!partner_fluid && !params.with_boundaries) continue;
      if (solid && solid->partner(j)) continue;  // the pass over the solid below supplies it
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= d2 || !(r2 > 0)) continue;
      const Real vn = (u[i] - u[j]).dot(rij);  // > 0: approaching
      if (vn <= 0) continue;
      const Real mass_factor = partner_fluid ? 0.5 : 1.0;  // m_j/(m_i+m_j): equal masses, or a fixed partner
      change -= (params.coefficient * mass_factor * vn / r2) * rij;
    }
    du[i] = change;
  });
  if (solid && params.with_boundaries) {
    // Fluid-solid pairs, once each: du_f = -k m_s/(m_f + m_s) v_n r_fs / r^2, and the solid gets
    // -m_f du_f (solid_pair_reaction.hpp). Same velocities as above (before the pass).
    solid->for_each_pair(x, nl, fluid, d2, [&](Index s, Index f, const Vec<Dim>& rfs, Real r2) {
      const Real vn = (u[f] - u[s]).dot(rfs);  // > 0: approaching
      if (!(r2 > 0) || vn <= 0) return;
      const Vec<Dim> change = -(params.coefficient * solid->fluid_share(s) * vn / r2) * rfs;
      du[f] += change;
      solid->react(s, change);
    });
  }
  for_each_index(fluid, [&](Index i) {
    u[i] += du[i];
    x[i] += dt * du[i];
  });
  return reduce_sum<Index>(fluid.begin, fluid.end, Index{0},
                           [&](Index i) { return du[i].squaredNorm() > 0 ? Index{1} : Index{0}; });
}

template Index apply_particle_collision<2>(std::span<Vec<2>>, std::span<Vec<2>>, const NeighborList&, Range,
                                           const CollisionParams&, Real, std::span<Vec<2>>,
                                           const SolidPairReaction<2>*);
template Index apply_particle_collision<3>(std::span<Vec<3>>, std::span<Vec<3>>, const NeighborList&, Range,
                                           const CollisionParams&, Real, std::span<Vec<3>>,
                                           const SolidPairReaction<3>*);

}  // namespace mpsfsi
