// SPDX-License-Identifier: MIT
#include "core/particles.hpp"

#include <gtest/gtest.h>

using namespace mpsfsi;

TEST(ParticleSystem, SortByKindMakesContiguousRangesAndPermutesEveryField) {
  ParticleSystem<2> ps;
  auto tag = ps.fields().add<Real>({"tag", "1", true, true, "test field"}, 0.0);
  std::vector<Vec<2>> wall{{0, 0}, {1, 0}};
  std::vector<Vec<2>> fluid{{0, 1}, {1, 1}, {2, 1}};
  ps.add_particles(Kind::Wall, wall, 1);
  ps.add_particles(Kind::Fluid, fluid, 0);
  for (Index i = 0; i < ps.size(); ++i) ps[tag][i] = ps[ps.position][i].x() + 10 * ps[ps.position][i].y();
  EXPECT_FALSE(ps.ranges_valid());
  ps.sort_by_kind();
  ASSERT_TRUE(ps.ranges_valid());
  EXPECT_EQ(ps.range(Kind::Fluid).begin, 0u);
  EXPECT_EQ(ps.range(Kind::Fluid).end, 3u);
  EXPECT_EQ(ps.range(Kind::Wall).begin, 3u);
  EXPECT_EQ(ps.range(Kind::Wall).end, 5u);
  EXPECT_EQ(ps.count(Kind::Solid), 0u);
  // Every field moved with its particle: tag still equals x + 10 y, ids follow too.
  for (Index i = 0; i < ps.size(); ++i) {
    EXPECT_DOUBLE_EQ(ps[tag][i], ps[ps.position][i].x() + 10 * ps[ps.position][i].y());
  }
  EXPECT_EQ(ps[ps.id][0], 2);
  EXPECT_EQ(ps[ps.body][4], 1);
}

TEST(ParticleSystem, MortonKeySortKeepsKindsContiguous) {
  ParticleSystem<3> ps;
  std::vector<Vec<3>> pts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) pts.push_back(Vec<3>(3 - i, j, 0.5));
  ps.add_particles(Kind::Fluid, pts, 0);
  std::vector<std::uint64_t> keys;
  for (Index i = 0; i < ps.size(); ++i) keys.push_back(morton_key<3>(ps[ps.position][i], Vec<3>::Zero(), 1.0));
  ps.sort_by_kind(keys);
  ASSERT_TRUE(ps.ranges_valid());
  // Z-order: the first particle is the one in cell (0,0,0).
  EXPECT_DOUBLE_EQ(ps[ps.position][0].x(), 0.0);
  EXPECT_DOUBLE_EQ(ps[ps.position][0].y(), 0.0);
}

TEST(FieldRegistry, RejectsDuplicateNamesAndWrongTypes) {
  FieldRegistry reg;
  reg.add<Real>({"a", "1", true, true, ""});
  EXPECT_THROW(reg.add<Real>({"a", "1", true, true, ""}), std::logic_error);
  EXPECT_THROW((void)reg.handle<std::int32_t>("a"), std::logic_error);
  EXPECT_THROW((void)reg.handle<Real>("b"), std::out_of_range);
}
