// SPDX-License-Identifier: MIT
// A 2D solid-only scene runs through the ordinary driver (no [fluid] table: no fluid code): the
// scene keys reach the model (constraint, load, cantilever mode), the displacement probe reads the
// material point, and summary.json carries the solid's momentum and energy budget.
#include "run/simulation.hpp"
#include "scene/scene_parser.hpp"
#include "solid/cantilever_mode.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mpsfsi {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The number after "key": in a JSON text (first occurrence after `from`).
double json_number(const std::string& json, const std::string& key, const std::string& from = "") {
  std::size_t start = from.empty() ? 0 : json.find("\"" + from + "\"");
  const std::size_t k = json.find("\"" + key + "\"", start);
  EXPECT_NE(k, std::string::npos) << key;
  return std::stod(json.substr(json.find(':', k) + 1));
}

// Last row of probes.csv as numbers.
std::vector<double> last_probe_row(const std::filesystem::path& dir) {
  std::ifstream in(dir / "probes.csv");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<double> v;
  std::stringstream s(last);
  std::string cell;
  while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
  return v;
}

constexpr const char* kBeam = R"(
[simulation]
name = "beam"
dimension = 2
particle_spacing_m = 0.01
end_time_s = 0.05
gravity_m_s2 = [0.0, 0.0]

[domain]
min_m = [-0.1, -0.2]
max_m = [0.3, 0.2]

[time_step]
max_dt_s = 0.005

[material.soft]
youngs_modulus_pa = 1.0e5
poisson_ratio = 0.3
density_kg_m3 = 1000.0

[[body]]
name = "beam"
kind = "solid"
shape = "box"
min_m = [-0.03, 0.0]
max_m = [0.2, 0.04]
material = "soft"

[[constraint]]
body = "beam"
type = "clamped"
min_m = [-0.03, 0.0]
max_m = [0.0, 0.04]

[[load]]
body = "beam"
min_m = [0.19, 0.0]
max_m = [0.2, 0.04]
force_n = [0.0, -0.5]

[[probe]]
name = "tip"
quantity = "displacement"
position_m = [0.195, 0.02]
radius_m = 0.015

[output]
vtk = false
)";

TEST(SolidScene, ClampedBeamUnderTipLoadBendsDown) {
  const auto dir = std::filesystem::temp_directory_path() / "mpsfsi_solid_scene_beam";
  std::filesystem::remove_all(dir);
  const Scene scene = parse_scene_string(kBeam, "beam.toml");
  RunOptions opt;
  opt.out_dir = dir;
  opt.progress = false;
  opt.threads = 1;
  run_scene(scene, opt);
  const auto row = last_probe_row(dir);
  ASSERT_EQ(row.size(), 3u);  // time, tip_x, tip_y
  EXPECT_NEAR(row[0], 0.05, 1e-12);
  // Starting at rest under a suddenly applied load, the tip moves down: after t it has gone at
  // most the free-fall distance of the loaded column, F t^2 / (2 m), and at least a fraction of it.
  const Real m_col = 1000.0 * 0.01 * 0.01 * 4;  // the 4 particles of the loaded column
  const Real free_fall = 0.5 / m_col * 0.05 * 0.05 / 2;
  EXPECT_LT(row[2], 0.0);
  EXPECT_GT(row[2], -free_fall);
  const std::string summary = read(dir / "summary.json");
  EXPECT_NE(summary.find("\"solid\""), std::string::npos);
  EXPECT_GT(json_number(summary, "substeps", "solid"), 0.0);
  EXPECT_GT(json_number(summary, "external_work_J", "solid"), 0.0);  // the load did work
  EXPECT_EQ(json_number(summary, "fluid", "particles"), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(SolidScene, FreeBodyKeepsItsMomentumAndCantileverModeSetsTheTipVelocity) {
  // No constraint, no load: the mode velocity of a free body is carried along unchanged in total.
  std::string text = kBeam;
  text = text.substr(0, text.find("[[constraint]]")) + R"(
[[probe]]
name = "tip"
quantity = "displacement"
position_m = [0.195, 0.02]

[output]
vtk = false
)";
  text.replace(text.find("material = \"soft\""), 17,
               "material = \"soft\"\ninitial_velocity = \"cantilever_mode1\"\nmode_clamp_x_m = 0.0\n"
               "mode_length_m = 0.2\nmode_tip_velocity_m_s = 0.01");
  const Scene scene = parse_scene_string(text, "free.toml");
  EXPECT_EQ(scene.bodies[0].initial_velocity, "cantilever_mode1");
  const auto dir = std::filesystem::temp_directory_path() / "mpsfsi_solid_scene_free";
  std::filesystem::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir;
  opt.progress = false;
  opt.threads = 1;
  run_scene(scene, opt);
  const std::string s = read(dir / "summary.json");
  // Initial momentum = sum m v_y of the mode (particles at x = (k + 1/2) l0 in [-0.03, 0.2)).
  Real py = 0;
  for (int k = -3; k < 20; ++k) py += 4 * 0.1 * cantilever_mode1_velocity((k + 0.5) * 0.01, 0.2, 0.01);
  const std::size_t at = s.find("\"linear_momentum_initial_kg_m_s\"", s.find("\"solid\""));
  const std::size_t f = s.find("\"linear_momentum_final_kg_m_s\"", at);
  auto second = [&](std::size_t pos) {
    const std::size_t comma = s.find(',', s.find('[', pos));
    return std::stod(s.substr(comma + 1));
  };
  EXPECT_NEAR(second(at), py, 1e-12);
  EXPECT_NEAR(second(f), py, 1e-12 * std::abs(py) + 1e-15);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mpsfsi
