// SPDX-License-Identifier: MIT
// hypre PCG + BoomerAMG for the PPE; see ppe_amg_preconditioner.hpp for the method and the MPI /
// hypre life cycle.
#include "fluid/ppe_amg_preconditioner.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace mpsfsi {

namespace {

using Matrix = Eigen::SparseMatrix<Real, Eigen::RowMajor, int>;
static_assert(std::is_same_v<HYPRE_Real, Real>, "hypre must be built with double precision");
static_assert(std::is_same_v<HYPRE_Complex, Real>, "hypre must be built with real double values");

/// Open MPI and hypre keep (and, under AddressSanitizer, report as leaked) allocations made in
/// MPI_Init / HYPRE_Init that they never free; those are not ours to fix, so the leak checker
/// ignores what is allocated while this guard lives.
class IgnoreLibraryLeaks {
 public:
  IgnoreLibraryLeaks() {
#if defined(__SANITIZE_ADDRESS__)
    __lsan_disable();
#endif
  }
  ~IgnoreLibraryLeaks() {
#if defined(__SANITIZE_ADDRESS__)
    __lsan_enable();
#endif
  }
  IgnoreLibraryLeaks(const IgnoreLibraryLeaks&) = delete;
  IgnoreLibraryLeaks& operator=(const IgnoreLibraryLeaks&) = delete;
};

/// MPI + hypre for the life of the process: constructed on first use, destroyed at exit.
class HypreRuntime {
 public:
  static void ensure() { static const HypreRuntime runtime; }

  HypreRuntime(const HypreRuntime&) = delete;
  HypreRuntime& operator=(const HypreRuntime&) = delete;

 private:
  HypreRuntime() {
    const IgnoreLibraryLeaks ignore;
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (initialized == 0) {
      // One process, no mpirun: without this Open MPI forks an orted daemon (MPI_Init as singleton).
      setenv("OMPI_MCA_ess_singleton_isolated", "1", /*overwrite=*/0);
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("BoomerAMG PPE solver: MPI_Init_thread failed");
      owns_mpi_ = true;
    }
#if HYPRE_RELEASE_NUMBER >= 22000
    HYPRE_Init();
#endif
  }
  ~HypreRuntime() {
    const IgnoreLibraryLeaks ignore;
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized != 0) return;  // the program finalised MPI itself
#if HYPRE_RELEASE_NUMBER >= 22000
    HYPRE_Finalize();
#endif
    if (owns_mpi_) MPI_Finalize();
  }

  bool owns_mpi_ = false;
};

// ---- RAII handles -------------------------------------------------------------------------------

struct IjMatrix {
  HYPRE_IJMatrix h = nullptr;
  IjMatrix() = default;
  IjMatrix(const IjMatrix&) = delete;
  IjMatrix& operator=(const IjMatrix&) = delete;
  ~IjMatrix() {
    if (h != nullptr) HYPRE_IJMatrixDestroy(h);
  }
};
struct IjVector {
  HYPRE_IJVector h = nullptr;
  IjVector() = default;
  IjVector(const IjVector&) = delete;
  IjVector& operator=(const IjVector&) = delete;
  ~IjVector() {
    if (h != nullptr) HYPRE_IJVectorDestroy(h);
  }
};
struct AmgSolver {
  HYPRE_Solver h = nullptr;
  AmgSolver() = default;
  AmgSolver(const AmgSolver&) = delete;
  AmgSolver& operator=(const AmgSolver&) = delete;
  ~AmgSolver() {
    if (h != nullptr) HYPRE_BoomerAMGDestroy(h);
  }
};
struct PcgSolver {
  HYPRE_Solver h = nullptr;
  PcgSolver() = default;
  PcgSolver(const PcgSolver&) = delete;
  PcgSolver& operator=(const PcgSolver&) = delete;
  ~PcgSolver() {
    if (h != nullptr) HYPRE_ParCSRPCGDestroy(h);
  }
};

/// The rows 0..n-1 as hypre's global indices.
std::vector<HYPRE_BigInt> row_indices(HYPRE_BigInt n) {
  std::vector<HYPRE_BigInt> rows(static_cast<std::size_t>(n));
  std::iota(rows.begin(), rows.end(), HYPRE_BigInt{0});
  return rows;
}

/// A (compressed, RowMajor) -> hypre IJ / ParCSR on one process.
void copy_matrix(const Matrix& A, std::span<const HYPRE_BigInt> rows, IjMatrix& out) {
  const auto n = static_cast<HYPRE_BigInt>(A.rows());
  HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &out.h);
  HYPRE_IJMatrixSetObjectType(out.h, HYPRE_PARCSR);
  std::vector<HYPRE_Int> row_sizes(static_cast<std::size_t>(n));
  const int* outer = A.outerIndexPtr();
  for (std::size_t i = 0; i < row_sizes.size(); ++i) row_sizes[i] = static_cast<HYPRE_Int>(outer[i + 1] - outer[i]);
  HYPRE_IJMatrixSetRowSizes(out.h, row_sizes.data());
  HYPRE_IJMatrixInitialize(out.h);
  if constexpr (std::is_same_v<HYPRE_BigInt, int>) {
    HYPRE_IJMatrixSetValues(out.h, static_cast<HYPRE_Int>(n), row_sizes.data(), rows.data(), A.innerIndexPtr(),
                            A.valuePtr());
  } else {
    const std::vector<HYPRE_BigInt> cols(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    HYPRE_IJMatrixSetValues(out.h, static_cast<HYPRE_Int>(n), row_sizes.data(), rows.data(), cols.data(), A.valuePtr());
  }
  HYPRE_IJMatrixAssemble(out.h);
}

void make_vector(std::span<const HYPRE_BigInt> rows, const Eigen::VectorXd& v, IjVector& out) {
  const auto n = static_cast<HYPRE_BigInt>(rows.size());
  HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &out.h);
  HYPRE_IJVectorSetObjectType(out.h, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(out.h);
  HYPRE_IJVectorSetValues(out.h, static_cast<HYPRE_Int>(n), rows.data(), v.data());
  HYPRE_IJVectorAssemble(out.h);
}

template <class Handle>
void* object_of(Handle h) {
  void* obj = nullptr;
  if constexpr (std::is_same_v<Handle, HYPRE_IJMatrix>) {
    HYPRE_IJMatrixGetObject(h, &obj);
  } else {
    HYPRE_IJVectorGetObject(h, &obj);
  }
  return obj;
}

void configure_amg(HYPRE_Solver amg, const BoomerAmgSettings& s) {
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  HYPRE_BoomerAMGSetMaxIter(amg, 1);  // preconditioner: one V-cycle per PCG iteration
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetCycleType(amg, 1);
  HYPRE_BoomerAMGSetCoarsenType(amg, s.coarsen_type);
  HYPRE_BoomerAMGSetInterpType(amg, s.interp_type);
  HYPRE_BoomerAMGSetStrongThreshold(amg, s.strong_threshold);
  HYPRE_BoomerAMGSetPMaxElmts(amg, s.interp_max_elements);
  HYPRE_BoomerAMGSetAggNumLevels(amg, s.aggressive_levels);
  HYPRE_BoomerAMGSetRelaxType(amg, s.relax_type);  // all levels; the coarsest is re-set below
  HYPRE_BoomerAMGSetCycleRelaxType(amg, 9, 3);      // coarsest grid: Gaussian elimination
  HYPRE_BoomerAMGSetNumSweeps(amg, 1);
}

}  // namespace

PpeSolveStats solve_ppe_boomer_amg(const Matrix& A, const Eigen::VectorXd& b, Real relative_tolerance,
                                   int max_iterations, Eigen::VectorXd& p, const BoomerAmgSettings& settings) {
  if (p.size() != b.size()) p = Eigen::VectorXd::Zero(b.size());
  PpeSolveStats stats;
  const Real bnorm = b.norm();
  if (b.size() == 0 || bnorm == 0) {  // p = 0 is the exact solution of an SPD system
    p.setZero();
    stats.converged = true;
    return stats;
  }
  auto true_residual = [&] { return (b - A * p).norm() / bnorm; };
  stats.relative_residual = true_residual();
  if (stats.relative_residual <= relative_tolerance) {  // warm start already converged
    stats.converged = true;
    return stats;
  }
  if (!A.isCompressed()) throw std::invalid_argument("solve_ppe_boomer_amg: the matrix must be compressed");

  HypreRuntime::ensure();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<HYPRE_BigInt> rows = row_indices(static_cast<HYPRE_BigInt>(A.rows()));
  IjMatrix ij_a;
  IjVector ij_b, ij_x;
  copy_matrix(A, rows, ij_a);
  make_vector(rows, b, ij_b);
  make_vector(rows, p, ij_x);
  auto* par_a = static_cast<HYPRE_ParCSRMatrix>(object_of(ij_a.h));
  auto* par_b = static_cast<HYPRE_ParVector>(object_of(ij_b.h));
  auto* par_x = static_cast<HYPRE_ParVector>(object_of(ij_x.h));

  AmgSolver amg;
  HYPRE_BoomerAMGCreate(&amg.h);
  configure_amg(amg.h, settings);
  PcgSolver pcg;
  HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg.h);
  HYPRE_PCGSetTwoNorm(pcg.h, 1);  // |r| / |b|, the criterion of the Eigen solvers
  HYPRE_PCGSetPrintLevel(pcg.h, 0);
  HYPRE_PCGSetPrecond(pcg.h, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                      reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg.h);
  HYPRE_PCGSetMaxIter(pcg.h, max_iterations);
  HYPRE_PCGSetTol(pcg.h, relative_tolerance);
  HYPRE_ParCSRPCGSetup(pcg.h, par_a, par_b, par_x);  // builds the AMG hierarchy
  stats.setup_s = std::chrono::duration<Real>(std::chrono::steady_clock::now() - t0).count();

  // hypre stops on its recursively updated residual; accept only on the true one. A restart from
  // the current p with a tighter target (at most a few times) covers the rare drift between them.
  Real target = relative_tolerance;
  for (int attempt = 0; attempt < 4 && stats.iterations < max_iterations; ++attempt) {
    if (attempt > 0) {
      HYPRE_IJVectorSetValues(ij_x.h, static_cast<HYPRE_Int>(rows.size()), rows.data(), p.data());
      HYPRE_PCGSetMaxIter(pcg.h, max_iterations - stats.iterations);
      HYPRE_PCGSetTol(pcg.h, target);
    }
    HYPRE_ParCSRPCGSolve(pcg.h, par_a, par_b, par_x);
    HYPRE_Int its = 0;
    HYPRE_PCGGetNumIterations(pcg.h, &its);
    HYPRE_ClearAllErrors();  // non-convergence is judged below, on the true residual
    stats.iterations += static_cast<int>(its);
    HYPRE_IJVectorGetValues(ij_x.h, static_cast<HYPRE_Int>(rows.size()), rows.data(), p.data());
    stats.relative_residual = true_residual();
    if (stats.relative_residual <= relative_tolerance || its == 0) break;
    target *= 0.1;
  }
  stats.converged = stats.relative_residual <= relative_tolerance;
  return stats;
}

}  // namespace mpsfsi
