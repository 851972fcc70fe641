// SPDX-License-Identifier: MIT
// Coarse still-water tank (benchmarks.md §7d): a 0.4 m deep column at l0 = 0.02 m (20 layers) in a
// tank with 1 wall and 2 dummy layers. After settling, the pressure must be hydrostatic: the wall
// pressure on the floor within a few % of rho g H, a linear profile with slope rho g, no particle
// escapes, and the mean n/n0 drift small. Catches sign and factor errors in every term of the step.
#include "core/cell_list_search.hpp"
#include "fluid/projection_fluid.hpp"
#include "fluid_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace mpsfsi {
namespace {

struct HydrostaticResult {
  Real floor_pressure_ratio = 0;  ///< mean wall pressure on the floor / (rho g (H + l0/2))
  Real slope_ratio = 0;           ///< fitted -dp/dy of interior fluid / (rho g)
  Real intercept_height = 0;      ///< height where the fitted p vanishes [m]
  Real max_speed = 0;             ///< [m/s] at the end
  Real mean_n_ratio_drift = 0;    ///< mean n/n0 - 1 over inner fluid at the end
  int escaped = 0;                ///< fluid particles outside the tank
  int interior_surface = 0;       ///< surface-flagged fluid particles deeper than 3 l0
  int max_iterations = 0;
};

HydrostaticResult run_tank(const FluidParams& params, Real t_end, Real dt) {
  const Real l0 = 0.02, W = 0.2, H = 0.4;
  ParticleSystem<2> ps;
  test::build_tank_scene<2>(ps, Vec<2>(0, 0), Vec<2>(W, H), Vec<2>(0, 0), Vec<2>(W, 0.6), l0);
  ProjectionFluid<2> fluid(ps, params, l0);
  CellListSearch<2> search;
  fluid.initialize(search, true);
  HydrostaticResult r;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) r.max_iterations = std::max(r.max_iterations, fluid.step(dt, search).ppe_iterations);

  const Real rho = params.density_kg_m3, g = 9.81;
  const auto x = ps[ps.position];
  const auto u = ps[ps.velocity];
  const auto p = ps[ps.pressure];
  const auto n = ps[ps.number_density];
  const auto role = ps[fluid.ppe_role_field()];
  // Floor wall particles under the fluid (y = -l0/2), away from the corners.
  Real sum = 0;
  int cnt = 0;
  for (Index i = ps.range(Kind::Wall).begin; i < ps.range(Kind::Wall).end; ++i)
    if (std::abs(x[i][1] + l0 / 2) < 1e-9 && x[i][0] > 2 * l0 && x[i][0] < W - 2 * l0) {
      sum += p[i];
      ++cnt;
    }
  r.floor_pressure_ratio = sum / cnt / (rho * g * (H + l0 / 2));
  // Least-squares line p = a + b y over inner fluid, columns away from the side walls.
  Real sy = 0, sp = 0, syy = 0, syp = 0, sn = 0;
  int m = 0, inner = 0;
  const Range fl = ps.range(Kind::Fluid);
  for (Index i = fl.begin; i < fl.end; ++i) {
    r.max_speed = std::max(r.max_speed, u[i].norm());
    if (x[i][0] < -l0 || x[i][0] > W + l0 || x[i][1] < -l0) ++r.escaped;
    if (role[i] == static_cast<std::uint8_t>(PpeRole::Surface) && x[i][1] < H - 3 * l0) ++r.interior_surface;
    if (role[i] == static_cast<std::uint8_t>(PpeRole::Inner)) {
      sn += n[i] / fluid.reference().number_density.n0;
      ++inner;
    }
    if (role[i] != static_cast<std::uint8_t>(PpeRole::Inner) || x[i][0] < 2 * l0 || x[i][0] > W - 2 * l0) continue;
    sy += x[i][1];
    sp += p[i];
    syy += x[i][1] * x[i][1];
    syp += x[i][1] * p[i];
    ++m;
  }
  const Real b = (m * syp - sy * sp) / (m * syy - sy * sy);
  const Real a = (sp - b * sy) / m;
  r.slope_ratio = -b / (rho * g);
  r.intercept_height = -a / b;
  r.mean_n_ratio_drift = sn / inner - 1;
  return r;
}

void print(const char* name, const HydrostaticResult& r) {
  std::printf("[hydrostatic %s] floor p/(rho g (H+l0/2)) = %.4f, slope/(rho g) = %.4f, p = 0 at y = %.4f m, "
              "max|u| = %.2e m/s, mean n/n0 - 1 = %.2e, escaped %d, interior surface %d, max PPE iterations %d\n",
              name, r.floor_pressure_ratio, r.slope_ratio, r.intercept_height, r.max_speed, r.mean_n_ratio_drift, r.escaped,
              r.interior_surface, r.max_iterations);
}

TEST(Hydrostatic, DefaultModelGivesHydrostaticPressure) {
  const FluidParams params;  // defaults: mixed source, standard Laplacian, default gradient, IC
  const HydrostaticResult r = run_tank(params, 1.0, 1e-3);
  print("default", r);
  EXPECT_NEAR(r.floor_pressure_ratio, 1.0, 0.05);
  EXPECT_NEAR(r.slope_ratio, 1.0, 0.05);
  EXPECT_LT(r.max_speed, 0.05);
  EXPECT_LT(std::abs(r.mean_n_ratio_drift), 0.02);
  EXPECT_EQ(r.escaped, 0);
  EXPECT_EQ(r.interior_surface, 0);
}

TEST(Hydrostatic, CompareGradientForms) {
  for (auto [name, form] : {std::pair{"cmps", PressureGradientForm::Antisymmetric},
                            std::pair{"symmetric_sum", PressureGradientForm::SymmetricSum},
                            std::pair{"original", PressureGradientForm::Original},
                            std::pair{"gc", PressureGradientForm::Corrected}}) {
    FluidParams params;
    params.gradient = form;
    params.fail_on_ppe_nonconvergence = false;
    print(name, run_tank(params, 1.0, 1e-3));
  }
}

}  // namespace
}  // namespace mpsfsi
