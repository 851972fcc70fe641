// SPDX-License-Identifier: MIT
// Reference configuration of the total-Lagrangian solid (method.md §2.2), fixed at t = 0:
//   N0(i)    solid particles of the same body with 0 < |X_ij| < re in the reference configuration
//   X_ij     = X_j - X_i
//   w_ij     = w(|X_ij|), the MPS weight (core/weight.hpp)
//   omega_ij = w_ij / |X_ij|^2
//   A_i      = sum_j omega_ij X_ij (x) X_ij, stored as A_i^-1: the corrected-gradient matrix of
//              Khayyer & Gotoh (2011) in the reference configuration, up to the factor 1/n0
//              (Bonet & Lok 1999 call it the gradient correction); with it F is exact for any affine
//              motion, also where the neighbourhood is truncated at a free surface
//   V_i      = l0^d
// The neighbours are stored in local indices k = i - solid.begin, with one X_ij and omega_ij per
// pair; pairs are symmetric (j in N0(i) <=> i in N0(j)) and X_ji = -X_ij, omega_ji = omega_ij
// bitwise, which makes the pair forces exactly antisymmetric.
#pragma once

#include "core/periodic_axes.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace mpsfsi {

template <int Dim>
struct SolidReference {
  Range solid{};                     ///< particle index range the reference was built for
  std::vector<std::int32_t> ids;     ///< stable particle id of each local particle (detects reordering)
  std::vector<std::size_t> offsets;  ///< CSR: pairs of local particle k are [offsets[k], offsets[k+1])
  std::vector<Index> neighbors;      ///< local index of j, ascending within a row
  std::vector<Vec<Dim>> X_ij;        ///< X_j - X_i [m]
  std::vector<Real> omega;           ///< omega_ij = w(|X_ij|) / |X_ij|^2 [1/m^2]
  std::vector<Mat<Dim>> A_inv;       ///< A_i^-1 [m^0: A is sum omega X X, dimensionless]
  std::vector<Real> weight_sum;      ///< n0_i = sum_j w_ij (reference number density of i)
  Real volume_m3 = 0;                ///< V_i = l0^d (per metre of span in 2D: m^2)
  PeriodicAxes periodic;             ///< periodic axes of the domain: bonds through the nearest image
  bool wraps = false;                ///< periodic.any(), the one test of the bond loops

  /// x_j - x_i of a bond (positions only), through the nearest periodic image.
  [[nodiscard]] Vec<Dim> separation(const Vec<Dim>& xi, const Vec<Dim>& xj) const {
    if (!wraps) [[likely]]
      return xj - xi;
    return periodic.minimum_image<Dim>(xj - xi);
  }

  [[nodiscard]] Index size() const { return solid.size(); }
  [[nodiscard]] std::size_t pair_count() const { return neighbors.size(); }
  [[nodiscard]] std::size_t count(Index k) const { return offsets[k + 1] - offsets[k]; }
};

/// Builds the reference data for the particles of `solid` from their positions X (indexed by
/// particle index), their body ids and particle ids. Pairs link only particles of the same body.
/// Throws std::invalid_argument naming the particle when its A_i is singular or badly conditioned
/// (reciprocal condition number < min_rcond): a body thinner than two particles, or an isolated
/// particle.
template <int Dim>
SolidReference<Dim> build_solid_reference(std::span<const Vec<Dim>> X, std::span<const std::int32_t> body,
                                          std::span<const std::int32_t> ids, Range solid, Real l0,
                                          const Weight& weight, Real min_rcond = 1e-6,
                                          const PeriodicAxes& periodic = {});

}  // namespace mpsfsi
