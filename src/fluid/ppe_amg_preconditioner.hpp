// SPDX-License-Identifier: MIT
// Conjugate gradients preconditioned by one algebraic-multigrid V-cycle (hypre BoomerAMG) for the
// SPD pressure system A p = b (method.md §6.2). BoomerAMG: Henson & Yang (2002), Appl. Numer. Math.
// 41, 155-177; classical (Ruge-Stueben) coarsening and interpolation: Ruge & Stueben (1987), in
// Multigrid Methods, SIAM, 73-130. Iterations stay nearly constant as l0 falls, where Jacobi- or
// IC-CG grow like L/l0.
//
// hypre's own PCG (ParCSR, MPI_COMM_SELF) runs on a copy of A; the stopping test is checked again
// on the true residual |b - A p| / |b| of the returned p, and PCG restarts from it if hypre's
// recursively updated residual had drifted below the true one.
//
// MPI and hypre are initialised lazily, once per process, on the first call (only if the program
// has not initialised MPI itself: MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED), then
// HYPRE_Init) and finalised at exit by a function-local static (MPI only if it was initialised
// here). Before that MPI_Init, OMPI_MCA_ess_singleton_isolated=1 is set unless the environment sets
// it: it keeps Open MPI from starting an `orted` daemon for the single process. Calls must come
// from one thread at a time (the time loop calls from its main thread); hypre runs serially.
// Nothing here is visible in the interface: no hypre or MPI header is included.
#pragma once

#include "core/types.hpp"
#include "fluid/ppe_solver.hpp"

#include <Eigen/SparseCore>

namespace mpsfsi {

/// BoomerAMG options (hypre's numbering, HYPRE_parcsr_ls.h). The defaults were measured fastest on
/// dam-break PPE matrices of 1.6e5 and 6.4e5 rows (docs/performance.md, "PPE preconditioners"):
/// Falgout coarsening with classical interpolation took 6 PCG iterations and 30 % less time than
/// HMIS + extended+i (7 iterations); aggressive coarsening halves the set-up but doubles the
/// iterations, for about the same total.
struct BoomerAmgSettings {
  int coarsen_type = 6;          ///< 6 = Falgout (Ruge-Stueben + CLJP); 10 = HMIS, 8 = PMIS
  int interp_type = 0;           ///< 0 = classical; 6 = extended+i (for HMIS / PMIS)
  Real strong_threshold = 0.25;  ///< strength of connection (0.25 for 2D, 0.5 usual in 3D)
  int relax_type = 6;            ///< 6 = hybrid symmetric Gauss-Seidel (symmetric, as PCG needs)
  int interp_max_elements = 4;   ///< P_max_elmts: interpolation truncation
  int aggressive_levels = 0;     ///< levels of aggressive coarsening (0 = none)
};

/// PCG + one BoomerAMG V-cycle per iteration; same contract as solve_ppe (p: warm start in,
/// solution out; converged when |b - A p| <= tol |b| within max_iterations).
PpeSolveStats solve_ppe_boomer_amg(const Eigen::SparseMatrix<Real, Eigen::RowMajor, int>& A, const Eigen::VectorXd& b,
                                   Real relative_tolerance, int max_iterations, Eigen::VectorXd& p,
                                   const BoomerAmgSettings& settings = {});

}  // namespace mpsfsi
