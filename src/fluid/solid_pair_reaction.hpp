// SPDX-License-Identifier: MIT
// The reaction of the fluid's explicit pair terms on a movable solid (issue 16 §1, method.md §3,
// docs/coupling.md §3).
//
// Collision (particle_collision.hpp), the viscous term (predictor.hpp) and dynamic stabilisation
// (dynamic_stabilisation.hpp) change the velocity of a fluid particle f through its pairs. When the
// partner s is a particle of a coupled solid body, the pair term is evaluated once and acts on both:
// the fluid particle gets Δu_f and the solid particle the opposite momentum,
//
//     J_s −= m_f Δu_f                     [N s; 2D: N s/m]
//
// which the coupling (src/interface/coupled_step.cpp) adds to the solid's external force as J_s/Δt,
// held over the solid sub-steps, so the solid receives exactly J_s in the step. Those pairs are
// skipped in the fluid's parallel gather loops and supplied by one serial pass over the solid
// particles (few pairs; serial because a fluid particle can touch several solid particles), the
// pattern of the pressure coupling (coupling_force.cpp). Wall and dummy particles stay immovable.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"

#include <span>

namespace mpsfsi {

template <int Dim>
struct SolidPairReaction {
  Range solid{};                            ///< the movable partners (Kind::Solid); empty: none
  std::span<const Real> inverse_mass_1_kg;  ///< 1/m_s per solid particle (k = i - solid.begin); 0: driven
  Real fluid_mass_kg = 0;                   ///< m_f
  std::span<Vec<Dim>> impulse_n_s;          ///< J_s per solid particle, accumulated over the step's pair terms
  Vec<Dim>* fluid_momentum_kg_m_s = nullptr;  ///< += m_f Δu_f of those pairs, measured on the fluid side

  [[nodiscard]] bool partner(Index j) const { return solid.contains(j); }
  /// m_s / (m_f + m_s) = (1/m_f) / (1/m_f + 1/m_s): the fluid's share of a two-body collision (1: driven).
  [[nodiscard]] Real fluid_share(Index s) const {
    const Real inv_f = 1 / fluid_mass_kg;
    return inv_f / (inv_f + inverse_mass_1_kg[s - solid.begin]);
  }
  /// Calls pair(s, f, r_fs, r2) for every fluid particle f of `fluid` with r2 = |x_s - x_f|^2 <
  /// r2_max, r_fs = x_s - x_f, for each solid partner s: every fluid-solid pair once, serially, in a
  /// fixed order (s ascending, then the row of s). The caller applies its term and calls react().
  template <class Pair>
  void for_each_pair(std::span<const Vec<Dim>> x, const NeighborList& nl, Range fluid, Real r2_max, Pair&& pair) const {
    for (Index s = solid.begin; s < solid.end; ++s)
      for (const Index f : nl[s]) {
        if (!fluid.contains(f)) continue;
        const Vec<Dim> rfs = nl.separation<Dim>(x[f], x[s]);
        const Real r2 = rfs.squaredNorm();
        if (r2 < r2_max) pair(s, f, rfs, r2);
      }
  }
  /// Records the fluid's velocity change du_f by its pair with solid particle s.
  void react(Index s, const Vec<Dim>& du_f) const {
    impulse_n_s[s - solid.begin] -= fluid_mass_kg * du_f;
    if (fluid_momentum_kg_m_s) *fluid_momentum_kg_m_s += fluid_mass_kg * du_f;
  }
};

}  // namespace mpsfsi
