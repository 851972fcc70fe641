// SPDX-License-Identifier: MIT
// Output times k * interval and the end time are hit exactly, each reported once, and no step is
// clipped to a sliver much shorter than the stable step.
#include "run/output_schedule.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace mpsfsi;

TEST(OutputSchedule, HitsEveryOutputTimeExactlyWithoutSlivers) {
  OutputSchedule s(1.0, 0.3);
  const Real dt = 0.07;
  Real t = 0;
  std::vector<Real> outputs;
  Real shortest = dt;
  int steps = 0;
  while (!s.finished(t) && steps < 1000) {
    const Real h = s.clip(t, dt);
    shortest = std::min(shortest, h);
    EXPECT_LE(h, dt * (1 + 1e-12));
    t = s.advance(t, h);
    ++steps;
    if (s.due(t)) outputs.push_back(t);
  }
  ASSERT_EQ(outputs.size(), 4u);  // 0.3, 0.6, 0.9, 1.0
  EXPECT_DOUBLE_EQ(outputs[0], 0.3);
  EXPECT_DOUBLE_EQ(outputs[1], 0.6);
  EXPECT_DOUBLE_EQ(outputs[2], 0.9);
  EXPECT_DOUBLE_EQ(outputs[3], 1.0);
  EXPECT_DOUBLE_EQ(t, 1.0);
  EXPECT_GE(shortest, 0.5 * dt * 0.5);  // remainders are split, never a sliver
}

TEST(OutputSchedule, ZeroIntervalMeansEndOnlyOrEveryStep) {
  OutputSchedule end_only(1.0, 0.0);
  EXPECT_FALSE(end_only.due(0.5));
  EXPECT_TRUE(end_only.due(1.0));
  EXPECT_FALSE(end_only.due(1.0));  // reported once
  OutputSchedule every(1.0, 0.0, true);
  EXPECT_TRUE(every.due(0.1));
  EXPECT_TRUE(every.due(0.2));
}
