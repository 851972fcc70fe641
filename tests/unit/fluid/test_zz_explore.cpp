// SPDX-License-Identifier: MIT
// TEMPORARY exploration (not part of the delivered tests).
#include "core/cell_list_search.hpp"
#include "fluid/projection_fluid.hpp"
#include "fluid_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace mpsfsi {
namespace {

void run(const char* name, FluidParams params, Real t_end, Real dt) {
  const Real l0 = 0.02, W = 0.2, H = 0.4;
  ParticleSystem<2> ps;
  test::build_tank_scene<2>(ps, Vec<2>(0, 0), Vec<2>(W, H), Vec<2>(0, 0), Vec<2>(W, 0.6), l0);
  params.fail_on_ppe_nonconvergence = false;
  ProjectionFluid<2> fluid(ps, params, l0);
  CellListSearch<2> search;
  fluid.initialize(search, true);
  const int steps = static_cast<int>(std::lround(t_end / dt));
  Real umax_avg = 0; int cnt_avg = 0; Real floor_avg = 0;
  const Real rho = 1000, g = 9.81;
  int maxit = 0; bool conv = true;
  for (int s = 0; s < steps; ++s) {
    auto st = fluid.step(dt, search);
    if (std::getenv("HIST") && (s + 1) % (steps / 10) == 0) {
      const auto uu = ps[ps.velocity]; Real ek = 0; Real um2 = 0;
      for (Index i = ps.range(Kind::Fluid).begin; i < ps.range(Kind::Fluid).end; ++i) { ek += 0.5 * uu[i].squaredNorm(); um2 = std::max(um2, uu[i].norm()); }
      std::printf("   t=%.2f ek/m=%.3e umax=%.3e surf=%u iso=%u it=%d coll=%u nmin=%.3f nmax=%.3f rebuilt=%d\n", (s + 1) * dt, ek, um2, st.surface_count, st.isolated_count, st.ppe_iterations, st.collision_count, st.min_number_density_ratio, st.max_number_density_ratio, st.neighbor_list_rebuilt ? 1 : 0);
    }
    maxit = std::max(maxit, st.ppe_iterations); conv = conv && st.ppe_converged;
    if (s >= steps / 2) {
      umax_avg += st.max_speed_m_s; ++cnt_avg;
      const auto x = ps[ps.position]; const auto p = ps[ps.pressure];
      Real sum = 0; int c = 0;
      for (Index i = ps.range(Kind::Wall).begin; i < ps.range(Kind::Wall).end; ++i)
        if (std::abs(x[i][1] + l0 / 2) < 1e-9 && x[i][0] > 2 * l0 && x[i][0] < W - 2 * l0) { sum += p[i]; ++c; }
      floor_avg += sum / c / (rho * g * (H + l0 / 2));
    }
  }
  const auto x = ps[ps.position]; const auto u = ps[ps.velocity];
  Index imax = 0; Real um = 0;
  for (Index i = ps.range(Kind::Fluid).begin; i < ps.range(Kind::Fluid).end; ++i) if (u[i].norm() > um) { um = u[i].norm(); imax = i; }
  std::printf("%-28s floor(avg 2nd half) %.4f  max|u| avg %.3e end %.3e at (%.3f, %.3f)  it %d conv %d\n", name,
              floor_avg / cnt_avg, umax_avg / cnt_avg, um, x[imax][0], x[imax][1], maxit, conv ? 1 : 0);
}

TEST(Explore, Tank) {
  if (!std::getenv("EXPLORE")) GTEST_SKIP();
  if (std::getenv("HIST")) {
    for (auto [gname, gf] : {std::pair{"sym", PressureGradientForm::SymmetricSum}, std::pair{"orig", PressureGradientForm::Original},
                           std::pair{"gc", PressureGradientForm::Corrected}}) {
      for (Real gm : {0.01, 0.1, 1.0}) {
        FluidParams p; p.gradient = gf; p.collision = false; p.mixed_source_gamma = gm;
        char nm[64]; std::snprintf(nm, 64, "%s nocoll gamma=%.2f", gname, gm); run(nm, p, 1.0, 1e-3);
      }
    }
    return;
  }
  for (auto [gname, gf] : {std::pair{"sym", PressureGradientForm::SymmetricSum}, std::pair{"orig", PressureGradientForm::Original},
                           std::pair{"gc", PressureGradientForm::Corrected}}) {
    for (Real ac : {1e-9, 1e-8, 1e-7}) {
      FluidParams p; p.gradient = gf; p.compressibility_1_pa = ac;
      char nm[64]; std::snprintf(nm, 64, "%s mixed a=%.0e", gname, ac); run(nm, p, 1.0, 1e-3);
    }
    {
      FluidParams p; p.gradient = gf; p.source = PpeSource::HsEcs;
      char nm[64]; std::snprintf(nm, 64, "%s hs_ecs std", gname); run(nm, p, 1.0, 1e-3);
      p.laplacian = LaplacianForm::HigherOrder;
      std::snprintf(nm, 64, "%s hs_ecs hl", gname); run(nm, p, 1.0, 1e-3);
    }
    {
      FluidParams p; p.gradient = gf; p.mixed_source_gamma = 0.05;
      char nm[64]; std::snprintf(nm, 64, "%s mixed g=0.05", gname); run(nm, p, 1.0, 1e-3);
    }
  }
}

}  // namespace
}  // namespace mpsfsi
namespace mpsfsi {
namespace {
TEST(Explore, FirstStep) {
  if (!std::getenv("EXPLORE")) GTEST_SKIP();
  const Real l0 = 0.02, W = 0.2, H = 0.4;
  for (Real gm : {0.01, 1.0}) {
  ParticleSystem<2> ps;
  test::build_tank_scene<2>(ps, Vec<2>(0, 0), Vec<2>(W, H), Vec<2>(0, 0), Vec<2>(W, 0.6), l0);
  FluidParams params; params.gradient = PressureGradientForm::Original; params.collision = false; params.mixed_source_gamma = gm;
  ProjectionFluid<2> fluid(ps, params, l0);
  CellListSearch<2> search;
  fluid.initialize(search, true);
  std::printf("n0=%.4f lambda0/l0^2=%.4f N0=%.0f n0grad=%.4f particle=%u lattice=%d\n", fluid.reference().number_density.n0,
              fluid.reference().laplacian.lambda0 / (l0 * l0), fluid.reference().number_density.neighbor_count,
              fluid.reference().gradient.n0, fluid.reference().particle, fluid.reference().from_ideal_lattice);
  for (int s = 0; s < 3; ++s) {
    auto st = fluid.step(1e-3, search);
    const auto x = ps[ps.position]; const auto u = ps[ps.velocity]; const auto p = ps[ps.pressure];
    const auto role = ps[fluid.ppe_role_field()];
    std::printf("gamma %.2f step %d: maxu %.3e it %d surf %u\n", gm, s, st.max_speed_m_s, st.ppe_iterations, st.surface_count);
    for (Index i = 0; i < ps.size(); ++i)
      if (std::abs(x[i][0] - 0.11) < 0.003)
        std::printf("   kind %d role %d y=%.4f p=%.2f hydro=%.2f uy=%.3e\n", int(ps[ps.kind][i]), int(role[i]), x[i][1], p[i], 1000*9.81*(H - l0/2 - x[i][1]), u[i][1]);
  }
  }
}
}  // namespace
}  // namespace mpsfsi
