// SPDX-License-Identifier: MIT
// Assembly of the pressure Poisson equation (method.md §1.3, §1.4, §6.2).
//
// The PPE  <lap p>_i - s p_i = RHS_i,  <lap p>_i = sum_j a_ij (p_j - p_i),  s = alpha_c rho/dt^2,
// with a_ij = laplacian_pair_coefficient(...) (the same function as the explicit viscous term), is
// written over the unknowns (roles Inner and Boundary) as the SPD system A p = b:
//   A_ii = sum_{j not Excluded} a_ij + s,        A_ij = -a_ij          (j unknown)
//   b_i  = -RHS_i + sum_{j Dirichlet} a_ij p_D,j + sum_{j Excluded} a_ij rho g.(x_j - x_i)
// Dirichlet neighbours (Surface, Isolated) carry p_D (0 on a free surface); their p = p_D rows are
// eliminated, which keeps A symmetric. Excluded neighbours (dummies, deep solid) take the
// hydrostatic value p_j = p_i + rho g.(x_j - x_i) (polymps), i.e. a Neumann wall condition
// dp/dn = rho g.n, and move to b. a_ij = a_ji bit for bit (|x_j - x_i| = |x_i - x_j|), so A is exactly
// symmetric; it is positive definite when s > 0 or some row touches a Dirichlet neighbour.
// Rows are assembled in parallel straight into CSR arrays (count pass, prefix sum, fill pass; each
// row writes only its own entries, columns ascending).
#pragma once

#include "core/mps_operators.hpp"
#include "core/neighbor_list.hpp"
#include "core/types.hpp"
#include "fluid/ppe_role.hpp"

#include <Eigen/SparseCore>

#include <limits>
#include <span>
#include <vector>

namespace mpsfsi {

template <int Dim>
struct PpeMatrixTerms {
  Weight weight;          ///< Laplacian kernel (re_lap)
  Real n0 = 0;            ///< n0 of the Laplacian kernel
  Real lambda0 = 0;       ///< lambda0 of the Laplacian kernel [m^2]
  LaplacianForm form = LaplacianForm::Standard;
  Real diagonal_shift = 0;      ///< s = alpha_c rho/dt^2 [1/m^2]
  Real density_kg_m3 = 0;       ///< rho, for the hydrostatic value of Excluded neighbours
  Vec<Dim> gravity = Vec<Dim>::Zero();
};

struct PpeSystem {
  static constexpr Index kNoRow = std::numeric_limits<Index>::max();
  Eigen::SparseMatrix<Real, Eigen::RowMajor, int> matrix;  ///< A (SPD)
  Eigen::VectorXd rhs;                                     ///< b
  std::vector<Index> particle_of_row;                      ///< row k -> particle
  std::vector<Index> row_of_particle;                      ///< particle -> row, kNoRow if not an unknown
};

/// Builds A and b. `source` holds RHS_i per particle; `dirichlet_pressure` p_D per particle, or is
/// empty for p_D = 0.
template <int Dim>
void assemble_ppe(std::span<const Vec<Dim>> x, const NeighborList& nl, std::span<const PpeRole> roles,
                  std::span<const Real> source, std::span<const Real> dirichlet_pressure,
                  const PpeMatrixTerms<Dim>& terms, PpeSystem& out);

}  // namespace mpsfsi
