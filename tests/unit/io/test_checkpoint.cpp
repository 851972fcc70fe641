// SPDX-License-Identifier: MIT
#include "io/checkpoint.hpp"

#include "unit/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <span>
#include <vector>

using namespace mpsfsi;
using mpsfsi::test::TempDir;

namespace {

/// The core fields plus one extra checkpoint field of every type, and one non-checkpoint field.
template <int Dim>
struct Registered {
  FieldHandle<Real> energy;
  FieldHandle<std::int32_t> contact;
  FieldHandle<Kind> previous_kind;
  FieldHandle<std::uint8_t> surface;
  FieldHandle<Vec<Dim>> displacement;
  FieldHandle<Mat<Dim>> deformation_gradient;
  FieldHandle<Real> scratch;

  explicit Registered(ParticleSystem<Dim>& ps) {
    auto& f = ps.fields();
    energy = f.template add<Real>({"energy", "J", true, true, "test Real"}, 0.0);
    contact = f.template add<std::int32_t>({"contact", "1", true, true, "test int32"}, 0);
    previous_kind = f.template add<Kind>({"previous_kind", "1", true, true, "test Kind"}, Kind::Dummy);
    surface = f.template add<std::uint8_t>({"surface", "1", true, true, "test uint8"}, 0);
    displacement = f.template add<Vec<Dim>>({"displacement", "m", true, true, "test Vec"}, Vec<Dim>::Zero());
    deformation_gradient =
        f.template add<Mat<Dim>>({"deformation_gradient", "1", true, true, "test Mat"}, Mat<Dim>::Identity());
    scratch = f.template add<Real>({"scratch", "1", true, false, "not checkpointed"}, 42.0);
  }
};

/// Particles of three kinds with every checkpoint field filled with random bit patterns, including
/// NaN payloads, signed zeros and subnormals (bit-exactness must hold for those too).
template <int Dim>
void fill(ParticleSystem<Dim>& ps, const Registered<Dim>& r, std::uint64_t seed) {
  std::vector<Vec<Dim>> pts(5, Vec<Dim>::Zero());
  ps.add_particles(Kind::Solid, pts, 2);
  ps.add_particles(Kind::Fluid, std::span<const Vec<Dim>>(pts.data(), 4), 0);
  ps.add_particles(Kind::Dummy, std::span<const Vec<Dim>>(pts.data(), 3), 1);
  ps.sort_by_kind();
  std::mt19937_64 rng(seed);
  auto& reg = ps.fields();
  for (std::size_t k = 0; k < reg.field_count(); ++k) {
    FieldBase& f = reg.base(k);
    if (f.info().name == "kind" || f.info().name == "scratch") continue;
    const std::size_t count = f.size() * static_cast<std::size_t>(f.components());
    if (f.scalar_type() == ScalarType::Float64) {
      auto* d = static_cast<std::uint64_t*>(f.raw());
      for (std::size_t i = 0; i < count; ++i) d[i] = rng();
      if (count >= 3) {
        d[0] = 0x7ff8dead0000beefULL;                  // quiet NaN with a payload
        d[1] = std::bit_cast<std::uint64_t>(-0.0);      // negative zero
        d[2] = std::bit_cast<std::uint64_t>(4.9e-324);  // subnormal
      }
    } else if (f.scalar_type() == ScalarType::Int32) {
      auto* d = static_cast<std::int32_t*>(f.raw());
      for (std::size_t i = 0; i < count; ++i) d[i] = static_cast<std::int32_t>(rng());
    } else if (f.info().name == "previous_kind") {
      auto* d = static_cast<Kind*>(f.raw());
      for (std::size_t i = 0; i < count; ++i) d[i] = static_cast<Kind>(rng() % kKindCount);
    } else {
      auto* d = static_cast<std::uint8_t*>(f.raw());
      for (std::size_t i = 0; i < count; ++i) d[i] = static_cast<std::uint8_t>(rng());
    }
  }
  for (Index i = 0; i < ps.size(); ++i) ps[r.scratch][i] = -1.0;
}

CheckpointState sample_state() {
  CheckpointState s;
  s.time_s = 0.123456789012345678;
  s.step = 9876543210LL;
  s.dt_s = 1.0 / 3.0e4;
  s.resolved_scene = "[scene]\nname = \"dam \xc3\xa9\"\n# long line: " + std::string(70000, 'x') + "\n";
  s.scalars = {{"next_output_time_s", 0.125}, {"energy0_J", -2.5e-7}};
  s.integers = {{"output_index", 17}, {"next_particle_id", 12}};
  return s;
}

template <int Dim>
void expect_bitwise_equal(const ParticleSystem<Dim>& a, const ParticleSystem<Dim>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.fields().field_count(); ++k) {
    const FieldBase& fa = a.fields().base(k);
    const FieldBase& fb = b.fields().base(k);
    ASSERT_EQ(fa.info().name, fb.info().name);
    if (!fa.info().checkpoint) continue;
    const std::size_t bytes = fa.size() * static_cast<std::size_t>(fa.components()) *
                              (fa.scalar_type() == ScalarType::Float64 ? 8 : fa.scalar_type() == ScalarType::Int32 ? 4 : 1);
    EXPECT_EQ(std::memcmp(fa.raw(), fb.raw(), bytes), 0) << "field " << fa.info().name << " differs";
  }
  for (int k = 0; k < kKindCount; ++k) {
    EXPECT_EQ(a.range(static_cast<Kind>(k)).begin, b.range(static_cast<Kind>(k)).begin);
    EXPECT_EQ(a.range(static_cast<Kind>(k)).end, b.range(static_cast<Kind>(k)).end);
  }
}

template <int Dim>
void round_trip() {
  TempDir dir;
  const auto path = dir.path() / "ck.h5";
  ParticleSystem<Dim> src;
  Registered<Dim> rs(src);
  fill(src, rs, 7 + Dim);
  const CheckpointState state = sample_state();
  write_checkpoint(path, src, state);

  // Target: same registrations, a different particle count beforehand.
  ParticleSystem<Dim> dst;
  Registered<Dim> rd(dst);
  std::vector<Vec<Dim>> one(1, Vec<Dim>::Ones());
  dst.add_particles(Kind::Wall, one, 9);
  const CheckpointState back = read_checkpoint(path, dst);

  expect_bitwise_equal(src, dst);
  ASSERT_TRUE(dst.ranges_valid());
  EXPECT_EQ(dst.count(Kind::Fluid), 4u);
  EXPECT_EQ(dst.count(Kind::Solid), 5u);
  EXPECT_EQ(dst.count(Kind::Dummy), 3u);
  for (Index i = 0; i < dst.size(); ++i) EXPECT_EQ(dst[rd.scratch][i], 42.0);  // not checkpointed: default

  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.time_s), std::bit_cast<std::uint64_t>(state.time_s));
  EXPECT_EQ(back.step, state.step);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.dt_s), std::bit_cast<std::uint64_t>(state.dt_s));
  EXPECT_EQ(back.resolved_scene, state.resolved_scene);
  EXPECT_EQ(back.scalars, state.scalars);
  EXPECT_EQ(back.integers, state.integers);

  // The header describes every checkpoint field with its unit, description and shape.
  const CheckpointInfo info = inspect_checkpoint(path);
  EXPECT_EQ(info.format_version, kCheckpointFormatVersion);
  EXPECT_EQ(info.dimension, Dim);
  EXPECT_EQ(info.particle_count, 12u);
  std::size_t expected_fields = 0;
  for (std::size_t k = 0; k < src.fields().field_count(); ++k) {
    const FieldBase& f = src.fields().base(k);
    if (!f.info().checkpoint) continue;
    ++expected_fields;
    const auto it = std::find_if(info.fields.begin(), info.fields.end(),
                                 [&](const CheckpointFieldInfo& c) { return c.name == f.info().name; });
    ASSERT_NE(it, info.fields.end()) << f.info().name;
    EXPECT_EQ(it->unit, f.info().unit);
    EXPECT_EQ(it->description, f.info().description);
    EXPECT_EQ(it->components, f.components());
    EXPECT_EQ(it->scalar, f.scalar_type());
  }
  EXPECT_EQ(info.fields.size(), expected_fields);  // "scratch" is not in the file
}

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

// Fact: every checkpoint field (Real, int32, Kind, uint8, Vec, Mat and the core fields) is restored
// bit-for-bit in 2D, with kind ranges and the run state.
TEST(Checkpoint, RoundTripIsBitwise2D) { round_trip<2>(); }

// Fact: the same in 3D.
TEST(Checkpoint, RoundTripIsBitwise3D) { round_trip<3>(); }

// Fact: a system with zero particles round-trips (empty datasets keep their component count).
TEST(Checkpoint, EmptySystemRoundTrips) {
  TempDir dir;
  ParticleSystem<2> src;
  write_checkpoint(dir.path() / "empty.h5", src, CheckpointState{});
  ParticleSystem<2> dst;
  std::vector<Vec<2>> one(1, Vec<2>::Zero());
  dst.add_particles(Kind::Fluid, one, 0);
  (void)read_checkpoint(dir.path() / "empty.h5", dst);
  EXPECT_EQ(dst.size(), 0u);
  EXPECT_EQ(inspect_checkpoint(dir.path() / "empty.h5").fields.size(), 7u);
}

// Fact: mismatches are reported with the file and the field named, and leave the target untouched.
TEST(Checkpoint, MismatchesAreClearErrors) {
  TempDir dir;
  const auto path = dir.path() / "ck2d.h5";
  ParticleSystem<2> src;
  src.fields().add<Vec<2>>({"displacement", "m", true, true, "u"}, Vec<2>::Zero());
  src.fields().add<Real>({"energy", "J", true, true, "e"}, 0.0);
  std::vector<Vec<2>> pts(3, Vec<2>::Zero());
  src.add_particles(Kind::Fluid, pts, 0);
  write_checkpoint(path, src, CheckpointState{});

  {  // wrong dimension
    ParticleSystem<3> dst;
    const std::string e = error_of([&] { (void)read_checkpoint(path, dst); });
    EXPECT_TRUE(contains(e, path.string()) && contains(e, "2-D")) << e;
  }
  {  // field missing in the file
    ParticleSystem<2> dst;
    dst.fields().add<Vec<2>>({"displacement", "m", true, true, "u"}, Vec<2>::Zero());
    dst.fields().add<Real>({"energy", "J", true, true, "e"}, 0.0);
    dst.fields().add<Real>({"plastic_strain", "1", true, true, "new"}, 0.0);
    std::vector<Vec<2>> one(1, Vec<2>::Zero());
    dst.add_particles(Kind::Wall, one, 0);
    const std::string e = error_of([&] { (void)read_checkpoint(path, dst); });
    EXPECT_TRUE(contains(e, path.string()) && contains(e, "plastic_strain")) << e;
    EXPECT_EQ(dst.size(), 1u);  // untouched
  }
  {  // scalar type differs
    ParticleSystem<2> dst;
    dst.fields().add<Vec<2>>({"displacement", "m", true, true, "u"}, Vec<2>::Zero());
    dst.fields().add<std::int32_t>({"energy", "J", true, true, "e"}, 0);
    const std::string e = error_of([&] { (void)read_checkpoint(path, dst); });
    EXPECT_TRUE(contains(e, "'energy'") && contains(e, "float64") && contains(e, "int32")) << e;
  }
  {  // component count differs (Vec<2> in the file, a 2x2 matrix here)
    ParticleSystem<2> dst;
    dst.fields().add<Mat<2>>({"displacement", "m", true, true, "u"}, Mat<2>::Zero());
    dst.fields().add<Real>({"energy", "J", true, true, "e"}, 0.0);
    const std::string e = error_of([&] { (void)read_checkpoint(path, dst); });
    EXPECT_TRUE(contains(e, "'displacement'") && contains(e, "components")) << e;
  }
  {  // not a checkpoint at all
    std::ofstream(dir.path() / "junk.h5") << "not hdf5";
    ParticleSystem<2> dst;
    const std::string e = error_of([&] { (void)read_checkpoint(dir.path() / "junk.h5", dst); });
    EXPECT_TRUE(contains(e, "junk.h5") && contains(e, "not an HDF5 file")) << e;
    const std::string m = error_of([&] { (void)read_checkpoint(dir.path() / "missing.h5", dst); });
    EXPECT_TRUE(contains(m, "missing.h5") && contains(m, "does not exist")) << m;
  }
}

// Fact: rotation names files by step (at least 6 digits), orders them numerically, and keeps
// exactly the `keep` newest; unrelated and temporary files are left alone.
TEST(Checkpoint, RotationKeepsNewestByStep) {
  TempDir dir;
  CheckpointRotation rot(dir.path(), 2);
  EXPECT_EQ(rot.path_for(42).filename(), "checkpoint_000042.h5");
  EXPECT_EQ(rot.path_for(1234567).filename(), "checkpoint_1234567.h5");
  EXPECT_FALSE(rot.latest().has_value());
  std::ofstream(rot.directory() / ".checkpoint_000001.h5.tmpABCDEF") << "stray";
  std::ofstream(rot.directory() / "notes.txt") << "keep me";

  ParticleSystem<2> ps;
  std::vector<Vec<2>> pts(2, Vec<2>::Zero());
  ps.add_particles(Kind::Fluid, pts, 0);
  CheckpointState s;
  for (const std::int64_t step : {5, 999999, 1000000, 20}) {
    s.step = step;
    (void)rot.write(ps, s);
  }
  const auto files = rot.existing();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "checkpoint_999999.h5");
  EXPECT_EQ(files[1].filename(), "checkpoint_1000000.h5");
  EXPECT_EQ(rot.latest()->filename(), "checkpoint_1000000.h5");
  EXPECT_TRUE(std::filesystem::exists(rot.directory() / "notes.txt"));
  EXPECT_TRUE(std::filesystem::exists(rot.directory() / ".checkpoint_000001.h5.tmpABCDEF"));
  EXPECT_EQ(inspect_checkpoint(files[1]).state.step, 1000000);
  EXPECT_THROW(CheckpointRotation(dir.path(), 0), std::invalid_argument);
  EXPECT_EQ(checkpoint_step_from_name("checkpoint_12a.h5"), std::nullopt);
}
