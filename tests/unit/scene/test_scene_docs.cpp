// SPDX-License-Identifier: MIT
// docs/scenes.md holds the key table generated from the schema, between two marker lines; this
// test fails when they differ. To regenerate the table: MPSFSI_UPDATE_DOCS=1 ./unit_scene
#include "scene/scene_parser.hpp"
#include "scene/scene_schema.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

using namespace mpsfsi;

namespace {
const std::string kDoc = std::string(MPSFSI_SOURCE_DIR) + "/docs/scenes.md";
constexpr const char* kBegin = "<!-- BEGIN KEY TABLE (generated from src/scene/scene_schema.cpp) -->\n";
constexpr const char* kEnd = "<!-- END KEY TABLE -->\n";
}  // namespace

TEST(SceneDocs, KeyTableInDocsMatchesTheSchema) {
  std::ifstream in(kDoc, std::ios::binary);
  ASSERT_TRUE(in) << kDoc;
  std::ostringstream buf;
  buf << in.rdbuf();
  std::string doc = buf.str();
  const auto b = doc.find(kBegin);
  const auto e = doc.find(kEnd);
  ASSERT_NE(b, std::string::npos) << "marker missing: " << kBegin;
  ASSERT_NE(e, std::string::npos) << "marker missing: " << kEnd;
  ASSERT_LT(b, e);
  const std::size_t start = b + std::string(kBegin).size();
  const std::string table = doc.substr(start, e - start);
  const std::string expected = scene_schema_markdown();
  if (table != expected && std::getenv("MPSFSI_UPDATE_DOCS")) {
    doc.replace(start, e - start, expected);
    std::ofstream(kDoc, std::ios::binary) << doc;
    GTEST_SKIP() << "rewrote the key table of " << kDoc;
  }
  EXPECT_EQ(table, expected) << "docs/scenes.md is out of date; run MPSFSI_UPDATE_DOCS=1 ./unit_scene";
}

// Every key appears in the table once.
TEST(SceneDocs, TableHasOneRowPerKey) {
  const SceneSchema s = make_scene_schema();
  const std::size_t keys = s.simulation.keys.size() + s.domain.keys.size() + s.time_step.keys.size() +
                           s.mps.keys.size() + s.fluid.keys.size() + s.material.keys.size() + s.body.keys.size() +
                           s.probe.keys.size() + s.output.keys.size() +
                           s.solid.keys.size() + s.constraint.keys.size() + s.load.keys.size() + s.tether.keys.size() +
                           s.coupling.keys.size() + s.contact.keys.size() + s.health.keys.size();
  const std::string table = scene_schema_markdown();
  std::size_t rows = 0;
  for (char c : table) rows += c == '\n';
  EXPECT_EQ(rows, keys + 2);  // header and separator lines
  EXPECT_NE(table.find("| `fluid.density_kg_m3` | number | kg/m^3 | `1000.0` | > 0 |"), std::string::npos);
  EXPECT_NE(table.find("| `simulation.particle_spacing_m` | number | m | required | > 0 |"), std::string::npos);
}

// The complete example of docs/scenes.md is a valid scene (the first ```toml block after its heading).
TEST(SceneDocs, CompleteExampleParses) {
  std::ifstream in(kDoc, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string doc = buf.str();
  const auto heading = doc.find("## A complete example");
  ASSERT_NE(heading, std::string::npos);
  const auto open = doc.find("```toml\n", heading);
  ASSERT_NE(open, std::string::npos);
  const auto start = open + 8;
  const auto close = doc.find("```", start);
  const Scene s = parse_scene_string(doc.substr(start, close - start), "docs/scenes.md example");
  EXPECT_EQ(s.name, "dam_break");
  EXPECT_EQ(s.bodies.size(), 2u);
}
