// SPDX-License-Identifier: MIT
// Restart and crash safety, with the real binary as a child process (issue 7, docs/reliability.md):
//  - N steps + restart + N steps equal 2N steps bit for bit (probes.csv and every VTK file
//    byte-identical, same thread count) for a fluid-only scene (with an impulse probe: its running
//    sum is checkpointed), the same with the weakly compressible model, a solid-only scene and a
//    coupled scene with {PPE <-> solid} sub-iterations; and summary.json of the restarted run equals
//    that of the uninterrupted one (issue 16 part 5: E(0), W_in(0), the initial momenta and solid
//    totals and every statistic continue from t = 0) except the keys listed in kRestartKeys;
//  - a checkpoint written before the baselines were carried still restarts, with a warning;
//  - SIGTERM: the run writes a checkpoint, summary.json says "interrupted", exit code 1, and the run
//    continues from that checkpoint to completion;
//  - kill -9 at an arbitrary moment: every file already written is complete (atomic writes) and the
//    run continues from its latest checkpoint.
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fcntl.h>
#include <map>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& args) {
  const std::string cmd = std::string(MPSFSI_BINARY_PATH) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("mpsfsi_restart_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<fs::path> checkpoints(const fs::path& out) {
  std::vector<fs::path> v;
  if (!fs::exists(out / "checkpoints")) return v;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

/// summary.json flattened to {"a.b.0": "token"}: every scalar under its path (numbers as written,
/// which is the shortest form that reads back to the same double, so equal text = equal bits).
class FlatJson {
 public:
  explicit FlatJson(const std::string& text) : s_(text) {
    value("");
    skip();
    if (pos_ != s_.size()) throw std::runtime_error("summary.json: trailing text");
  }
  std::map<std::string, std::string> items;

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  std::string string_token() {
    const std::size_t start = pos_++;
    while (pos_ < s_.size() && s_[pos_] != '"') pos_ += s_[pos_] == '\\' ? 2 : 1;
    ++pos_;
    return s_.substr(start, pos_ - start);
  }
  void value(const std::string& path) {
    skip();
    if (pos_ >= s_.size()) throw std::runtime_error("summary.json: unexpected end");
    const char c = s_[pos_];
    if (c == '{' || c == '[') {
      ++pos_;
      const char close = c == '{' ? '}' : ']';
      for (int k = 0;; ++k) {
        skip();
        if (s_[pos_] == close) {
          ++pos_;
          break;
        }
        if (s_[pos_] == ',') {
          ++pos_;
          skip();
        }
        std::string key = std::to_string(k);
        if (c == '{') {
          const std::string quoted = string_token();
          key = quoted.substr(1, quoted.size() - 2);
          skip();
          ++pos_;  // ':'
        }
        value(path.empty() ? key : path + "." + key);
      }
      if (items.count(path) == 0 && !path.empty()) items[path] = c == '{' ? "{}" : "[]";  // the container itself
      return;
    }
    if (c == '"') {
      items[path] = string_token();
      return;
    }
    const std::size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] != ',' && s_[pos_] != '}' && s_[pos_] != ']' &&
           !std::isspace(static_cast<unsigned char>(s_[pos_])))
      ++pos_;
    items[path] = s_.substr(start, pos_ - start);
  }
  const std::string& s_;
  std::size_t pos_ = 0;
};

/// The keys of summary.json that by nature differ between a restarted run and the uninterrupted
/// one: this process's wall time and its time profile, and the record of the restart itself.
const std::vector<std::string> kRestartKeys = {"wall_time_s", "profile_s", "restart"};

bool is_restart_key(const std::string& path) {
  return std::any_of(kRestartKeys.begin(), kRestartKeys.end(), [&](const std::string& k) {
    return path == k || path.compare(0, k.size() + 1, k + ".") == 0;
  });
}

/// summary.json of the restarted run B equals A's, key for key and number for number, but for
/// kRestartKeys; B says it was restarted with its baselines continued.
void expect_same_summary(const std::string& name, const fs::path& a, const fs::path& b) {
  const std::string ta = read_file(a / "summary.json"), tb = read_file(b / "summary.json");
  const FlatJson ja(ta), jb(tb);
  std::size_t compared = 0;
  for (const auto& [key, value] : ja.items) {
    if (is_restart_key(key)) continue;
    const auto it = jb.items.find(key);
    if (it == jb.items.end()) {
      ADD_FAILURE() << name << ": summary.json of the restarted run lacks " << key;
      continue;
    }
    EXPECT_EQ(value, it->second) << name << ": summary.json " << key << " differs after the restart";
    ++compared;
  }
  for (const auto& [key, value] : jb.items)
    if (!is_restart_key(key) && ja.items.count(key) == 0)
      ADD_FAILURE() << name << ": summary.json of the restarted run has " << key << " that the uninterrupted one lacks";
  EXPECT_GT(compared, 50u) << name;
  EXPECT_EQ(ja.items.count("restart.checkpoint"), 0u) << name;
  ASSERT_EQ(jb.items.count("restart.baselines"), 1u) << name << ": no restart record\n" << tb;
  EXPECT_EQ(jb.items.at("restart.baselines"), "\"continued from the checkpoint (since t = 0)\"") << name;
  EXPECT_EQ(jb.items.count("restart.warning"), 0u) << name;
}

/// Run A to the end with a checkpoint half way; B = A's outputs up to that checkpoint, restarted
/// from it. Every output file of B must equal A's byte for byte, and summary.json number for
/// number (but for kRestartKeys).
void expect_restart_is_bit_for_bit(const std::string& name, const std::string& scene, const std::string& sets) {
  const fs::path dir = fresh_dir(name);
  const std::string common = scene + " " + sets + " --set output.checkpoints_kept=10 --threads 1 --quiet";
  ASSERT_EQ(run("run " + common + " --out " + (dir / "A").string()), 0);
  const auto cks = checkpoints(dir / "A");
  ASSERT_GE(cks.size(), 2u) << "expected a checkpoint half way and one at the end";
  fs::copy(dir / "A", dir / "B", fs::copy_options::recursive);
  for (const auto& c : checkpoints(dir / "B"))
    if (c.filename() != cks.front().filename()) fs::remove(c);
  ASSERT_EQ(run("run " + common + " --out " + (dir / "B").string() + " --restart " +
                (dir / "B" / "checkpoints" / cks.front().filename()).string()),
            0);
  EXPECT_EQ(read_file(dir / "A" / "probes.csv"), read_file(dir / "B" / "probes.csv")) << name;
  int vtu = 0;
  for (const auto& e : fs::directory_iterator(dir / "A" / "vtk")) {
    EXPECT_EQ(read_file(e.path()), read_file(dir / "B" / "vtk" / e.path().filename())) << name << " " << e.path();
    ++vtu;
  }
  EXPECT_GE(vtu, 3);
  EXPECT_EQ(read_file(dir / "A" / "particles.pvd"), read_file(dir / "B" / "particles.pvd")) << name;
  expect_same_summary(name, dir / "A", dir / "B");
  fs::remove_all(dir);
}

const std::string kSource = MPSFSI_SOURCE_DIR;

}  // namespace

TEST(Restart, FluidRunIsBitForBitWithAnImpulseProbe) {
  // The dam break with an impulse probe on the tank (its running sum must be carried).
  const fs::path dir = fresh_dir("fluid_scene");
  std::string text = read_file(kSource + "/examples/dam_break/scene.toml");
  text += "\n[[probe]]\nname = \"tank_impulse\"\nquantity = \"impulse\"\nbody = \"tank\"\nposition_m = [0.1, 0.1]\n";
  std::ofstream(dir / "dam_break.toml") << text;
  expect_restart_is_bit_for_bit("fluid", (dir / "dam_break.toml").string(),
                                "--set simulation.end_time_s=0.1 --set output.checkpoint_interval_s=0.05 "
                                "--set output.interval_s=0.05");
  fs::remove_all(dir);
}

TEST(Restart, WeaklyCompressibleRunIsBitForBit) {
  // The dam break with the weakly compressible pressure model (fluid.pressure_model), coarse.
  expect_restart_is_bit_for_bit("weakly_compressible", kSource + "/examples/dam_break/scene.toml",
                                "--set fluid.pressure_model=weakly_compressible --set fluid.sound_speed_m_s=25 "
                                "--set simulation.particle_spacing_m=0.006 "
                                "--set simulation.end_time_s=0.04 --set output.checkpoint_interval_s=0.02 "
                                "--set output.interval_s=0.02");
}

TEST(Restart, SolidRunIsBitForBit) {
  expect_restart_is_bit_for_bit("solid", kSource + "/examples/oscillating_plate/scene.toml",
                                "--set simulation.particle_spacing_m=0.004 --set simulation.end_time_s=0.1 "
                                "--set output.checkpoint_interval_s=0.05 --set output.interval_s=0.05");
}

TEST(Restart, CoupledRunWithSubIterationsIsBitForBit) {
  expect_restart_is_bit_for_bit("coupled", kSource + "/examples/elastic_gate/scene.toml",
                                "--set simulation.particle_spacing_m=0.0025 --set simulation.end_time_s=0.04 "
                                "--set output.checkpoint_interval_s=0.02 --set output.interval_s=0.02");
}

// 3D: the coarse 3D dam break with each pressure model, and the coupled 3D plate floor (a heavy
// plate under still water, {PPE <-> solid} sub-iterations), restart bit for bit as in 2D.
TEST(Restart, ThreeDimensionalRunsAreBitForBit) {
  const std::string dam_break = kSource + "/examples/dam_break_3d/scene.toml";
  const std::string coarse = "--set simulation.particle_spacing_m=0.016 --set simulation.end_time_s=0.01 "
                             "--set output.checkpoint_interval_s=0.005 --set output.interval_s=0.005";
  expect_restart_is_bit_for_bit("fluid_3d", dam_break, coarse);
  expect_restart_is_bit_for_bit("weakly_compressible_3d", dam_break,
                                coarse + " --set fluid.pressure_model=weakly_compressible --set fluid.sound_speed_m_s=25");
  // Periodic across z: positions wrap at the faces, pairs through the nearest image.
  expect_restart_is_bit_for_bit("periodic_slab_3d", kSource + "/tests/validation/dam_break_periodic_slab.toml",
                                "--set simulation.end_time_s=0.01 --set output.checkpoint_interval_s=0.005 "
                                "--set output.interval_s=0.005");
  // A free rigid body in 3D (quaternion and angular momentum in the checkpoint).
  expect_restart_is_bit_for_bit("rigid_body_3d", kSource + "/tests/validation/floating_box_3d.toml",
                                "--set simulation.end_time_s=0.02 --set output.checkpoint_interval_s=0.01 "
                                "--set output.interval_s=0.01");
  expect_restart_is_bit_for_bit("coupled_3d", kSource + "/tests/stability/plate_floor_3d.toml",
                                "--set material.light.density_kg_m3=2700 --set simulation.particle_spacing_m=0.02 "
                                "--set probe.0.radius_m=0.02 --set simulation.end_time_s=0.02 "
                                "--set output.checkpoint_interval_s=0.01 --set output.interval_s=0.01 "
                                "--set output.vtk=true");
}

// A free rigid body (issue 19): its state (centre, velocity, angle, angular momentum) and mass
// properties are in the checkpoint; the floating box heaving through the checkpoint continues bit
// for bit, its rigid_body probe included.
TEST(Restart, FreeRigidBodyRunIsBitForBit) {
  expect_restart_is_bit_for_bit("rigid_body", kSource + "/examples/floating/floating_box.toml",
                                "--set simulation.end_time_s=0.04 --set output.checkpoint_interval_s=0.02 "
                                "--set output.interval_s=0.02");
}

// Contact (issue 19): a block sliding down a slope with friction; the tangential displacement of
// every touching pair and the contact's work are in the checkpoint, so the slide continues bit for bit.
TEST(Restart, ContactRunIsBitForBit) {
  expect_restart_is_bit_for_bit("contact", kSource + "/examples/contact/slope_dry.toml",
                                "--set simulation.end_time_s=0.06 --set output.checkpoint_interval_s=0.03 "
                                "--set output.interval_s=0.03");
}

// The light plate under still water (tests/stability/plate_floor.toml): steps are retried and the
// coupling's residual cap holds while the checkpoint is written (docs/coupling.md §9); both caps, the
// retry log and the capped-step count continue from it.
TEST(Restart, CoupledRunWithRetriesAndTheResidualCapIsBitForBit) {
  // That the cap holds and steps are retried in this window is asserted by
  // Cli.TheCouplingsResidualCapShrinksTheStepBeforeARejection on the same scene and window.
  expect_restart_is_bit_for_bit("coupled_retries", kSource + "/tests/stability/plate_floor.toml",
                                "--set simulation.end_time_s=0.01 --set output.checkpoint_interval_s=0.005 "
                                "--set output.interval_s=0.0025 --set output.vtk=true");
}

namespace {

herr_t collect_name(hid_t /*loc*/, const char* name, const H5A_info_t* /*info*/, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

/// Makes `file` a checkpoint as an older version wrote it: every attribute of /scalars and
/// /integers named "baseline." (the run's baselines, src/run/run_model.hpp) deleted. Returns how
/// many were deleted.
int strip_baselines(const fs::path& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return -1;
  int removed = 0;
  for (const char* group : {"scalars", "integers"}) {
    const hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
    std::vector<std::string> names;
    H5Aiterate2(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names);
    for (const auto& n : names)
      if (n.rfind("baseline.", 0) == 0 && H5Adelete(g, n.c_str()) >= 0) ++removed;
    H5Gclose(g);
  }
  H5Fclose(f);
  return removed;
}

}  // namespace

TEST(Restart, CheckpointWithoutBaselinesStillRestartsWithAWarning) {
  // A checkpoint written before the baselines were carried: the run continues bit for bit, and
  // summary.json (and the log) say that its budgets and statistics count from the restart.
  const fs::path dir = fresh_dir("old_checkpoint");
  const std::string common = kSource + "/examples/dam_break/scene.toml --set simulation.particle_spacing_m=0.006 "
                             "--set simulation.end_time_s=0.04 --set output.checkpoint_interval_s=0.02 "
                             "--set output.interval_s=0.02 --set output.checkpoints_kept=10 --threads 1 --quiet";
  ASSERT_EQ(run("run " + common + " --out " + (dir / "A").string()), 0);
  const auto cks = checkpoints(dir / "A");
  ASSERT_GE(cks.size(), 2u);
  fs::copy(dir / "A", dir / "B", fs::copy_options::recursive);
  for (const auto& c : checkpoints(dir / "B"))
    if (c.filename() != cks.front().filename()) fs::remove(c);
  const fs::path old = dir / "B" / "checkpoints" / cks.front().filename();
  EXPECT_GT(strip_baselines(old), 20);
  const auto r = mpsfsi::test::run_command(std::string(MPSFSI_BINARY_PATH) + " run " + common + " --out " +
                                           (dir / "B").string() + " --restart " + old.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + old.string() + ": the checkpoint holds no baselines"), std::string::npos)
      << r.output;
  EXPECT_EQ(read_file(dir / "A" / "probes.csv"), read_file(dir / "B" / "probes.csv"));  // the physics is unaffected
  const FlatJson a(read_file(dir / "A" / "summary.json")), b(read_file(dir / "B" / "summary.json"));
  EXPECT_EQ(b.items.at("status"), "\"completed\"");
  EXPECT_EQ(b.items.at("restart.baselines"), "\"restarted at the checkpoint\"");
  EXPECT_NE(b.items.at("restart.warning").find("older version"), std::string::npos);
  // As before the baselines were carried: the figures cover the steps since the restart.
  const long step = std::stol(cks.front().stem().string().substr(std::string("checkpoint_").size()));
  EXPECT_EQ(std::stol(b.items.at("time_step_s.samples")), std::stol(a.items.at("steps")) - step);
  EXPECT_EQ(b.items.at("steps"), a.items.at("steps"));
  EXPECT_NE(b.items.at("health.energy_initial_J"), a.items.at("health.energy_initial_J"));
  fs::remove_all(dir);
}

namespace {

/// Start `mpsfsi run ...` as a child; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = MPSFSI_BINARY_PATH;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", 1);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Wait until `out` holds at least `n` checkpoints (or time out).
bool wait_for_checkpoints(const fs::path& out, std::size_t n, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (checkpoints(out).size() >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// Continue the run in `out` from its latest complete checkpoint to t = 0.15 s: it must complete.
void expect_restart_completes(const fs::path& out) {
  std::vector<fs::path> cks;
  for (const auto& c : checkpoints(out))
    if (c.filename().string().front() != '.') cks.push_back(c);
  ASSERT_FALSE(cks.empty());
  const auto r = mpsfsi::test::run_command(
      std::string(MPSFSI_BINARY_PATH) + " run " + kSource + "/examples/dam_break/scene.toml --quiet --threads 1 --restart " +
      cks.back().string() + " --set output.checkpoint_interval_s=0.02 --set output.interval_s=0.02 "
      "--set output.checkpoints_kept=2 --set simulation.particle_spacing_m=0.006 --set simulation.end_time_s=0.15");
  EXPECT_EQ(r.code, 0) << "restart from " << cks.back() << ":\n" << r.output;
  EXPECT_NE(read_file(out / "summary.json").find("\"status\": \"completed\""), std::string::npos);
}

std::vector<std::string> long_dam_break(const fs::path& out) {
  return {"run", kSource + "/examples/dam_break/scene.toml", "--out", out.string(), "--quiet", "--threads", "1",
          "--set", "simulation.end_time_s=5.0", "--set", "simulation.particle_spacing_m=0.006", "--set",
          "output.checkpoint_interval_s=0.02", "--set",
          "output.interval_s=0.02", "--set", "output.checkpoints_kept=2"};
}

}  // namespace

TEST(Restart, SigtermWritesACheckpointAndTheRunContinues) {
  const fs::path dir = fresh_dir("sigterm");
  const fs::path out = dir / "run";
  const pid_t pid = spawn(long_dam_break(out));
  ASSERT_TRUE(wait_for_checkpoints(out, 1, 60));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  // Continue (to a nearer end time, to keep the test short) from the checkpoint the signal wrote.
  expect_restart_completes(out);
  fs::remove_all(dir);
}

TEST(Restart, KillNineLeavesCompleteFilesAndTheRunContinues) {
  const fs::path dir = fresh_dir("kill9");
  const fs::path out = dir / "run";
  const pid_t pid = spawn(long_dam_break(out));
  ASSERT_TRUE(wait_for_checkpoints(out, 2, 60));
  std::this_thread::sleep_for(std::chrono::milliseconds(137));  // somewhere inside a step or a write
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  // Every file is complete (a kill may leave a temporary ".NAME.tmpXXXXXX" beside it, never a torn
  // target: io/atomic_file.hpp): probes.csv ends with a whole row, the pvd is closed, every
  // VTK file it lists exists and is closed.
  const std::string csv = read_file(out / "probes.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_NE(read_file(out / "particles.pvd").find("</VTKFile>"), std::string::npos);
  for (const auto& e : fs::directory_iterator(out / "vtk")) {
    if (e.path().filename().string().front() == '.') continue;
    EXPECT_NE(read_file(e.path()).find("</VTKFile>"), std::string::npos) << e.path();
  }
  expect_restart_completes(out);
  fs::remove_all(dir);
}
