// SPDX-License-Identifier: MIT
// Right-hand side of the PPE, written for  <lap p>_i - alpha_c (rho/dt^2) p_i = RHS_i
// (method.md §1.3). Sign logic: compression (n* > n0, div u* < 0, Dn/Dt > 0) makes RHS negative,
// which makes p_i a local maximum, i.e. positive pressure.
//
// Velocities seen by the source (source_velocity): fluid u*, every other particle u_b + dt g.
// The PPE gives Excluded neighbours the hydrostatic value p_j = p_i + rho g.r_ij, i.e. the wall
// condition dp/dn = rho g.n, which is the projection condition dp/dn = (rho/dt)(u* - u_b).n for
// u*.n = (u^n + dt g).n with u^n.n = u_b.n. The normal jump dt g.n of u* at a wall is therefore
// already carried by the boundary condition; counting it again in div u* (wall velocity u_b) would
// double the wall flux and give about twice the hydrostatic pressure (measured: 1.77 rho g H on
// the first step of the still tank). Giving the boundary particles the same dt g increment removes
// that jump and nothing else (g is uniform, so its divergence vanishes in the fluid).
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"
#include "fluid/ppe_role.hpp"

#include <limits>
#include <span>

namespace mpsfsi {

/// v_i = u*_i for fluid (i in `fluid`), u_i + dt g otherwise.
template <int Dim>
void source_velocity(std::span<const Vec<Dim>> u, Range fluid, const Vec<Dim>& g, Real dt, std::span<Vec<Dim>> v);

/// Every particle counts as fluid (the default of `fluid` below).
inline constexpr Range all_particles{0, std::numeric_limits<Index>::max()};

/// <div u>_i = (d/n0) sum_j (u_j - u_i).r_ij w_ij / r^2 (Koshizuka & Oka 1996), at every PPE unknown.
/// Wall, dummy and solid velocities enter u_j: that is how moving boundaries drive the fluid.
/// At a row i outside `fluid` (a wall or solid row) only fluid partners j count: the relative
/// motion of boundary particles among themselves (the deformation of an elastic solid) is not a
/// compression of the fluid. Counting it made the PPE answer a soft solid's own strain rate with
/// a pressure ~ (rho l0^2 / dt) div v_s that drove it unstable (docs/coupling.md §7); for rigid walls
/// the dropped terms are exactly zero.
template <int Dim>
void velocity_divergence(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, const NeighborList& nl,
                         const Weight& w, Real n0, std::span<const PpeRole> roles, std::span<Real> out,
                         Range fluid = all_particles);

/// Exact rate of the number density (Khayyer & Gotoh 2009):
///   (Dn/Dt)_i = sum_j w'(r_ij) (r_ij . u_ij) / r_ij,  u_ij = u_j - u_i,
/// (= -re sum_j r_ij.u_ij / r^3 for the Koshizuka kernel), for particles in [0, end); at particles
/// outside `fluid` only fluid partners count (as in velocity_divergence).
template <int Dim>
void number_density_rate(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, const NeighborList& nl,
                         const Weight& w, Index end, std::span<Real> out, Range fluid = all_particles);

/// Tanaka & Masunaga (2010) mixed source:
///   RHS_i = (1 - gamma)(rho/dt) <div u*>_i - gamma (rho/dt^2) [(n*_i - n0)/n0 - eps_i],
/// eps_i = k_eos p_i with p = eos_pressure (empty: eps = 0) and k_eos = K alpha_c, the compression of n that the fluid's own equation of state allows
/// at its pressure. With the incremental compressibility (1/(rho c^2)) Dp/Dt = -div u the fluid at
/// pressure p is compressed in volume by p/(rho c^2), so n = n0 (1 + K p/(rho c^2)) with K the number
/// density's strain sensitivity (ReferenceDensity::strain_sensitivity), and the density term must
/// drive n* to that, not to n0: pulling a fluid under pressure back to n0 every step adds about
/// gamma K p per step behind an acoustic front (measured: the 1D water hammer, a plate hitting water
/// at V, gave 2.8 rho c V at 0.8 ms with gamma = 0.01 and dt = 2e-6 s, growing as dt shrinks;
/// Joukowsky's rho c V with eps_i = K p^n_i/(rho c^2), i.e. k_eos = K alpha_c and eos_pressure = p^n; tools/validate_water_hammer.py, CTest
/// validation.water_hammer; the offset itself: GoldenFluid.PpeSourcesMeasureTheDensityFromTheEquationOfState).
void mixed_source(std::span<const PpeRole> roles, std::span<const Real> divergence, std::span<const Real> n_star,
                  Real n0, Real rho, Real dt, Real gamma, std::span<Real> rhs,
                  std::span<const Real> eos_pressure = {}, Real k_eos = 0);

/// Khayyer & Gotoh (2009) higher-order source with the error-compensating terms of Khayyer &
/// Gotoh (2011), as implemented in OpenMps (method.md §1.3):
///   RHS_i = -(rho/(n0 dt)) [ (Dn/Dt)*_i + (|n^k_i - n0|/n0) (Dn/Dt)^k_i
///                                        + (|(Dn/Dt)^k_i| dt/n0) (n^k_i - n0)/dt ]
/// with * at (r*, u*) and k at the start of the step; n^k_i - n0 is measured from n0 (1 + eps_i),
/// eps_i = k_eos eos_pressure[i] as in mixed_source (empty: 0).
void hs_ecs_source(std::span<const PpeRole> roles, std::span<const Real> dndt_star, std::span<const Real> n_k,
                   std::span<const Real> dndt_k, Real n0, Real rho, Real dt, std::span<Real> rhs,
                   std::span<const Real> eos_pressure = {}, Real k_eos = 0);

}  // namespace mpsfsi
