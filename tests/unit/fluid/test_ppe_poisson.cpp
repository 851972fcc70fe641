// SPDX-License-Identifier: MIT
// The assembled PPE matrix as a Poisson solver (method.md §4.2): lap p = f on the unit square with
// Dirichlet data on the boundary particles (all particles within re outside the square), manufactured
// solution p = cos(pi x) cos(pi y) + x^2 y. The standard MPS Laplacian is exact for quadratics on
// the lattice and second-order accurate for smooth fields, so the error must fall like l0^2.
#include "core/cell_list_search.hpp"
#include "core/geometry.hpp"
#include "core/mps_operators.hpp"
#include "fluid/ppe_assembly.hpp"
#include "fluid/ppe_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace mpsfsi {
namespace {

constexpr Real kPi = std::numbers::pi;

Real exact(const Vec<2>& x) { return std::cos(kPi * x[0]) * std::cos(kPi * x[1]) + x[0] * x[0] * x[1]; }
Real laplacian_of_exact(const Vec<2>& x) {
  return -2 * kPi * kPi * std::cos(kPi * x[0]) * std::cos(kPi * x[1]) + 2 * x[1];
}

struct PoissonResult {
  Real max_error = 0;  ///< max |p - p_exact| over the unknowns
  int iterations = 0;
  bool converged = false;
};

PoissonResult solve_manufactured(int cells, LaplacianForm form, PpePreconditioner pre, Real re_l0 = 2.1) {
  const Real l0 = 1.0 / cells;
  const Weight w{WeightFunction::KoshizukaOka, re_l0 * l0};
  const Real margin = std::ceil(re_l0) * l0;
  auto x = fill_box<2>(Vec<2>(0, 0), Vec<2>(1, 1), l0);
  const std::size_t inner = x.size();
  for (const auto& p : fill_box<2>(Vec<2>::Constant(-margin), Vec<2>::Constant(1 + margin), l0))
    if (p[0] < 0 || p[0] > 1 || p[1] < 0 || p[1] > 1) x.push_back(p);
  std::vector<PpeRole> roles(x.size(), PpeRole::Surface);
  std::fill(roles.begin(), roles.begin() + static_cast<std::ptrdiff_t>(inner), PpeRole::Inner);
  std::vector<Real> f(x.size(), 0), pd(x.size(), 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    f[i] = laplacian_of_exact(x[i]);
    pd[i] = exact(x[i]);
  }
  CellListSearch<2> search;
  NeighborList nl;
  search.build(x, w.re, nl);
  const ReferenceDensity ref = lattice_reference_density<2>(l0, w);
  PpeMatrixTerms<2> terms{w, ref.n0, ref.lambda0, form, 0, 1000, Vec<2>::Zero()};
  PpeSystem sys;
  assemble_ppe<2>(x, nl, roles, f, pd, terms, sys);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(sys.rhs.size());
  const PpeSolveStats s = solve_ppe(sys.matrix, sys.rhs, pre, 1e-12, 10000, p);
  PoissonResult r;
  r.iterations = s.iterations;
  r.converged = s.converged;
  for (Index k = 0; k < sys.particle_of_row.size(); ++k)
    r.max_error = std::max(r.max_error, std::abs(p[k] - exact(x[sys.particle_of_row[k]])));
  return r;
}

TEST(PpePoisson, MatrixIsExactlySymmetric) {
  // a_ij = a_ji bit for bit, so A - A^T must vanish exactly (CG relies on symmetry).
  const Real l0 = 0.1;
  const Weight w{WeightFunction::KoshizukaOka, 2.1 * l0};
  auto x = fill_box<2>(Vec<2>(0, 0), Vec<2>(1, 1), l0);
  std::vector<PpeRole> roles(x.size(), PpeRole::Inner);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i][1] > 0.9) roles[i] = PpeRole::Surface;
  std::vector<Real> f(x.size(), 1.0);
  CellListSearch<2> search;
  NeighborList nl;
  search.build(x, w.re, nl);
  const ReferenceDensity ref = lattice_reference_density<2>(l0, w);
  PpeSystem sys;
  assemble_ppe<2>(x, nl, roles, f, {}, PpeMatrixTerms<2>{w, ref.n0, ref.lambda0, LaplacianForm::Standard, 0, 1000, Vec<2>::Zero()},
                  sys);
  const Eigen::SparseMatrix<Real, Eigen::RowMajor, int> At = sys.matrix.transpose();
  EXPECT_EQ((sys.matrix - At).norm(), 0.0);
  EXPECT_EQ(sys.matrix.rows(), 90);
}

TEST(PpePoisson, StandardLaplacianConvergesSecondOrder) {
  const int cells[] = {10, 20, 40};
  Real err[3];
  for (int k = 0; k < 3; ++k) {
    const PoissonResult r = solve_manufactured(cells[k], LaplacianForm::Standard, PpePreconditioner::IncompleteCholesky);
    ASSERT_TRUE(r.converged);
    err[k] = r.max_error;
  }
  const Real order1 = std::log2(err[0] / err[1]), order2 = std::log2(err[1] / err[2]);
  std::printf("[ppe poisson, standard] max error %.3e %.3e %.3e at l0 = 1/10, 1/20, 1/40; observed order %.2f, %.2f\n",
              err[0], err[1], err[2], order1, order2);
  RecordProperty("observed_order", std::to_string(order2));
  EXPECT_GT(order1, 1.7);
  EXPECT_GT(order2, 1.7);
  EXPECT_LT(err[2], 5e-3);  // |p| ~ 1
}

TEST(PpePoisson, JacobiAndIncompleteCholeskyGiveTheSameSolution) {
  const PoissonResult a = solve_manufactured(20, LaplacianForm::Standard, PpePreconditioner::Jacobi);
  const PoissonResult b = solve_manufactured(20, LaplacianForm::Standard, PpePreconditioner::IncompleteCholesky);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_NEAR(a.max_error, b.max_error, 1e-9);
  EXPECT_LT(b.iterations, a.iterations);  // IC must beat the diagonal preconditioner
}

TEST(PpePoisson, HigherOrderLaplacianIsNotNormalisedOnTheLattice) {
  // HL (Khayyer & Gotoh 2010) returns kappa * lap p on the lattice with kappa != 1 (method.md §1.2),
  // so the solution of HL p = f is about p/kappa: the error does not fall with l0. This test pins
  // that documented behaviour: the solution error is O(1), not O(l0^2).
  const Real kappa = lattice_laplacian_constant<2>(LaplacianForm::HigherOrder, 0.05, Weight{WeightFunction::KoshizukaOka, 0.105});
  const PoissonResult r = solve_manufactured(20, LaplacianForm::HigherOrder, PpePreconditioner::IncompleteCholesky);
  std::printf("[ppe poisson, HL] lattice constant kappa = %.3f, max error %.3e at l0 = 1/20\n", kappa, r.max_error);
  EXPECT_GT(std::abs(kappa - 1), 0.5);
  EXPECT_GT(r.max_error, 0.1);
}

}  // namespace
}  // namespace mpsfsi
