// SPDX-License-Identifier: MIT
// St Venant-Kirchhoff material (method.md §2.2; e.g. Bonet & Wood, Nonlinear Continuum Mechanics for
// Finite Element Analysis, §6.4.1; the same law as TrixiParticles' total-Lagrangian SPH):
//   E = (F^T F - I) / 2                       Green-Lagrange strain
//   S = lambda tr(E) I + 2 mu E               second Piola-Kirchhoff stress
//   P = F S                                   first Piola-Kirchhoff stress (= dW/dF)
//   W = lambda/2 tr(E)^2 + mu E:E             strain energy per reference volume
//   sigma = P F^T / det F                     Cauchy stress
// E, hence S and W, are invariant under rigid rotation F -> Q F: a rotated body carries no stress,
// unlike the linear strain (grad u + grad u^T)/2. For small strain S ~ sigma ~ the Lame law
// lambda tr(eps) I + 2 mu eps. In 2D, lambda is the plane-strain or plane-stress value
// (elastic_constants.hpp); the out-of-plane Cauchy stress is sigma_zz = lambda tr(E) / det F in plane
// strain (E_zz = 0, F_zz = 1) and 0 in plane stress, used by the von Mises stress.
#pragma once

#include "core/types.hpp"
#include "solid/elastic_constants.hpp"

#include <cmath>

namespace mpsfsi {

template <int Dim>
inline Mat<Dim> green_lagrange_strain(const Mat<Dim>& F) {
  return 0.5 * (F.transpose() * F - Mat<Dim>::Identity());
}

template <int Dim>
inline Mat<Dim> stvk_second_piola(const Mat<Dim>& E, const LameConstants& c) {
  return c.lambda_pa * E.trace() * Mat<Dim>::Identity() + 2 * c.mu_pa * E;
}

/// P = F S [Pa].
template <int Dim>
inline Mat<Dim> stvk_first_piola(const Mat<Dim>& F, const LameConstants& c) {
  return F * stvk_second_piola<Dim>(green_lagrange_strain<Dim>(F), c);
}

/// W = lambda/2 tr(E)^2 + mu E:E [J/m^3].
template <int Dim>
inline Real stvk_energy_density(const Mat<Dim>& F, const LameConstants& c) {
  const Mat<Dim> E = green_lagrange_strain<Dim>(F);
  const Real tr = E.trace();
  return 0.5 * c.lambda_pa * tr * tr + c.mu_pa * E.squaredNorm();
}

/// sigma = P F^T / det F [Pa] (in-plane part in 2D).
template <int Dim>
inline Mat<Dim> cauchy_stress(const Mat<Dim>& F, const LameConstants& c) {
  return stvk_first_piola<Dim>(F, c) * F.transpose() / F.determinant();
}

/// sigma_zz of a 2D section [Pa]: lambda tr(E) / det F in plane strain, 0 in plane stress.
inline Real out_of_plane_stress(const Mat<2>& F, const LameConstants& c, PlaneModel plane) {
  if (plane == PlaneModel::PlaneStress) return 0;
  return c.lambda_pa * green_lagrange_strain<2>(F).trace() / F.determinant();
}

/// Von Mises stress sqrt(3/2 s:s), s the deviator of the 3D Cauchy stress; in 2D the 3D tensor has
/// the in-plane sigma and sigma_zz.
inline Real von_mises_stress(const Mat<3>& sigma) {
  const Mat<3> s = sigma - sigma.trace() / 3 * Mat<3>::Identity();
  return std::sqrt(1.5 * s.squaredNorm());
}
inline Real von_mises_stress(const Mat<2>& sigma, Real sigma_zz) {
  Mat<3> full = Mat<3>::Zero();
  full.topLeftCorner<2, 2>() = sigma;
  full(2, 2) = sigma_zz;
  return von_mises_stress(full);
}

}  // namespace mpsfsi
