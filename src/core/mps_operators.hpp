// SPDX-License-Identifier: MIT
// Discrete MPS differential operators (../shared/design/method.md §1.2).
//
// Conventions shared by every operator:
//  - `x` holds the positions of all particles; `nl` a neighbour list over the same particles built
//    with radius >= w.re (pairs beyond w.re get zero weight);
//  - the operator is evaluated at every particle i of `targets` and written to out[i]; out has one
//    entry per particle, entries outside `targets` are left untouched (gather: no races);
//  - r_ij = x_j - x_i, r = |r_ij|, w_ij = w(r); `n0` and `lambda0` come from ReferenceDensity;
//  - coincident pairs (r = 0) are skipped by every operator that divides by r;
//  - all sizes are checked; a mismatch throws std::invalid_argument.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"

#include <span>

namespace mpsfsi {

/// Reference values of the initial lattice.
struct ReferenceDensity {
  Real n0 = 0;              ///< reference particle number density  n0 = sum_j w_ij
  Real lambda0 = 0;         ///< Laplacian normaliser  lambda0 = sum_j r_ij^2 w_ij / sum_j w_ij  [m^2]
  Real neighbor_count = 0;  ///< reference number of neighbours within re  N0
  /// K = -(1/(d n0)) sum_j w'(r_ij) r_ij: the relative change of n per unit compressive volumetric
  /// strain of a uniform compression, n = n0 (1 - K dV/V) to first order (a uniaxial compression gives
  /// the same on the lattice). 1.417 in 2D and 1.073 in 3D for the Koshizuka-Oka kernel at re = 2.1 l0:
  /// the number density is not a volume, and a density target set from a strain must carry K.
  Real strain_sensitivity = 0;
};

/// n0, lambda0, N0 of an interior particle of the ideal square (2D) / cubic (3D) lattice of
/// spacing l0, for kernel w.
template <int Dim>
ReferenceDensity lattice_reference_density(Real l0, const Weight& w);

/// n0, lambda0, N0 measured at particle i of an actual particle arrangement.
template <int Dim>
ReferenceDensity particle_reference_density(std::span<const Vec<Dim>> x, const NeighborList& nl, Index i,
                                            const Weight& w);

/// n_i = sum_{j != i} w_ij
template <int Dim>
void number_density(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Range targets,
                    std::span<Real> out);

/// Number of neighbours with r < w.re.
template <int Dim>
void neighbor_count(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Range targets,
                    std::span<Real> out);

/// Which scalar difference a gradient uses.
enum class GradientForm {
  Original,       ///< (d/n0) sum (phi_j - phihat_i) r_ij w / r^2, phihat_i = min over i and neighbours (Koshizuka & Oka 1996)
  Antisymmetric,  ///< (d/n0) sum [(phi_i + phi_j) - (phihat_i + phihat_j)] r_ij w / r^2 (CMPS, Khayyer & Gotoh 2008).
                  ///< Not linearly consistent: returns 0 for linear phi on the full regular lattice.
  Difference,     ///< (d/n0) sum (phi_j - phi_i) r_ij w / r^2 (plain first-order form)
};

template <int Dim>
void gradient(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
              std::span<const Real> phi, GradientForm form, Range targets, std::span<Vec<Dim>> out);

/// Corrective matrix of Khayyer & Gotoh (2011): C_i = [ (1/n0) sum_j w_ij r_ij (x) r_ij / r^2 ]^-1.
/// Where the inner matrix is ill-conditioned (reciprocal condition number < min_rcond, e.g. at a
/// free surface), C_i = d I is stored instead (the uncorrected operator) and ok[i] = 0, else ok[i] = 1.
template <int Dim>
void corrective_matrix(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                       Real min_rcond, Range targets, std::span<Mat<Dim>> C, std::span<std::uint8_t> ok);

/// Gradient-corrected (GC) gradient: (1/n0) sum_j (phi_j - phi_i) w_ij C_i r_ij / r^2.
/// Exact for linear phi wherever C_i is a true inverse.
template <int Dim>
void corrected_gradient(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                        std::span<const Mat<Dim>> C, std::span<const Real> phi, Range targets,
                        std::span<Vec<Dim>> out);

/// div u: (d/n0) sum_j (u_j - u_i) . r_ij w_ij / r^2
template <int Dim>
void divergence(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                std::span<const Vec<Dim>> u, Range targets, std::span<Real> out);

/// Corrected divergence: (1/n0) sum_j (u_j - u_i) . (C_i r_ij) w_ij / r^2
template <int Dim>
void corrected_divergence(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                          std::span<const Mat<Dim>> C, std::span<const Vec<Dim>> u, Range targets,
                          std::span<Real> out);

/// Which Laplacian a scene uses.
enum class LaplacianForm {
  Standard,     ///< (2d/(lambda0 n0)) sum_j (phi_j - phi_i) w_ij  (Koshizuka & Oka 1996)
  HigherOrder,  ///< HL, Khayyer & Gotoh (2010): (1/n0) sum_j (phi_j - phi_i) k(r), k = w'' + (d-3) w'/r
                ///< (= (5-d) re/r^3 for Koshizuka-Oka). Not normalised: see lattice_laplacian_constant.
};

/// Coefficient a_ij of a Laplacian written as sum_j a_ij (phi_j - phi_i). The PPE assembly uses this
/// same function, so the matrix and the explicit operator can never disagree.
template <int Dim>
Real laplacian_pair_coefficient(LaplacianForm form, const Weight& w, Real r, Real n0, Real lambda0);

/// Second-moment (truncation) constant of a Laplacian on the ideal lattice of spacing l0:
///   kappa = (1/(2d)) sum_{o != 0} a(|o| l0) |o|^2 l0^2,  with n0, lambda0 of that lattice,
/// i.e. <lap |x|^2>/(2d) at an interior lattice particle; the operator returns kappa * lap phi for any
/// quadratic phi there. kappa = 1 for Standard; for HigherOrder it depends on re/l0 only (HL is not
/// normalised; see docs/operators.md) and is reported, never applied silently.
template <int Dim>
Real lattice_laplacian_constant(LaplacianForm form, Real l0, const Weight& w);

template <int Dim>
void laplacian(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0, Real lambda0,
               LaplacianForm form, std::span<const Real> phi, Range targets, std::span<Real> out);

/// Laplacian of a vector field, component by component (viscous term nu lap u).
template <int Dim>
void laplacian(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0, Real lambda0,
               LaplacianForm form, std::span<const Vec<Dim>> u, Range targets, std::span<Vec<Dim>> out);

}  // namespace mpsfsi
