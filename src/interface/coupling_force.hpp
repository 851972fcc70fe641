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
// force probe (fluid_pressure_force_on_body below), which on a lattice floor integrates to p A. The
// fluid particles next to the solid use the same sum form for their other pairs (pressure_gradient.hpp),
// so that their gradient stays consistent for a linear p on a full neighbourhood.
// The pair force is central (along r_fs), so linear and angular momentum of fluid + solid are
// conserved to round-off by the pressure terms.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"

#include <cmath>
#include <span>

namespace mpsfsi {

/// The pressure pair term of the gradient kernel between a fluid particle a and a body particle b
/// (wall, dummy or solid), the one expression of the fluid-body pressure pair sum:
///   c (p_a + p_b) w(|r|) r / |r|^2,   r = x_b - x_a,
/// zero outside re or at r = 0. The coupling's a_{f<-s} is this with c = -d/(n0 rho_f); the force
/// probe's force on the body (fluid_pressure_force_on_body) with c = V_f d/n0, V_f = l0^d. Both call
/// it, so a pair rounds the same way wherever it is summed.
/// r: the separation x_b - x_a (through the nearest periodic image: NeighborList::separation).
template <int Dim>
[[nodiscard]] inline Vec<Dim> pressure_pair_term(const Vec<Dim>& r, Real p_a, Real p_b, Real c, const Weight& weight) {
  const Real r2 = r.squaredNorm();
  if (r2 >= weight.re * weight.re || !(r2 > 0)) return Vec<Dim>::Zero();
  return (c * (p_a + p_b) * weight.value(std::sqrt(r2)) / r2) * r;
}

struct CouplingForceTerms {
  Weight weight;              ///< gradient kernel of the fluid (re_grad)
  Real n0 = 0;                ///< n0 of the gradient kernel
  Real density_kg_m3 = 1000;  ///< fluid density
  Real fluid_mass_kg = 0;     ///< m_f = rho l0^d (2D: per metre of span)
};

/// a_{f<-s} of one pair (zero outside re or at r = 0): pressure_pair_term with c = -d/(n0 rho_f),
/// r_fs = x_s - x_f (NeighborList::separation).
/// F_{s<-f} = -m_f times this value.
template <int Dim>
[[nodiscard]] Vec<Dim> fluid_solid_pair_acceleration(const Vec<Dim>& r_fs, Real p_f, Real p_s,
                                                    const CouplingForceTerms& terms);

template <int Dim>
struct CouplingForceResult {
  Index pairs = 0;  ///< fluid-solid pairs inside re
  Vec<Dim> fluid_acceleration_sum = Vec<Dim>::Zero();  ///< sum_f of the a_{f<-s} added [m/s^2]
};

/// Adds a_{f<-s} to fluid_accel[f] for f in `fluid`, and sets solid_force[s - solid.begin] = F_C,s
/// (overwritten) for s in `solid`. One serial pass over the solid particles and their fluid
/// neighbours: each pair is evaluated once, and the order is deterministic.
template <int Dim>
CouplingForceResult<Dim> apply_coupling_force(std::span<const Vec<Dim>> x, std::span<const Real> p, const NeighborList& nl,
                                         Range fluid, Range solid, const CouplingForceTerms& terms,
                                         std::span<Vec<Dim>> fluid_accel, std::span<Vec<Dim>> solid_force);

/// Pressure force of the fluid on a body at the current state (the force probe on a wall body, or on
/// a solid body without the coupling): the sum over the fluid particles f in `fluid` and the body's
/// particles b (`body`: indices into x and p, none of them fluid) closer than re of
///   pressure_pair_term(x_f, x_b, p_f, p_b, V_f d/n0),   V_f = fluid_volume (l0^d),
/// i.e. -f_fb with f_fb = -V_f (d/n0) (p_f + p_b) r_fb w_fb / r^2 the push of the body on the fluid;
/// on a regular lattice it sums exactly to p A for a uniform p (the lattice identity
/// (d/n0) sum_j r_y^2 w / r^2 = 1), corners included. Builds its own cell list over the fluid and
/// the body; the sum runs over the fluid particles (reduce_sum), each over its body neighbours in
/// cell-list order. `weight` is the gradient kernel, n0 its lattice n0.
template <int Dim>
[[nodiscard]] Vec<Dim> fluid_pressure_force_on_body(std::span<const Vec<Dim>> x, std::span<const Real> p, Range fluid,
                                                    std::span<const Index> body, Real fluid_volume, const Weight& weight,
                                                    Real n0, const PeriodicAxes& periodic = {});

}  // namespace mpsfsi
