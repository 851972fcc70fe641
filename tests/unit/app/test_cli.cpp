// SPDX-License-Identifier: MIT
// The mpsfsi command line, run as a real child process: exit codes, messages, output files.
#include "core/particles.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk_writer.hpp"
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Result = mpsfsi::test::CommandResult;

Result run_cli(const std::string& args) { return mpsfsi::test::run_command(std::string(MPSFSI_BINARY_PATH) + " " + args); }

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("mpsfsi_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// `mpsfsi run` of examples/dam_break/scene.toml, one thread, quiet, into `out`, with `sets` (the
/// --set options, as on the command line) appended.
Result run_dam_break(const fs::path& out, const std::string& sets) {
  return run_cli("run " + std::string(MPSFSI_SOURCE_DIR) + "/examples/dam_break/scene.toml --quiet --threads 1 --out " +
                 out.string() + " " + sets);
}

const char* kTinyScene = R"(
[simulation]
name = "tiny"
dimension = 2
particle_spacing_m = 0.01
end_time_s = 0.01
gravity_m_s2 = [0.0, -9.81]

[domain]
min_m = [-0.05, -0.05]
max_m = [0.15, 0.2]

[time_step]
max_dt_s = 1e-3

[[body]]
name = "tank"
kind = "wall"
shape = "tank"
min_m = [0.0, 0.0]
max_m = [0.1, 0.1]

[[probe]]
name = "p_bottom"
quantity = "pressure"
position_m = [0.05, 0.0]

[output]
interval_s = 0.005
)";

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Cli, VersionAndHelpExitZero) {
  const Result v = run_cli("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("mpsfsi "), std::string::npos);
  const Result h = run_cli("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.output.find("run"), std::string::npos);
  EXPECT_NE(h.output.find("check"), std::string::npos);
}

TEST(Cli, UnknownOptionIsBadInput) {
  EXPECT_EQ(run_cli("run --no-such-flag x.toml").code, 2);
  EXPECT_EQ(run_cli("").code, 2);
}

TEST(Cli, CheckAcceptsTheExamples) {
  for (const char* ex : {"dam_break", "hydrostatic_tank", "wedge/aluminium", "wedge/rigid", "elastic_gate"}) {
    const std::string file = std::string(ex).find('/') != std::string::npos ? std::string(ex) + ".toml" : std::string(ex) + "/scene.toml";
    const Result c = run_cli(std::string("check ") + MPSFSI_SOURCE_DIR + "/examples/" + file);
    EXPECT_EQ(c.code, 0) << c.output;
  }
  for (const char* ex : {"dam_break", "hydrostatic_tank"}) {
    const Result r = run_cli(std::string("check ") + MPSFSI_SOURCE_DIR + "/examples/" + ex + "/scene.toml");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("fluid"), std::string::npos) << r.output;
  }
}

// Bad input: exit code 2, the message names the file and the key, and nothing is written.
TEST(Cli, BadSceneExitsTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  const fs::path scene = dir / "bad.toml";
  std::string text = kTinyScene;
  text.replace(text.find("particle_spacing_m = 0.01"), 25, "particle_spacing_m = -0.01");
  std::ofstream(scene) << text;
  const fs::path out = dir / "out";
  const Result r = run_cli("run " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.toml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particle_spacing_m"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  const Result missing = run_cli("check " + (dir / "absent.toml").string());
  EXPECT_EQ(missing.code, 2) << missing.output;
  const Result bad_set = run_cli("run " + scene.string() + " --set simulation.no_such_key=1 --out " + out.string());
  EXPECT_EQ(bad_set.code, 2) << bad_set.output;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

// A run writes the documented files, and --set reaches the scene.
TEST(Cli, RunWritesEveryOutputFile) {
  const fs::path dir = fresh_dir("run");
  const fs::path scene = dir / "tiny.toml";
  std::ofstream(scene) << kTinyScene;
  const fs::path out = dir / "out";
  const Result r = run_cli("run " + scene.string() + " --quiet --threads 1 --out " + out.string() +
                           " --set simulation.end_time_s=0.02");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "particles_000000.vtu"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "particles_000004.vtu"));  // t = 0, 0.005, ..., 0.02
  EXPECT_TRUE(fs::exists(out / "probes.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::is_empty(out / "checkpoints"));
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"physical_time_s\": 0.02"), std::string::npos) << summary;
  const std::string probes = read_file(out / "probes.csv");
  EXPECT_EQ(probes.rfind("# units: s,Pa\ntime_s,p_bottom\n", 0), 0u) << probes;
  fs::remove_all(dir);
}

// A solid probe whose material point misses the body would read 0 for the whole run: bad input.
TEST(Cli, SolidProbeOffTheBodyIsBadInput) {
  const fs::path dir = fresh_dir("offbody");
  const fs::path scene = dir / "plate.toml";
  std::ofstream(scene) << R"(
[simulation]
name = "plate"
dimension = 2
particle_spacing_m = 0.01
end_time_s = 0.001
gravity_m_s2 = [0.0, 0.0]
[domain]
min_m = [-0.1, -0.1]
max_m = [0.3, 0.1]
[[body]]
name = "plate"
kind = "solid"
shape = "box"
min_m = [0.0, 0.0]
max_m = [0.2, 0.02]
material = "aluminium"
[[probe]]
name = "w"
quantity = "deflection"
position_m = [0.1, 0.08]
direction = [0.0, 1.0]
)";
  const fs::path out = dir / "out";
  const Result r = run_cli("run " + scene.string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("plate.toml:18:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("probe 'w'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // `check` builds the models too, so it finds the same error.
  const Result c = run_cli("check " + scene.string());
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("probe 'w'"), std::string::npos) << c.output;
  fs::remove_all(dir);
}

// A run that blows up stops with exit code 3, a message naming time, step, particle and limit, and
// leaves the failing state for inspection (summary.json status "numerical_failure", a VTK frame).
// A blow-up stops the run with exit code 3 and a message naming the check and its limit, and leaves
// the last good state (the step before the failure) for inspection: failure_last_good.h5, a
// checkpoint whose values are finite and inside the domain, also the last frame of the VTK series;
// the failing state in failure_state.vtu; summary.json names both.
template <int Dim = 2>
static void expect_blow_up_diagnosis(const std::string& name, const std::string& args, const std::string& what,
                                     const std::string& limit, bool vtk) {
  SCOPED_TRACE(name);
  const fs::path dir = fresh_dir(name);
  const fs::path out = dir / "out";
  const Result r = run_cli("run " + args + " --quiet --threads 1 --out " + out.string());
  EXPECT_EQ(r.code, 3) << r.output;
  for (const std::string& word : {std::string("t = "), std::string("step"), std::string("particle"),
                                  std::string("limit"), what, limit})
    EXPECT_NE(r.output.find(word), std::string::npos) << word << " in: " << r.output;
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"numerical_failure\""), std::string::npos);
  EXPECT_NE(summary.find("\"checkpoint\": \"failure_last_good.h5\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"vtk\": \"failure_state.vtu\""), std::string::npos) << summary;
  EXPECT_TRUE(fs::exists(out / "failure_state.vtu"));
  // The step of the failure: "..., step N: " in the message.
  const auto at = r.output.find(", step ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const long failed_step = std::stol(r.output.substr(at + 7));
  const fs::path good = out / "failure_last_good.h5";
  ASSERT_TRUE(fs::exists(good));
  const mpsfsi::CheckpointInfo info = mpsfsi::inspect_checkpoint(good);
  EXPECT_EQ(info.state.step, failed_step - 1) << "the last good state is one step before the failure";
  if (failed_step > 1) {  // at step 1 the last good state is the start (no step taken yet)
    EXPECT_GT(info.state.dt_s, 0);
  }
  mpsfsi::ParticleSystem<Dim> ps;
  (void)mpsfsi::read_checkpoint<Dim>(good, ps);
  ASSERT_GT(ps.size(), 0);
  const auto x = ps[ps.position];
  const auto u = ps[ps.velocity];
  const auto p = ps[ps.pressure];
  for (mpsfsi::Index i = 0; i < ps.size(); ++i)
    ASSERT_TRUE(x[i].allFinite() && u[i].allFinite() && std::isfinite(p[i])) << "particle " << i;
  if (vtk) {
    const auto entries = mpsfsi::read_pvd_entries(out / "particles.pvd");
    ASSERT_FALSE(entries.empty());
    EXPECT_EQ(entries.back().time_s, info.state.time_s) << "the series ends with the last good state";
  }
  fs::remove_all(dir);
}

TEST(Cli, NumericalFailureExitsThreeWithADiagnosis) {
  const std::string dam_break = std::string(MPSFSI_SOURCE_DIR) + "/examples/dam_break/scene.toml";
  // Dam break under 10^6 g: the column slams into the floor and particles pile onto each other
  // (n*/n0 = 3.08 at step 12 against the limit 3) ...
  // Each check's own diagnosis, so without step rejection and retry (time_step.max_retries = 0): with
  // it the smaller steps carry the column past the pile-up and the energy check stops it later
  // (the retry path: ARejectedStepIsRetried..., AStepThatCannotBeSaved... below).
  const std::string no_retry = " --set time_step.max_retries=0";
  expect_blow_up_diagnosis("pileup", dam_break + " \"--set=simulation.gravity_m_s2=[0.0,-1.0e7]\"" + no_retry,
                           "piled onto each other", "health.max_number_density_ratio", true);
  // ... and without that check they go through the floor and leave the domain.
  expect_blow_up_diagnosis("domain", dam_break + " \"--set=simulation.gravity_m_s2=[0.0,-1.0e7]\" "
                           "--set health.max_number_density_ratio=1e9" + no_retry,
                           "particle left the domain", "domain (", true);
  // Elastic plate with a hourglass stiffness (alpha = 5) that the solid step does not allow for:
  // the sub-steps are unstable and the energy grows 60-fold within 13 steps, long before a
  // particle inverts (measured: E(t) / E(0) <= 1.00001 with the example's alpha = 0.1).
  expect_blow_up_diagnosis("energy", std::string(MPSFSI_SOURCE_DIR) + "/examples/oscillating_plate/scene.toml "
                           "--set solid.hourglass_coefficient=5 --set solid.time_step_safety=1.0 "
                           "--set time_step.max_dt_s=1e-4 --set output.vtk=false" + no_retry,
                           "energy growth", "health.max_energy_ratio", false);
}

// The same diagnosis in 3D: the 3D dam break (examples/dam_break_3d, coarse) under 10^6 g along -z.
TEST(Cli, ThreeDimensionalNumericalFailureExitsThreeWithADiagnosis) {
  const std::string dam_break = std::string(MPSFSI_SOURCE_DIR) + "/examples/dam_break_3d/scene.toml "
                                "--set simulation.particle_spacing_m=0.016 --set time_step.max_retries=0";
  expect_blow_up_diagnosis<3>("pileup_3d", dam_break + " \"--set=simulation.gravity_m_s2=[0.0,0.0,-1.0e7]\"",
                              "piled onto each other", "health.max_number_density_ratio", true);
}

// A 3D scene runs end to end with every output: the coarse 3D dam break with an STL cube (in mm)
// standing on the tank floor as a wall body and a sphere of water dropped beside it.
TEST(Cli, ThreeDimensionalRunWithAnStlBodyWritesEveryOutputFile) {
  const fs::path dir = fresh_dir("run_3d");
  std::string text = read_file(fs::path(MPSFSI_SOURCE_DIR) / "examples/dam_break_3d/scene.toml");
  text += "\n[[body]]\nname = \"block\"\nkind = \"wall\"\nshape = \"stl\"\nfile = \"" + std::string(MPSFSI_SOURCE_DIR) +
          "/tests/unit/scene/stl/cube_100mm.stl\"\nunits = \"mm\"\ntranslate_m = [0.4, 0.01, 0.0]\nwall_layers = 2\n"
          "\n[[body]]\nname = \"drop\"\nkind = \"fluid\"\nshape = \"sphere\"\ncenter_m = [0.25, 0.04, 0.3]\nradius_m = 0.035\n";
  // The cube is 0.1 m wide: the tank, the column and the domain are widened to 0.12 m for it.
  auto widen = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  widen("max_m = [0.584, 0.08, 0.6]", "max_m = [0.584, 0.12, 0.6]");
  widen("max_m = [0.146, 0.08, 0.292]", "max_m = [0.146, 0.12, 0.292]");
  widen("max_m = [0.654, 0.15, 1.0]", "max_m = [0.654, 0.19, 1.0]");
  std::ofstream(dir / "scene.toml") << text;
  const fs::path out = dir / "out";
  const Result r = run_cli("run " + (dir / "scene.toml").string() + " --quiet --threads 1 --out " + out.string() +
                           " --set simulation.particle_spacing_m=0.02 --set simulation.end_time_s=0.04 "
                           "--set output.interval_s=0.02");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "particles_000002.vtu"));  // t = 0, 0.02, 0.04
  EXPECT_FALSE(fs::is_empty(out / "checkpoints"));
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"dimension\": 3"), std::string::npos) << summary;
  // The cube (body 2): 5^3 particles at l0 = 0.02 m, its 2 outer layers walls, 1 dummy inside.
  fs::path last;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) last = std::max(last, e.path());
  mpsfsi::ParticleSystem<3> ps;
  (void)mpsfsi::read_checkpoint<3>(last, ps);
  const auto body = ps[ps.body];
  int walls = 0, dummies = 0, drop = 0;
  for (mpsfsi::Index i = 0; i < ps.size(); ++i) {
    if (body[i] == 2) (ps.range(mpsfsi::Kind::Wall).contains(i) ? walls : dummies) += 1;
    if (body[i] == 3) ++drop;
  }
  EXPECT_EQ(walls, 124);
  EXPECT_EQ(dummies, 1);
  EXPECT_NEAR(drop * 8e-6, 4.0 / 3 * 3.14159265 * std::pow(0.035, 3), 0.35 * 4.0 / 3 * 3.14159265 * std::pow(0.035, 3));
  const std::string probes = read_file(out / "probes.csv");
  EXPECT_EQ(probes.rfind("# units: s,Pa,Pa,m\ntime_s,p_right_wall,p_left_wall,front_x\n", 0), 0u) << probes;
  // `mpsfsi check` reads the same scene.
  const Result c = run_cli("check " + (dir / "scene.toml").string() + " --set simulation.particle_spacing_m=0.02");
  EXPECT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("valid 3D scene"), std::string::npos) << c.output;
  fs::remove_all(dir);
}

// Periodic boundaries: the dam break as a 3D slab periodic across it (tests/validation/
// dam_break_periodic_slab.toml, 18 x 36 x 8 fluid particles) stays the same in every z-layer, to
// round-off, over its first 40 steps: every pair term, the PPE and the neighbour search see the
// same neighbourhood in each layer, across the periodic faces as inside. (Later the splash's
// chaos amplifies the round-off: 1.6e-4 m spread by t = 0.27 s.)
TEST(Cli, APeriodicSlabStaysTheSameInEveryLayer) {
  const fs::path dir = fresh_dir("periodic_slab");
  const fs::path out = dir / "out";
  const Result r = run_cli("run " + std::string(MPSFSI_SOURCE_DIR) + "/tests/validation/dam_break_periodic_slab.toml "
                           "--quiet --threads 1 --out " + out.string() + " --set simulation.end_time_s=0.02 "
                           "--set output.vtk=false");
  ASSERT_EQ(r.code, 0) << r.output;
  fs::path last;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) last = std::max(last, e.path());
  mpsfsi::ParticleSystem<3> ps;
  const auto state = mpsfsi::read_checkpoint<3>(last, ps);
  EXPECT_NEAR(state.time_s, 0.02, 1e-12);
  const auto x = ps[ps.position];
  const auto p = ps[ps.pressure];
  const auto id = ps[ps.id];
  const mpsfsi::Range fluid = ps.range(mpsfsi::Kind::Fluid);
  ASSERT_EQ(fluid.size(), 18u * 36u * 8u);
  // Fluid particle ids follow the fill (after the tank's): x fastest, then y, then z (layer).
  std::int32_t first = id[fluid.begin];
  for (mpsfsi::Index i = fluid.begin; i < fluid.end; ++i) first = std::min(first, id[i]);
  std::vector<mpsfsi::Index> by_id(fluid.size());
  for (mpsfsi::Index i = fluid.begin; i < fluid.end; ++i) {
    const auto k = static_cast<std::size_t>(id[i] - first);
    ASSERT_LT(k, by_id.size());
    by_id[k] = i;
  }
  double spread_xy = 0, spread_p = 0, p_max = 0, moved = 0;
  for (std::size_t c = 0; c < 18u * 36u; ++c) {
    const mpsfsi::Index a = by_id[c];
    for (std::size_t layer = 1; layer < 8; ++layer) {
      const mpsfsi::Index b = by_id[c + layer * 18u * 36u];
      spread_xy = std::max({spread_xy, std::abs(x[b][0] - x[a][0]), std::abs(x[b][1] - x[a][1])});
      spread_p = std::max(spread_p, std::abs(p[b] - p[a]));
    }
    p_max = std::max(p_max, p[a]);
    moved = std::max(moved, std::abs(x[a][1] - (std::floor(x[a][1] / 0.008) + 0.5) * 0.008));
  }
  EXPECT_GT(p_max, 500.0);  // hydrostatic at the floor: rho g (0.292 m) = 2.9 kPa, falling
  EXPECT_GT(moved, 1e-5);   // the column has moved (the test is not of a frozen state)
  EXPECT_LT(spread_xy, 1e-9) << "x, y differ between the layers of one column";
  EXPECT_LT(spread_p, 1e-6 * p_max) << "p differs between the layers of one column";
  fs::remove_all(dir);
}

// A step set by hand that is too long for the flow or the material stops the run with exit code 3
// and the same diagnosis files: the fluid Courant check (dam break at a fixed 5 ms, 25x its adaptive
// step at rest: the falling column soon moves more than l0 per step) and the solid sub-step check
// before the step (nu = 0.4999 with the sub-step of nu = 0.3975 pinned: c_p 28x larger, ratio 5.6).
TEST(Cli, TimeStepChecksStopAFixedStepThatIsTooLong) {
  const std::string dam_break = std::string(MPSFSI_SOURCE_DIR) + "/examples/dam_break/scene.toml";
  expect_blow_up_diagnosis("courant", dam_break + " --set time_step.fixed_dt_s=5e-3 --set simulation.end_time_s=0.5",
                           "faster than the time step allows", "health.max_courant_number", true);
  expect_blow_up_diagnosis("solid_planned", std::string(MPSFSI_SOURCE_DIR) + "/examples/oscillating_plate/scene.toml "
                           "--set material.gray_plate.poisson_ratio=0.4999 --set solid.fixed_substep_dt_s=6.1e-6 "
                           "--set output.vtk=false",
                           "solid sub-step above its stability limit (planned)", "health.max_solid_step_ratio", false);
}

// time_step.fixed_dt_s: every step is the given one (the end time is a multiple of it).
TEST(Cli, FixedTimeStepIsTakenAsGiven) {
  const fs::path dir = fresh_dir("fixeddt");
  const fs::path out = dir / "out";
  const Result r = run_dam_break(out, "--set simulation.end_time_s=0.002 --set output.vtk=false "
                                      "--set time_step.fixed_dt_s=1e-4");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"steps\": 20,"), std::string::npos) << summary;
  const auto at = summary.find("\"time_step_s\"");
  ASSERT_NE(at, std::string::npos) << summary;
  EXPECT_NEAR(std::stod(summary.substr(summary.find("\"min\": ", at) + 7)), 1e-4, 1e-12);
  EXPECT_NEAR(std::stod(summary.substr(summary.find("\"max\": ", at) + 7)), 1e-4, 1e-12);
  fs::remove_all(dir);
}

// time_step.reference_speed_m_s: dt <= C l0 / U even where the particles are still slow (at rest at
// t = 0 of a dam break), the spray-root limit of the wedge scenes.
TEST(Cli, ReferenceSpeedCapsTheTimeStep) {
  const fs::path dir = fresh_dir("refspeed");
  const fs::path out = dir / "out";
  const Result r = run_dam_break(out, "--set simulation.end_time_s=0.002 --set output.vtk=false "
                                      "--set time_step.reference_speed_m_s=50");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string summary = read_file(out / "summary.json");
  const auto at = summary.find("\"time_step_s\"");
  ASSERT_NE(at, std::string::npos) << summary;
  const auto max_at = summary.find("\"max\": ", at);
  const double dt_max = std::stod(summary.substr(max_at + 7));
  const double l0 = 0.004, C = 0.2, U = 50;  // the scene's l0 and default Courant number
  EXPECT_LE(dt_max, C * l0 / U * (1 + 1e-9));
  EXPECT_GT(dt_max, 0.5 * C * l0 / U);  // the cap, not something far smaller, sets the step
  fs::remove_all(dir);
}

// ---- step rejection and retry (docs/reliability.md) ------------------------------------------------

namespace {

/// The number after `"key": ` at or after `from` in a pretty-printed summary.json.
double json_number_after(const std::string& text, const std::string& key, std::size_t from = 0) {
  const auto at = text.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + key.size() + 4));
}

/// (step, dt_tried_s) of every rejected try in the `time_step_retries` log that starts at `sec`.
std::vector<std::pair<long, double>> logged_tries(const std::string& s, std::size_t sec) {
  const auto log_end = s.find("\"health\"", sec);
  std::vector<std::pair<long, double>> tries;
  for (std::size_t pos = s.find("\"log\"", sec); (pos = s.find("\"step\": ", pos)) < log_end; pos += 8)
    tries.emplace_back(std::stol(s.substr(pos + 8)), json_number_after(s, "dt_tried_s", pos));
  return tries;
}

}  // namespace

// The coupling's residual cap (docs/coupling.md §9) on the light plate under still water
// (tests/stability/plate_floor.toml, 0.01 s: 35 steps, 6 of them capped, 10 retries): with the default target, steps that end unconverged
// above it cap the next step (summary.json coupling.residual_capped_steps > 0) and steps are still
// retried in this window; with the target 0 (off) no step is capped; a target at or above
// coupling.rejection_residual is bad input (exit 2), since the cap would act only after a rejection.
TEST(Cli, TheCouplingsResidualCapShrinksTheStepBeforeARejection) {
  const fs::path dir = fresh_dir("residual_cap");
  const std::string scene = std::string(MPSFSI_SOURCE_DIR) + "/tests/stability/plate_floor.toml";
  const std::string common = " --quiet --threads 1 --set simulation.end_time_s=0.01 --set output.vtk=false";
  const Result on = run_cli("run " + scene + common + " --out " + (dir / "on").string());
  ASSERT_EQ(on.code, 0) << on.output;
  const std::string s = read_file(dir / "on" / "summary.json");
  const auto coupling = s.find("\"coupling\": {");
  ASSERT_NE(coupling, std::string::npos) << s;
  EXPECT_GT(json_number_after(s, "step_residual_target", coupling), 0);
  EXPECT_GT(json_number_after(s, "residual_capped_steps", coupling), 0);
  EXPECT_GT(json_number_after(s, "retries", s.find("\"time_step_retries\"")), 0);
  const Result off = run_cli("run " + scene + common + " --set coupling.step_residual_target=0 --out " +
                             (dir / "off").string());
  ASSERT_EQ(off.code, 0) << off.output;
  const std::string t = read_file(dir / "off" / "summary.json");
  EXPECT_EQ(json_number_after(t, "residual_capped_steps", t.find("\"coupling\": {")), 0);
  const Result bad = run_cli("check " + scene + " --set coupling.step_residual_target=1.5");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("coupling.step_residual_target"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

// A step that fails a health check is redone from the last good state with half the step, and the
// run finishes: the dam break (l0 = 8 mm, the step cap raised to 5 ms so that the flow's speed sets
// the step from about 0.01 s on) with the Courant check set below the adaptive step's own Courant
// number (0.15 against C = 0.2): the full step fails the check and the halved one passes (measured:
// 97 retries in 367 steps to 0.2 s, the largest accepted dt |u| / l0 0.1495). Every retry is logged, and every accepted step
// obeys the limit.
TEST(Cli, ARejectedStepIsRetriedWithASmallerStepAndLogged) {
  const fs::path dir = fresh_dir("retry");
  const fs::path out = dir / "out";
  const Result r = run_dam_break(out, "--set simulation.end_time_s=0.2 --set output.vtk=false "
                                      "--set simulation.particle_spacing_m=0.008 --set health.max_courant_number=0.15 "
                                      "--set time_step.max_dt_s=5e-3 \"--set=domain.min_m=[-0.03,-0.03]\" "
                                      "\"--set=domain.max_m=[0.62,1.5]\"");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string s = read_file(out / "summary.json");
  EXPECT_NE(s.find("\"status\": \"completed\""), std::string::npos);
  const auto sec = s.find("\"time_step_retries\"");
  ASSERT_NE(sec, std::string::npos) << s;
  const double retries = json_number_after(s, "retries", sec);
  EXPECT_GE(retries, 1) << s.substr(sec, 2000);
  EXPECT_GE(json_number_after(s, "steps_retried", sec), 1);
  // The first logged retry: the step, its dt, why (the Courant check), the halved dt.
  const auto entry = s.find("\"dt_tried_s\"", sec);
  ASSERT_NE(entry, std::string::npos);
  const double tried = json_number_after(s, "dt_tried_s", sec), next = json_number_after(s, "dt_retried_s", sec);
  EXPECT_NEAR(next, 0.5 * tried, 1e-12 * tried);
  EXPECT_NE(s.find("\"cause\": \"health_check\"", sec), std::string::npos);
  EXPECT_NE(s.find("health.max_courant_number", sec), std::string::npos);
  // Only accepted steps count in the statistics: every one is within the limit.
  const auto courant = s.find("\"courant_number\"");
  ASSERT_NE(courant, std::string::npos);
  EXPECT_LE(json_number_after(s, "max", courant), 0.15);
  EXPECT_GT(json_number_after(s, "max", courant), 0.05);  // the check was close: the limit, not rest, set the step
  fs::remove_all(dir);
}

// A particle that leaves the domain again, the same one, on the shorter try is leaving (a splash over
// the domain's edge), not failing for its step size: the run stops at once with that diagnosis after
// one retry of the failing step, instead of halving dt max_retries times (a shorter try can only delay the
// exit). The dam-break column thrown upwards at 3 m/s under a domain
// whose top (0.45 m) lies below the column's rise (0.292 + 0.46 m).
TEST(Cli, AParticleLeavingTheDomainIsNotRetriedTowardsAZeroStep) {
  const fs::path dir = fresh_dir("retry_domain");
  const fs::path out = dir / "out";
  const Result r = run_dam_break(out, "\"--set=body.1.velocity_m_s=[0.0,3.0]\" \"--set=domain.max_m=[0.604,0.45]\" "
                                      "--set output.vtk=false");
  ASSERT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("particle left the domain"), std::string::npos) << r.output;
  const std::string s = read_file(out / "summary.json");
  const auto sec = s.find("\"time_step_retries\"");
  ASSERT_NE(sec, std::string::npos) << s;
  EXPECT_EQ(json_number_after(s, "max_retries", sec), 4);
  const auto at = r.output.find(", step ");
  ASSERT_NE(at, std::string::npos);
  const long failed_step = std::stol(r.output.substr(at + 7));
  const auto tries = logged_tries(s, sec);
  const auto tries_of_failed_step =
      std::count_if(tries.begin(), tries.end(), [&](const auto& t) { return t.first == failed_step; });
  EXPECT_EQ(tries_of_failed_step, 1) << "one retry, then the same particle leaves again: " << s.substr(sec, 3000);
  fs::remove_all(dir);
}

// A step that no smaller step can save (the plate with a hourglass stiffness its sub-step does not
// allow for: the energy grows whatever the outer step; retries delay it by a few steps at most) is
// tried time_step.max_retries more times, each logged with half the step before, and then the run
// stops with exit code 3 and the failure record (last good state one step before the failing one).
TEST(Cli, AStepThatCannotBeSavedExitsThreeAfterMaxRetries) {
  const fs::path dir = fresh_dir("retry_fail");
  const fs::path out = dir / "out";
  const Result r = run_cli("run " + std::string(MPSFSI_SOURCE_DIR) + "/examples/oscillating_plate/scene.toml --quiet "
                           "--threads 1 --out " + out.string() + " --set solid.hourglass_coefficient=5 "
                           "--set solid.time_step_safety=1.0 --set time_step.max_dt_s=1e-4 --set output.vtk=false "
                           "--set time_step.max_retries=3");
  ASSERT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("energy growth"), std::string::npos) << r.output;
  const std::string s = read_file(out / "summary.json");
  EXPECT_NE(s.find("\"status\": \"numerical_failure\""), std::string::npos);
  EXPECT_NE(s.find("\"checkpoint\": \"failure_last_good.h5\""), std::string::npos);
  const auto sec = s.find("\"time_step_retries\"");
  ASSERT_NE(sec, std::string::npos) << s;
  EXPECT_EQ(json_number_after(s, "max_retries", sec), 3);
  const double retries = json_number_after(s, "retries", sec);
  ASSERT_GE(retries, 3);
  // Every logged try (step, dt); the last three are the failing step, each with half the dt before.
  const auto at = r.output.find(", step ");
  ASSERT_NE(at, std::string::npos);
  const long failed_step = std::stol(r.output.substr(at + 7));
  const auto tries = logged_tries(s, sec);
  ASSERT_EQ(static_cast<double>(tries.size()), retries);
  for (std::size_t k = tries.size() - 3; k < tries.size(); ++k) {
    EXPECT_EQ(tries[k].first, failed_step);
    if (k > tries.size() - 3) {
      EXPECT_NEAR(tries[k].second, 0.5 * tries[k - 1].second, 1e-12 * tries[k - 1].second);
    }
  }
  const mpsfsi::CheckpointInfo info = mpsfsi::inspect_checkpoint(out / "failure_last_good.h5");
  EXPECT_EQ(info.state.step, failed_step - 1);
  fs::remove_all(dir);
}
