// SPDX-License-Identifier: MIT
// Fluid-solid coupling force F_C (method.md §3.2, docs/coupling.md): pressure pair terms evaluated
// ONCE per fluid-solid pair (f, s) and applied with opposite signs,
//
//   a_{f<-s} = -(1/rho_f) (d/n0) (p_f + p_s) r_fs w(|r_fs|) / |r_fs|^2,   r_fs = x_s - x_f,
//   F_{s<-f} = -m_f a_{f<-s},                F_C,s = sum_f F_{s<-f},
//
// summed over every fluid particle f and every solid particle s (interface solid rows from the PPE,
// deep solid with its hydrostatically extrapolated pressure) closer than re of the gradient kernel.
// The pair form is the symmetric sum p_f + p_s (Oochi et al. 2010; polymps gradient type 1), not a
// difference: a difference (p_s - p_f, GC or Koshizuka-Oka) gives zero force pair by pair on a solid
// in uniform pressure, which is wrong for a plate wetted on one side; the sum form is the one of the
// force probe (src/run/probes.cpp pressure_force), which on a lattice floor integrates to p A. The
// fluid particles next to the solid use the same sum form for their other pairs (pressure_gradient.hpp),
// so that their gradient stays consistent for a linear p on a full neighbourhood.
// The pair force is central (along r_fs), so linear and angular momentum of fluid + solid are
// conserved to round-off by the pressure terms.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"

#include <span>

namespace mpsfsi {

struct CouplingForceTerms {
  Weight weight;              ///< gradient kernel of the fluid (re_grad)
  Real n0 = 0;                ///< n0 of the gradient kernel
  Real density_kg_m3 = 1000;  ///< fluid density
  Real fluid_mass_kg = 0;     ///< m_f = rho l0^d (2D: per metre of span)
};

/// a_{f<-s} of one pair (zero outside re or at r = 0). F_{s<-f} = -m_f times this value.
template <int Dim>
[[nodiscard]] Vec<Dim> fluid_solid_pair_acceleration(const Vec<Dim>& x_f, const Vec<Dim>& x_s, Real p_f, Real p_s,
                                                     const CouplingForceTerms& terms);

struct CouplingForceResult {
  Index pairs = 0;  ///< fluid-solid pairs inside re
};

/// Adds a_{f<-s} to fluid_accel[f] for f in `fluid`, and sets solid_force[s - solid.begin] = F_C,s
/// (overwritten) for s in `solid`. One serial pass over the solid particles and their fluid
/// neighbours: each pair is evaluated once, and the order is deterministic.
template <int Dim>
CouplingForceResult apply_coupling_force(std::span<const Vec<Dim>> x, std::span<const Real> p, const NeighborList& nl,
                                         Range fluid, Range solid, const CouplingForceTerms& terms,
                                         std::span<Vec<Dim>> fluid_accel, std::span<Vec<Dim>> solid_force);

}  // namespace mpsfsi
