// SPDX-License-Identifier: MIT
// The prescribed translation laws (run/motion_laws.hpp): each against its defining formula or an
// independent closed form.
#include "run/motion_laws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace mpsfsi;

namespace {
constexpr Real kG = 9.81;

MotionLawSpec solitary(Real H, Real h, Real start = 0) {
  MotionLawSpec m;
  m.law = "solitary_piston";
  m.wave_height_m = H;
  m.water_depth_m = h;
  m.start_time_s = start;
  return m;
}
}  // namespace

// Goring (1978): k = sqrt(3H/(4h^3)), c = sqrt(g(h+H)); the total stroke of the piston is the wave's
// volume over the depth, ~ 2H/(kh) = sqrt(16 H h / 3) (0.1444 m for the seed's H = 0.0343 m on
// h = 0.114 m); the peak speed is c H / (h + H) (at the crest, eta = H). The piston's displacement is the
// integral of its velocity (the two are computed separately: s from RK4, ds/dt from the formula).
TEST(MotionLaw, SolitaryPistonMatchesGoring) {
  const Real H = 0.0343, h = 0.114;
  const TranslationLaw law(solitary(H, h), kG);
  EXPECT_NEAR(law.wavenumber_1_m(), std::sqrt(3 * H / (4 * h * h * h)), 1e-12);
  EXPECT_NEAR(law.celerity_m_s(), std::sqrt(kG * (h + H)), 1e-12);
  const Real stroke = std::sqrt(16 * H * h / 3);
  EXPECT_NEAR(law.stroke_m(), stroke, 0.02 * stroke);  // the sech^2 tails beyond 0.2 % of H and the moving frame
  Real vmax = 0, s = 0;
  const Real dt = law.end_time_s() / 20000;
  for (int i = 0; i < 20000; ++i) {
    const Real t = (i + 0.5) * dt;
    vmax = std::max(vmax, law.velocity_m_s(t));
    s += dt * law.velocity_m_s(t);
  }
  const Real c = std::sqrt(kG * (h + H));
  EXPECT_NEAR(vmax, c * H / (h + H), 1e-3 * c * H / (h + H));
  EXPECT_NEAR(s, law.displacement_m(law.end_time_s()), 1e-5 * stroke);
  EXPECT_EQ(law.velocity_m_s(-1.0), 0.0);
  EXPECT_EQ(law.velocity_m_s(law.end_time_s() + 0.1), 0.0);
  EXPECT_NEAR(law.displacement_m(10 * law.end_time_s()), law.stroke_m(), 1e-15);
  // The start time shifts the law.
  const TranslationLaw later(solitary(H, h, 0.5), kG);
  EXPECT_EQ(later.displacement_m(0.4), 0.0);
  EXPECT_NEAR(later.velocity_m_s(0.5 + 0.3), law.velocity_m_s(0.3), 1e-15);
}

// omega^2 = g k tanh(kh) to round-off, and the shallow and deep limits; Biesel's piston H/S at kh = 1:
// 4 sinh^2(1) / (2 + sinh 2) = 0.98180 by hand, -> kh (shallow, 2 (kh)^2 / (2 kh + 2 kh) = kh) and -> 2 (deep).
TEST(MotionLaw, RegularPistonFollowsTheDispersionRelationAndBiesel) {
  for (const Real h : {0.05, 0.5, 5.0})
    for (const Real T : {0.5, 1.0, 3.0}) {
      const Real w = 2 * std::numbers::pi / T;
      const Real k = linear_wavenumber(w, h, kG);
      EXPECT_NEAR(kG * k * std::tanh(k * h), w * w, 1e-12 * w * w) << h << " " << T;
    }
  EXPECT_NEAR(piston_height_to_stroke(1.0), 4 * std::sinh(1.0) * std::sinh(1.0) / (2 + std::sinh(2.0)), 1e-15);
  EXPECT_NEAR(piston_height_to_stroke(1.0), 0.98180, 5e-5);
  EXPECT_NEAR(piston_height_to_stroke(1e-3) / 1e-3, 1.0, 1e-3);
  EXPECT_NEAR(piston_height_to_stroke(20.0), 2.0, 1e-6);
  // Deep water without overflow (sinh^2 / sinh alone is inf / inf = NaN past kh ~ 355), and the two
  // forms of the ratio agree where they meet.
  EXPECT_NEAR(piston_height_to_stroke(400.0), 2.0, 1e-12);
  EXPECT_NEAR(piston_height_to_stroke(10.0 + 1e-12), piston_height_to_stroke(10.0), 1e-12);

  MotionLawSpec m;
  m.law = "regular_piston";
  m.wave_height_m = 0.02;
  m.water_depth_m = 0.5;
  m.wave_period_s = 1.2;
  m.ramp_periods = 2;
  const TranslationLaw law(m, kG);
  const Real k = linear_wavenumber(2 * std::numbers::pi / 1.2, 0.5, kG);
  EXPECT_NEAR(law.stroke_m(), 0.02 / piston_height_to_stroke(k * 0.5), 1e-15);
  // After the ramp: s = (S/2) sin(omega t); the velocity is ds/dt (central difference) everywhere.
  const Real w = 2 * std::numbers::pi / 1.2;
  EXPECT_NEAR(law.displacement_m(3.0), 0.5 * law.stroke_m() * std::sin(w * 3.0), 1e-15);
  for (const Real t : {0.1, 0.7, 1.9, 2.3, 3.1, 5.0}) {
    const Real e = 1e-6;
    const Real fd = (law.displacement_m(t + e) - law.displacement_m(t - e)) / (2 * e);
    EXPECT_NEAR(law.velocity_m_s(t), fd, 1e-6 * law.stroke_m() * w) << t;
  }
  EXPECT_EQ(law.displacement_m(0.0), 0.0);
}

// A table: s linear between the rows (shifted by the start time), ds/dt the segment's slope, 0 outside.
TEST(MotionLaw, TableIsLinearBetweenRows) {
  MotionLawSpec m;
  m.law = "table";
  m.start_time_s = 1.0;
  m.table = {{{0.0, 0.0}}, {{0.5, 0.1}}, {{1.5, 0.1}}, {{2.0, -0.05}}};
  const TranslationLaw law(m, kG);
  EXPECT_NEAR(law.displacement_m(1.25), 0.05, 1e-15);
  EXPECT_NEAR(law.velocity_m_s(1.25), 0.2, 1e-15);
  EXPECT_NEAR(law.velocity_m_s(2.0), 0.0, 1e-15);
  EXPECT_NEAR(law.velocity_m_s(2.75), -0.3, 1e-12);
  EXPECT_NEAR(law.displacement_m(5.0), -0.05, 1e-15);
  EXPECT_EQ(law.velocity_m_s(5.0), 0.0);
  EXPECT_EQ(law.velocity_m_s(0.5), 0.0);
}
