// SPDX-License-Identifier: MIT
// build_particles: the perturbation_l0 key of fluid and solid bodies (stability suite, case 5).
#include "core/particles.hpp"
#include "run/build_particles.hpp"
#include "scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mpsfsi {
namespace {

constexpr const char* kScene = R"(
[simulation]
name = "perturbed"
dimension = 2
particle_spacing_m = 0.01
end_time_s = 0.1
gravity_m_s2 = [0.0, -9.81]
[domain]
min_m = [-0.1, -0.1]
max_m = [0.3, 0.3]
[fluid]
[[body]]
name = "water"
kind = "fluid"
shape = "box"
min_m = [0.0, 0.0]
max_m = [0.2, 0.1]
)";

// Every coordinate moves by at most a l0, the mean shift is small against a l0 (independent,
// centred), the shifts are not all alike, and the same scene gives the same particles.
TEST(BuildParticles, PerturbationMovesEachCoordinateByAtMostItsAmplitudeReproducibly) {
  const Scene flat = parse_scene_string(kScene, "p.toml");
  const Scene jittered = parse_scene_string(kScene, "p.toml", {"body.0.perturbation_l0=0.3"});
  ParticleSystem<2> a, b, c;
  build_particles<2>(flat, a);
  build_particles<2>(jittered, b);
  build_particles<2>(jittered, c);
  ASSERT_EQ(a.size(), b.size());
  const auto xa = a[a.position], xb = b[b.position], xc = c[c.position];
  const auto ida = a[a.id], idb = b[b.id];
  Real max_shift = 0, mean_x = 0, mean_y = 0;
  for (Index i = 0; i < a.size(); ++i) {
    // match by id (the Morton order can differ)
    const Index j = static_cast<Index>(std::find(idb.begin(), idb.end(), ida[i]) - idb.begin());
    ASSERT_LT(j, b.size());
    const Vec<2> d = xb[j] - xa[i];
    max_shift = std::max({max_shift, std::abs(d[0]), std::abs(d[1])});
    mean_x += d[0] / static_cast<Real>(a.size());
    mean_y += d[1] / static_cast<Real>(a.size());
  }
  EXPECT_LE(max_shift, 0.3 * 0.01 + 1e-15);
  EXPECT_GT(max_shift, 0.25 * 0.01);  // 200 particles: the largest of 400 uniform shifts is near a
  // 4 standard deviations of the mean of N uniform shifts in [-a, a]: 4 a / sqrt(3 N)
  const Real mean_bound = 4 * 0.003 / std::sqrt(3.0 * static_cast<Real>(a.size()));
  EXPECT_LT(std::abs(mean_x), mean_bound);
  EXPECT_LT(std::abs(mean_y), mean_bound);
  for (Index i = 0; i < b.size(); ++i) EXPECT_EQ(xb[i], xc[i]);
}

}  // namespace
}  // namespace mpsfsi
