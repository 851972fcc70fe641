// SPDX-License-Identifier: MIT
// Dynamic stabilisation (Tsuruta et al. 2013): a pair closer than d is pushed apart along its line by
// du = (d - r)/(2 n0 dt) each (so the gap grows by (d - r)/n0 in one step), equal and opposite for two
// fluid particles (momentum exact), one-sided against a wall partner, and nothing happens beyond d.
#include "fluid/dynamic_stabilisation.hpp"

#include "particle_pair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mpsfsi {
namespace {

using Pair = test::ParticlePair;
using test::make_pair;

constexpr Real kL0 = 0.01, kDt = 1e-3, kN0 = 6.5;

TEST(DynamicStabilisation, CloseFluidPairIsPushedApartSymmetricallyAndKeepsMomentum) {
  Pair p = make_pair(Vec<2>(0.6 * kL0, 0.2 * kL0), Vec<2>(0.3, -0.1), Vec<2>(-0.2, 0.4));
  const DynamicStabilisationParams dp{0.95 * kL0, kN0};
  const Vec<2> m0 = p.u[0] + p.u[1];
  const Real r0 = (p.x[1] - p.x[0]).norm();
  const Vec<2> e = (p.x[1] - p.x[0]) / r0;
  const Vec<2> u0 = p.u[0];
  EXPECT_EQ(apply_dynamic_stabilisation<2>(p.x, p.u, p.nl, Range{0, 2}, dp, kDt, p.du), 2u);
  const Vec<2> expected_du0 = -(0.95 * kL0 - r0) / (2 * kN0 * kDt) * e;  // away from the partner
  EXPECT_NEAR((p.u[0] - u0 - expected_du0).norm(), 0.0, 1e-14);
  EXPECT_NEAR((p.u[0] + p.u[1] - m0).norm(), 0.0, 1e-15);
  // The gap opens by (d - r)/n0 along the pair line.
  EXPECT_NEAR((p.x[1] - p.x[0]).norm() - r0, (0.95 * kL0 - r0) / kN0, 1e-15);
}

// Applied step after step to a resting pair, DS drives the gap towards d and never past it: after k
// steps d - r = (d - r0)(1 - 1/n0)^k. Catches a wrong sign (the pair would close), a factor 2 (it
// would overshoot d for n0 < 2) or a missing 1/dt (no motion at dt = 1e-3).
TEST(DynamicStabilisation, RepeatedStepsDriveAPairTowardsTheDistanceWithoutOvershoot) {
  Pair p = make_pair(Vec<2>(0.5 * kL0, 0), Vec<2>(0, 0), Vec<2>(0, 0));
  const DynamicStabilisationParams dp{0.95 * kL0, kN0};
  const Real d = 0.95 * kL0, r0 = 0.5 * kL0;
  Real r = r0;
  for (int k = 1; k <= 40; ++k) {
    p.u = {Vec<2>(0, 0), Vec<2>(0, 0)};  // a resting pair each step: only DS moves it
    apply_dynamic_stabilisation<2>(p.x, p.u, p.nl, Range{0, 2}, dp, kDt, p.du);
    const Real rk = (p.x[1] - p.x[0]).norm();
    EXPECT_GT(rk, r);
    EXPECT_LE(rk, d);
    r = rk;
  }
  EXPECT_NEAR(d - r, (d - r0) * std::pow(1 - 1 / kN0, 40), 1e-12);
}

TEST(DynamicStabilisation, PairsBeyondTheDistanceAreUntouched) {
  Pair p = make_pair(Vec<2>(0.96 * kL0, 0), Vec<2>(1.0, 0), Vec<2>(-1.0, 0));
  const DynamicStabilisationParams dp{0.95 * kL0, kN0};
  EXPECT_EQ(apply_dynamic_stabilisation<2>(p.x, p.u, p.nl, Range{0, 2}, dp, kDt, p.du), 0u);
  EXPECT_EQ(p.u[0], Vec<2>(1.0, 0));
  EXPECT_EQ(p.x[1], Vec<2>(0.96 * kL0, 0));
}

TEST(DynamicStabilisation, WallPartnerIsNotMovedAndPushesTheFluidAway) {
  Pair p = make_pair(Vec<2>(0, -0.5 * kL0), Vec<2>(0, -1.0), Vec<2>(0, 0));  // particle 1 is a wall
  const DynamicStabilisationParams dp{0.95 * kL0, kN0};
  apply_dynamic_stabilisation<2>(p.x, p.u, p.nl, Range{0, 1}, dp, kDt, p.du);
  EXPECT_NEAR(p.u[0].y(), -1.0 + 0.45 * kL0 / (2 * kN0 * kDt), 1e-14);  // upwards, away from the wall
  EXPECT_EQ(p.u[1], Vec<2>(0, 0));
  EXPECT_EQ(p.x[1], Vec<2>(0, -0.5 * kL0));
}

}  // namespace
}  // namespace mpsfsi
