// SPDX-License-Identifier: MIT
// Deformation gradient of the total-Lagrangian solid (method.md §2.2): the corrected MPS gradient of
// the current position in the reference configuration,
//   F_i = ( sum_{j in N0(i)} omega_ij x_ij (x) X_ij ) A_i^-1,      x_ij = x_j - x_i.
// It is the weighted least-squares fit of x_ij ~ F X_ij over the reference neighbourhood, so it is
// exact for every affine motion x = (R + G) X + c, at free edges too (Bonet & Lok 1999; Khayyer &
// Gotoh 2011 gradient correction). The same operator applied to the velocity gives dF/dt.
#pragma once

#include "core/types.hpp"
#include "solid/solid_reference.hpp"

#include <span>

namespace mpsfsi {

/// F[k] for every local particle k of `ref` from the positions x (indexed by particle index; bonds
/// through the nearest periodic image), F by local index.
template <int Dim>
void deformation_gradient(const SolidReference<Dim>& ref, std::span<const Vec<Dim>> field, std::span<Mat<Dim>> F);

/// The sum of one local particle (shared by deformation_gradient and the velocity gradient): the
/// gradient of a field (a velocity) over the reference neighbourhood, field_j - field_i per bond.
/// For positions use position_gradient (the bond through the nearest periodic image).
template <int Dim>
inline Mat<Dim> reference_gradient(const SolidReference<Dim>& ref, std::span<const Vec<Dim>> field, Index k) {
  const Index b = ref.solid.begin;
  const Vec<Dim> fi = field[b + k];
  Mat<Dim> S = Mat<Dim>::Zero();
  for (std::size_t p = ref.offsets[k]; p < ref.offsets[k + 1]; ++p)
    S.noalias() += (ref.omega[p] * (field[b + ref.neighbors[p]] - fi)) * ref.X_ij[p].transpose();
  return S * ref.A_inv[k];
}

/// F_i of one local particle k from the positions x: reference_gradient with each bond x_j - x_i
/// through the nearest periodic image (the plain difference without periodic axes, bit for bit).
template <int Dim>
inline Mat<Dim> position_gradient(const SolidReference<Dim>& ref, std::span<const Vec<Dim>> x, Index k) {
  if (!ref.wraps) return reference_gradient<Dim>(ref, x, k);
  const Index b = ref.solid.begin;
  const Vec<Dim> xi = x[b + k];
  Mat<Dim> S = Mat<Dim>::Zero();
  for (std::size_t p = ref.offsets[k]; p < ref.offsets[k + 1]; ++p)
    S.noalias() += (ref.omega[p] * ref.separation(xi, x[b + ref.neighbors[p]])) * ref.X_ij[p].transpose();
  return S * ref.A_inv[k];
}

}  // namespace mpsfsi
