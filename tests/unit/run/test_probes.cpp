// SPDX-License-Identifier: MIT
// Probe sampling: a pressure probe is the mean over fluid and wall particles within its radius, a
// velocity probe the mean fluid velocity, front_x the largest x in the probe's height band.
#include "run/probes.hpp"

#include <gtest/gtest.h>

using namespace mpsfsi;

namespace {

Scene probe_scene() {
  Scene s;
  s.dimension = 2;
  s.particle_spacing_m = 1.0;
  ProbeSpec p{"p", ProbeSpec::Quantity::Pressure, {0, 0, 0}, 1.5, 0};
  ProbeSpec v{"u", ProbeSpec::Quantity::Velocity, {0, 0, 0}, 1.5, 0};
  ProbeSpec f{"front", ProbeSpec::Quantity::FrontX, {0, 0, 0}, 0.5, 0};
  s.probes = {p, v, f};
  return s;
}

}  // namespace

TEST(Probes, MeansOverParticlesInRangeAndFrontInBand) {
  ParticleSystem<2> ps;
  // fluid at (0,0) (1,0) (5,0) and (3,1); a wall particle at (0,-1); a dummy at (-1,0) (ignored)
  std::vector<Vec<2>> fluid{{0, 0}, {1, 0}, {5, 0}, {3, 1}};
  std::vector<Vec<2>> wall{{0, -1}};
  std::vector<Vec<2>> dummy{{-1, 0}};
  ps.add_particles(Kind::Fluid, fluid, 0);
  ps.add_particles(Kind::Wall, wall, 1);
  ps.add_particles(Kind::Dummy, dummy, 1);
  ps.sort_by_kind();
  auto p = ps[ps.pressure];
  auto u = ps[ps.velocity];
  const auto x = ps[ps.position];
  for (Index i = 0; i < ps.size(); ++i) {
    p[i] = 100 * x[i].x() + 10 * x[i].y() + 7;  // distinct values per particle
    u[i] = Vec<2>(x[i].x(), 2.0);
  }
  const ProbeSampler<2> sampler(probe_scene());
  const auto cols = sampler.columns();
  ASSERT_EQ(cols.size(), 4u);  // p, u_x, u_y, front
  EXPECT_EQ(cols[1].name, "u_x");
  const auto v = sampler.sample(ps);
  // In range (r < 1.5 of the origin): fluid (0,0) p = 7, fluid (1,0) p = 107, wall (0,-1) p = -3.
  EXPECT_DOUBLE_EQ(v[0], (7.0 + 107.0 - 3.0) / 3.0);
  // Mean fluid velocity of (0,0) and (1,0): (0.5, 2).
  EXPECT_DOUBLE_EQ(v[1], 0.5);
  EXPECT_DOUBLE_EQ(v[2], 2.0);
  // Height band |y| < 0.5: fluid at x = 0, 1, 5 -> front 5 (the particle at y = 1 is outside).
  EXPECT_DOUBLE_EQ(v[3], 5.0);
}
