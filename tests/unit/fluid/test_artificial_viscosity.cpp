// SPDX-License-Identifier: MIT
// The weakly compressible model's pair viscosity (artificial_viscosity.hpp): it acts on approaching
// pairs only, along the line between them, equal and opposite, with the stated magnitude.
#include "fluid/artificial_viscosity.hpp"
#include "particle_pair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

namespace mpsfsi {
namespace {

constexpr Real kNu = 1e-3, kN0 = 6.0, kLambda0 = 0.3;

std::vector<Vec<2>> accel_of(const test::ParticlePair& p) {
  const Weight w{WeightFunction::KoshizukaOka, 0.9};
  std::vector<Vec<2>> a(2, Vec<2>::Zero());
  artificial_viscosity_acceleration<2>(p.x, p.u, p.nl, w, kN0, kLambda0, kNu, Range{0, 2}, a);
  return a;
}

TEST(ArtificialViscosity, BrakesAnApproachingPairAlongItsLineAndConservesMomentum) {
  // b at (0.3, 0.4) (r = 0.5, e = (0.6, 0.8)) moving at (-1, 0.5) towards a at rest: u_ab . e = -0.2.
  const auto p = test::make_pair(Vec<2>(0.3, 0.4), Vec<2>(0, 0), Vec<2>(-1.0, 0.5));
  const auto a = accel_of(p);
  const Vec<2> e(0.6, 0.8);
  const Real w = 0.9 / 0.5 - 1;
  const Real expect = kNu * 4 * 4 / (kLambda0 * kN0) * (-0.2) * w;  // nu (d+2)(2d/(lambda0 n0)) (u.e) w
  EXPECT_NEAR(a[0].dot(e), expect, 1e-12);                          // a pushed away from b
  EXPECT_NEAR(std::abs(a[0][0] * e[1] - a[0][1] * e[0]), 0, 1e-14);  // along the line only
  EXPECT_LT(a[0].dot(e), 0);
  EXPECT_NEAR((a[0] + a[1]).norm(), 0, 1e-14);  // equal and opposite (equal masses)
  // the relative normal velocity falls: d/dt (u_b - u_a).e = (a_b - a_a).e > 0 (it was negative)
  EXPECT_GT((a[1] - a[0]).dot(e), 0);
}

TEST(ArtificialViscosity, LeavesRecedingAndShearingPairsAlone) {
  const auto receding = test::make_pair(Vec<2>(0.5, 0), Vec<2>(0, 0), Vec<2>(1, 0.3));
  const auto shearing = test::make_pair(Vec<2>(0.5, 0), Vec<2>(0, 0), Vec<2>(0, 2));
  for (const auto* p : {&receding, &shearing}) {
    const auto a = accel_of(*p);
    EXPECT_EQ(a[0].norm(), 0);
    EXPECT_EQ(a[1].norm(), 0);
  }
}

}  // namespace
}  // namespace mpsfsi
