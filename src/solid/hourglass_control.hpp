// SPDX-License-Identifier: MIT
// Hourglass (zero-energy mode) control as a potential (method.md §2.3; Kondo, Suzuki & Koshizuka
// 2010, the same error vector as Ganzenmueller 2015):
//   e^i_ij = F_i X_ij - x_ij          the part of the pair's motion that the affine fit F_i misses
//   Phi_HG = sum_i (kappa_i / 2) V_i sum_{j in N0(i)} omega_ij |e^i_ij|^2,   kappa_i = alpha E_i / n0
// n0 = sum_j w_ij of an interior particle of the lattice, so that sum_j omega_ij |e|^2 / n0 is a
// w-weighted mean of (|e| / |X|)^2, a squared strain error: alpha is dimensionless (default 0.1, as
// TrixiParticles' PenaltyForceGanzenmueller; docs/solid.md for the measured effect).
// Because F_i is the weighted least-squares fit (sum_j omega_ij e^i_ij X_ij^T = 0), the derivative of
// Phi_HG through F_i vanishes and
//   f^HG_i = -dPhi_HG/dx_i = sum_{j in N0(i)} omega_ij (kappa_j V_j e^j_ji - kappa_i V_i e^i_ij).
// The pair term is antisymmetric (linear momentum) and Phi_HG is rotation invariant (e -> Q e), so
// angular momentum is conserved; the force is an exact gradient, so velocity Verlet keeps the total
// energy bounded. It is not dissipative: a zig-zag mode is held bounded (it oscillates at a finite
// frequency instead of drifting freely), not damped (test_solid_hourglass.cpp).
#pragma once

#include "core/types.hpp"

namespace mpsfsi {

/// e^i_ij = F_i X_ij - x_ij [m].
template <int Dim>
inline Vec<Dim> hourglass_error(const Mat<Dim>& Fi, const Vec<Dim>& Xij, const Vec<Dim>& xij) {
  return Fi * Xij - xij;
}

/// h_ij = omega_ij (kV_j e^j_ji - kV_i e^i_ij) with kV = kappa V: the force on i from the pair [N].
template <int Dim>
inline Vec<Dim> hourglass_pair_force(const Mat<Dim>& Fi, const Mat<Dim>& Fj, Real kVi, Real kVj, const Vec<Dim>& Xij,
                                     const Vec<Dim>& xij, Real omega) {
  const Vec<Dim> e_ij = hourglass_error<Dim>(Fi, Xij, xij);
  const Vec<Dim> e_ji = hourglass_error<Dim>(Fj, -Xij, -xij);
  return omega * (kVj * e_ji - kVi * e_ij);
}

}  // namespace mpsfsi
