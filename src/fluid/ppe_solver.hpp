// SPDX-License-Identifier: MIT
// Solution of the SPD pressure system A p = b by preconditioned conjugate gradients, warm started
// from the previous pressure (method.md §6.2). Preconditioners: Jacobi (diagonal) or incomplete
// Cholesky (Eigen::IncompleteCholesky, natural ordering: the particle order, which the time loop
// keeps spatially sorted), both with Eigen's CG; or one BoomerAMG V-cycle with hypre's PCG
// (ppe_amg_preconditioner.hpp). Convergence is by the relative residual |b - A p| <= tol |b|;
// the maximum iteration count is only a safety limit, and reaching it is reported as failure.
#pragma once

#include "core/types.hpp"
#include "fluid/fluid_params.hpp"

#include <Eigen/SparseCore>

namespace mpsfsi {

struct PpeSolveStats {
  int iterations = 0;
  Real relative_residual = 0;  ///< true residual |b - A p| / |b| of the returned p (0 when b = 0)
  bool converged = false;
  Real setup_s = 0;  ///< wall time of the preconditioner set-up (IC factorisation, AMG hierarchy) [s]
};

/// p holds the initial guess on entry (resized to zero if its size is wrong) and the solution on exit.
PpeSolveStats solve_ppe(const Eigen::SparseMatrix<Real, Eigen::RowMajor, int>& A, const Eigen::VectorXd& b,
                        PpePreconditioner preconditioner, Real relative_tolerance, int max_iterations,
                        Eigen::VectorXd& p);

}  // namespace mpsfsi
