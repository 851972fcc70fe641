// SPDX-License-Identifier: MIT
// TEMPORARY performance measurement (not part of the delivered tests).
#include "core/cell_list_search.hpp"
#include "fluid/projection_fluid.hpp"
#include "fluid_scenes.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace mpsfsi {
namespace {

TEST(Explore, DamBreakPerformance) {
  if (!std::getenv("EXPLORE")) GTEST_SKIP();
  const Real L = 0.146, H = 0.292;
  const int res[] = {50, 100, 200};
  const int nres = std::getenv("NRES") ? std::atoi(std::getenv("NRES")) : 3;
  const int steps = std::getenv("STEPS") ? std::atoi(std::getenv("STEPS")) : 30;
  for (int k = 0; k < nres; ++k) {
    const Real l0 = L / res[k];
    for (auto pre : {PpePreconditioner::Jacobi, PpePreconditioner::IncompleteCholesky}) {
      ParticleSystem<2> ps;
      test::build_tank_scene<2>(ps, Vec<2>(0, 0), Vec<2>(L, H), Vec<2>(0, 0), Vec<2>(4 * L, 1.2 * H), l0);
      FluidParams params;
      params.preconditioner = pre;
      ProjectionFluid<2> fluid(ps, params, l0);
      CellListSearch<2> search;
      fluid.initialize(search, true);
      const Real dt = 0.2 * l0 / 1.0;  // Courant 0.2 for 1 m/s (front speed ~2 m/s later)
      double it = 0, ts = 0, ta = 0, tsol = 0, to = 0, tt = 0; int cnt = 0, maxit = 0, rows = 0;
      for (int s = 0; s < steps; ++s) {
        const FluidStepStats st = fluid.step(dt, search);
        if (s >= steps / 3) {
          it += st.ppe_iterations; maxit = std::max(maxit, st.ppe_iterations);
          ts += st.timings.neighbor_search_s; ta += st.timings.ppe_assembly_s; tsol += st.timings.ppe_solve_s;
          to += st.timings.other_s; tt += st.timings.total_s; ++cnt; rows = st.ppe_unknowns;
        }
      }
      std::printf("| %7u | %6u | %6u | %-6s | %6.1f | %4d | %8.2f | %8.2f | %8.2f | %8.2f | %8.2f |\n",
                  ps.size(), ps.count(Kind::Fluid), rows, pre == PpePreconditioner::Jacobi ? "jacobi" : "ic", it / cnt, maxit,
                  1e3 * ts / cnt, 1e3 * ta / cnt, 1e3 * tsol / cnt, 1e3 * to / cnt, 1e3 * tt / cnt);
      std::fflush(stdout);
    }
  }
}

}  // namespace
}  // namespace mpsfsi
