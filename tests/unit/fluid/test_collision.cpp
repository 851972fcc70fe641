// SPDX-License-Identifier: MIT
// Lee et al. (2011) pair collision: only approaching pairs closer than alpha l0 react; for two fluid
// particles the relative normal velocity drops by the factor (1 - k) and the pair momentum is exact;
// a wall partner is not moved and removes k of the fluid particle's normal approach velocity.
#include "fluid/particle_collision.hpp"

#include "particle_pair.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mpsfsi {
namespace {

using Pair = test::ParticlePair;
using test::make_pair;

TEST(Collision, ApproachingFluidPairLosesFractionKOfNormalVelocityAndKeepsMomentum) {
  Pair p = make_pair(Vec<2>(0.008, 0), Vec<2>(1.0, 0.3), Vec<2>(-0.5, 0.1));  // l0 = 0.01: r = 0.8 l0
  const CollisionParams cp{0.85 * 0.01, 0.2, true};
  const Vec<2> m0 = p.u[0] + p.u[1];
  const Real vn0 = (p.u[0] - p.u[1]).x();
  EXPECT_EQ(apply_particle_collision<2>(p.x, p.u, p.nl, Range{0, 2}, cp, 1e-3, p.du), 2u);
  EXPECT_NEAR((p.u[0] - p.u[1]).x(), (1 - 0.2) * vn0, 1e-15);
  EXPECT_EQ((p.u[0] + p.u[1] - m0).norm(), 0.0);  // equal and opposite, bit for bit
  EXPECT_DOUBLE_EQ(p.u[0].y(), 0.3);               // tangential velocity untouched
  EXPECT_NEAR(p.x[0].x(), 1e-3 * p.du[0].x(), 1e-18);  // r* follows u*
}

TEST(Collision, RecedingOrDistantPairsAreUntouched) {
  const CollisionParams cp{0.85 * 0.01, 0.2, true};
  Pair receding = make_pair(Vec<2>(0.008, 0), Vec<2>(-1.0, 0), Vec<2>(1.0, 0));
  EXPECT_EQ(apply_particle_collision<2>(receding.x, receding.u, receding.nl, Range{0, 2}, cp, 1e-3, receding.du), 0u);
  Pair distant = make_pair(Vec<2>(0.009, 0), Vec<2>(1.0, 0), Vec<2>(-1.0, 0));
  EXPECT_EQ(apply_particle_collision<2>(distant.x, distant.u, distant.nl, Range{0, 2}, cp, 1e-3, distant.du), 0u);
}

TEST(Collision, WallPartnerIsNotMovedAndRemovesFractionKOfApproach) {
  Pair p = make_pair(Vec<2>(0, -0.008), Vec<2>(0.2, -1.0), Vec<2>(0, 0));  // particle 1 is a wall
  const CollisionParams cp{0.85 * 0.01, 0.2, true};
  apply_particle_collision<2>(p.x, p.u, p.nl, Range{0, 1}, cp, 1e-3, p.du);
  EXPECT_NEAR(p.u[0].y(), -(1 - 0.2), 1e-15);
  EXPECT_EQ(p.u[1], Vec<2>(0, 0));
  EXPECT_EQ(p.x[1], Vec<2>(0, -0.008));
  const CollisionParams fluid_only{0.85 * 0.01, 0.2, false};
  Pair q = make_pair(Vec<2>(0, -0.008), Vec<2>(0.2, -1.0), Vec<2>(0, 0));
  EXPECT_EQ(apply_particle_collision<2>(q.x, q.u, q.nl, Range{0, 1}, fluid_only, 1e-3, q.du), 0u);
}

}  // namespace
}  // namespace mpsfsi
