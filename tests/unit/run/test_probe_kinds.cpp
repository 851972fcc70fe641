// SPDX-License-Identifier: MIT
// The table of probe kinds (src/run/probe_kinds/probe_kind_table.cpp): its names are the schema's
// choices for probe.quantity, each kind declares what it needs, and the kinetic_energy kind (the
// worked example of adding a kind) gives M U^2 / 2 for a uniformly moving block.
#include "core/geometry.hpp"
#include "run/probes.hpp"
#include "scene/scene_schema.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <stdexcept>

using namespace mpsfsi;

TEST(ProbeKinds, TableHasExactlyTheSchemaChoices) {
  const SceneSchema schema = make_scene_schema();
  const auto* quantity = schema.probe.find("quantity");
  ASSERT_NE(quantity, nullptr);
  EXPECT_EQ(probe_kind_names(), quantity->choices);
}

TEST(ProbeKinds, EveryKindDeclaresWhatItNeeds) {
  Scene s;
  s.dimension = 2;
  s.particle_spacing_m = 0.01;
  BodySpec plate;
  plate.name = "plate";
  plate.kind = BodyKind::Solid;
  s.bodies = {plate};
  for (const std::string& q : probe_kind_names()) {
    ProbeSpec p{q, q, {0, 0, 0}, 0, 0, "plate"};
    p.direction = {1, 0, 0};
    s.probes.push_back(p);
  }
  const ProbeSampler<2> sampler(s);
  for (std::size_t k = 0; k < s.probes.size(); ++k) {
    const std::string& q = s.probes[k].quantity;
    const ProbeNeeds n = sampler.needs(k);
    EXPECT_EQ(n.solid_model, q == "displacement" || q == "deflection" || q == "strain" || q == "rigid_body") << q;
    EXPECT_EQ(n.strain_output, q == "strain") << q;
    EXPECT_EQ(n.accumulator, q == "impulse") << q;
  }
  EXPECT_TRUE(sampler.needs_strain());
}

TEST(ProbeKinds, AnUnknownKindIsRejected) {
  Scene s;
  s.dimension = 2;
  s.particle_spacing_m = 0.01;
  s.probes = {ProbeSpec{"T", "temperature", {0, 0, 0}, 0, 0, ""}};
  EXPECT_THROW(ProbeSampler<2>{s}, std::invalid_argument);
}

// A fluid block [0, L] moving uniformly at U: E = M |U|^2 / 2 with M = rho times its area (2D, per
// metre of span) or volume; wall particles, however fast, do not count.
namespace {

template <int Dim>
void expect_half_mass_times_speed_squared(const Vec<Dim>& L, const Vec<Dim>& U, const std::string& unit) {
  const Real l0 = 0.01, rho = 998.2;
  ParticleSystem<Dim> ps;
  ps.add_particles(Kind::Fluid, fill_box<Dim>(Vec<Dim>::Zero(), L, l0), 0);
  Vec<Dim> below = L;
  below[Dim - 1] = 0;
  ps.add_particles(Kind::Wall, fill_box<Dim>(Vec<Dim>::Constant(-l0), below, l0), 1);
  ps.sort_by_kind();
  auto u = ps[ps.velocity];
  for (Index i = 0; i < ps.size(); ++i) u[i] = ps[ps.kind][i] == Kind::Fluid ? U : Vec<Dim>::Constant(100);
  Scene s;
  s.dimension = Dim;
  s.particle_spacing_m = l0;
  s.fluid = FluidSpec{};
  s.fluid->density_kg_m3 = rho;
  s.probes = {ProbeSpec{"E", "kinetic_energy", {0.1, 0.1, 0.1}, 0, 0, ""}};
  const ProbeSampler<Dim> sampler(s, ps);
  ASSERT_EQ(sampler.columns().size(), 1u);
  EXPECT_EQ(sampler.columns()[0].unit, unit);
  const auto v = sampler.sample(ps, 0.0);
  ASSERT_EQ(v.size(), 1u);
  const Real expected = 0.5 * rho * L.prod() * U.squaredNorm();
  EXPECT_NEAR(v[0], expected, 1e-12 * expected);
}

}  // namespace

TEST(ProbeKinds, KineticEnergyOfAUniformlyMovingBlockIsHalfMassTimesSpeedSquared) {
  expect_half_mass_times_speed_squared<2>(Vec<2>(0.3, 0.2), Vec<2>(3.0, -4.0), "J/m");
  expect_half_mass_times_speed_squared<3>(Vec<3>(0.3, 0.1, 0.2), Vec<3>(1.0, 2.0, -2.0), "J");
}

// A sampler not bound to the particle system would read 0 from invalid handles: it refuses.
TEST(ProbeKinds, SamplingBeforeBindIsAnError) {
  Scene s;
  s.dimension = 2;
  s.particle_spacing_m = 0.01;
  s.probes = {ProbeSpec{"u", "velocity", {0, 0, 0}, 0, 0, ""}};
  ParticleSystem<2> ps;
  ProbeSampler<2> sampler(s);
  EXPECT_THROW((void)sampler.sample(ps, 0.0), std::logic_error);
  sampler.bind(ps);
  EXPECT_NO_THROW((void)sampler.sample(ps, 0.0));
}

// water_height, a wave gauge: over a block of water of depth h (top row of centres at h - l0/2) it
// reads h, not the droplet above it, beside the block 0; the height axis follows gravity (y in 2D,
// z in 3D, y in a 3D scene with gravity along -y).
namespace {

/// A lattice block [0, L] of water (l0 = 0.01 m) with a droplet 2 l0 above its top (a gap of 2.5 l0
/// between centres: spray, not water), and a scene with gravity g for the probes.
template <int Dim>
std::pair<ParticleSystem<Dim>, Scene> block_with_droplet(const Vec<Dim>& L, const Point& g, int up) {
  const Real l0 = 0.01;
  ParticleSystem<Dim> ps;
  ps.add_particles(Kind::Fluid, fill_box<Dim>(Vec<Dim>::Zero(), L, l0), 0);
  Vec<Dim> drop = 0.5 * L;
  drop[up] = L[up] + 2 * l0;
  ps.add_particles(Kind::Fluid, std::vector<Vec<Dim>>{drop}, 0);
  ps.sort_by_kind();
  Scene s;
  s.dimension = Dim;
  s.particle_spacing_m = l0;
  s.gravity_m_s2 = g;
  s.fluid = FluidSpec{};
  return {std::move(ps), s};
}

template <int Dim>
void expect_gauge_reads_depth(const Vec<Dim>& L, const Point& g, int up) {
  auto [ps, s] = block_with_droplet<Dim>(L, g, up);
  Point over{}, beside{};
  for (int a = 0; a < Dim; ++a) over[static_cast<std::size_t>(a)] = a == up ? 0.0 : 0.5 * L[a];
  beside = over;
  beside[0] = L[0] + 0.1;
  s.probes = {ProbeSpec{"H", "water_height", over, 0.02, 0, ""}, ProbeSpec{"dry", "water_height", beside, 0.02, 0, ""}};
  const ProbeSampler<Dim> sampler(s, ps);
  EXPECT_EQ(sampler.columns()[0].unit, "m");
  const auto v = sampler.sample(ps, 0.0);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0], L[up], 1e-12);
  EXPECT_EQ(v[1], 0.0);
}

}  // namespace

TEST(ProbeKinds, WaterHeightGaugeReadsTheDepthAndZeroWhereDry) {
  expect_gauge_reads_depth<2>(Vec<2>(0.3, 0.17), {0, -9.81, 0}, 1);
  expect_gauge_reads_depth<3>(Vec<3>(0.3, 0.1, 0.23), {0, 0, -9.81}, 2);
  expect_gauge_reads_depth<3>(Vec<3>(0.3, 0.19, 0.05), {0, -9.81, 0}, 1);
}

// wave_gauge: the volume gauge reads the depth N l0 of a lattice block exactly wherever it sits
// between the particle columns (the Hann windows' constant overlap-add), ignores the droplet above a
// gap, reads 0 beside the block, and does not change when the top particle over it moves up within
// the column (the volume stays; the top-particle gauge would move with it).
namespace {

template <int Dim>
void expect_wave_gauge_reads_depth(const Vec<Dim>& L, const Point& g, int up) {
  const Real l0 = 0.01;
  auto [ps, s] = block_with_droplet<Dim>(L, g, up);
  Point beside{};
  for (int a = 0; a < Dim; ++a) beside[static_cast<std::size_t>(a)] = a == up ? 0.0 : 0.5 * L[a];
  beside[0] = L[0] + 0.1;
  for (const Real offset : {0.0, 0.13, 0.5, 0.77}) {  // the gauge between the columns, in l0
    Point over{};
    for (int a = 0; a < Dim; ++a) over[static_cast<std::size_t>(a)] = a == up ? 0.0 : 0.5 * L[a] + offset * l0;
    s.probes = {ProbeSpec{"H", "wave_gauge", over, 0.03, 0, ""}, ProbeSpec{"dry", "wave_gauge", beside, 0.03, 0, ""}};
    const ProbeSampler<Dim> sampler(s, ps);
    EXPECT_EQ(sampler.columns()[0].unit, "m");
    const auto v = sampler.sample(ps, 0.0);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_NEAR(v[0], L[up], 1e-12) << "offset " << offset;
    EXPECT_EQ(v[1], 0.0);
  }
}

}  // namespace

TEST(ProbeKinds, WaveGaugeReadsTheDepthExactlyAnywhereOnTheLattice) {
  expect_wave_gauge_reads_depth<2>(Vec<2>(0.3, 0.17), {0, -9.81, 0}, 1);
  expect_wave_gauge_reads_depth<3>(Vec<3>(0.3, 0.1, 0.23), {0, 0, -9.81}, 2);
}

TEST(ProbeKinds, WaveGaugeMovesContinuouslyWithTheTopParticle) {
  const Real l0 = 0.01;
  Scene s;
  s.dimension = 2;
  s.particle_spacing_m = l0;
  s.gravity_m_s2 = {0, -9.81, 0};
  s.fluid = FluidSpec{};
  s.probes = {ProbeSpec{"H", "wave_gauge", {0.155, 0, 0}, 0.02, 0, ""}};  // window half-width 2 l0
  Real previous = 0;
  for (int k = 0; k <= 10; ++k) {
    // A 0.1 m deep block whose top particle over the gauge column x = 0.155 m is lifted by k/10 l0:
    // the volume does not change, so neither does the reading (a top-particle gauge jumps by l0/2).
    ParticleSystem<2> ps;
    auto x = fill_box<2>(Vec<2>::Zero(), Vec<2>(0.3, 0.1), l0);
    for (auto& p : x)
      if (std::abs(p.x() - 0.155) < 1e-9 && std::abs(p.y() - 0.095) < 1e-9) p.y() += 0.1 * k * l0;
    ps.add_particles(Kind::Fluid, x, 0);
    ps.sort_by_kind();
    const ProbeSampler<2> sampler(s, ps);
    const Real h = sampler.sample(ps, 0.0)[0];
    EXPECT_NEAR(h, 0.1, 1e-12) << k;
    if (k > 0) {
      EXPECT_NEAR(h, previous, 1e-12);
    }
    previous = h;
  }
}

// rigid_body: a block of solid particles moved rigidly (rotated by R about its centre, translated,
// with the velocity field V + omega x r) reads back its centre, orientation, V and omega exactly,
// and the torque of an external force couple.
namespace {

template <int Dim>
void expect_rigid_motion_read_back(const Mat<Dim>& R, const Vec<3>& rotation_vector, const Vec<Dim>& shift,
                                   const Vec<Dim>& V, const Vec<3>& omega) {
  const Real l0 = 0.01;
  ParticleSystem<Dim> ps;
  Vec<Dim> hi = Vec<Dim>::Constant(0.04);
  hi[0] = 0.08;
  ps.add_particles(Kind::Solid, fill_box<Dim>(Vec<Dim>::Zero(), hi, l0), 0);
  ps.sort_by_kind();
  auto X = ps.fields().template add<Vec<Dim>>({"solid_reference_position", "m", false, true, "X"}, Vec<Dim>::Zero());
  auto fe = ps.fields().template add<Vec<Dim>>({"solid_external_force", "N", false, true, "f"}, Vec<Dim>::Zero());
  const Vec<Dim> c0 = 0.5 * hi;
  auto x = ps[ps.position];
  auto v = ps[ps.velocity];
  for (Index i = 0; i < ps.size(); ++i) {
    ps[X][i] = x[i];
    x[i] = c0 + shift + R * (x[i] - c0);
    Vec<3> r3 = Vec<3>::Zero();
    r3.template head<Dim>() = x[i] - c0 - shift;
    v[i] = V + omega.cross(r3).template head<Dim>();
  }
  ps[fe][0] = Vec<Dim>::Unit(1);  // a couple: +y at particle 0, -y at the last one
  ps[fe][ps.size() - 1] = -Vec<Dim>::Unit(1);
  Vec<3> ra = Vec<3>::Zero(), rb = Vec<3>::Zero();
  ra.template head<Dim>() = x[0] - c0 - shift;
  rb.template head<Dim>() = x[ps.size() - 1] - c0 - shift;
  const Vec<3> torque = ra.cross(Vec<3>::Unit(1)) - rb.cross(Vec<3>::Unit(1));
  BodySpec b;
  b.name = "box";
  b.kind = BodyKind::Solid;
  Scene s;
  s.dimension = Dim;
  s.particle_spacing_m = l0;
  s.bodies = {b};
  s.probes = {ProbeSpec{"box", "rigid_body", {0, 0, 0}, 0, 0, "box"}};
  const ProbeSampler<Dim> sampler(s, ps);
  const auto out = sampler.sample(ps, 0.0);
  const std::size_t na = Dim == 2 ? 1 : 3;
  ASSERT_EQ(out.size(), sampler.columns().size());
  ASSERT_EQ(out.size(), 2 * Dim + 3 * na);
  std::size_t k = 0;
  for (int d = 0; d < Dim; ++d) EXPECT_NEAR(out[k++], c0[d] + shift[d], 1e-14) << "centre " << d;
  if constexpr (Dim == 2) {
    EXPECT_NEAR(out[k++], rotation_vector.z(), 1e-13) << "angle";
  } else {
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(out[k++], rotation_vector[d], 1e-12) << "rotation " << d;
  }
  for (int d = 0; d < Dim; ++d) EXPECT_NEAR(out[k++], V[d], 1e-13) << "velocity " << d;
  if constexpr (Dim == 2) {
    EXPECT_NEAR(out[k++], omega.z(), 1e-12) << "omega";
    EXPECT_NEAR(out[k++], torque.z(), 1e-14) << "torque";
  } else {
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(out[k++], omega[d], 1e-12) << "omega " << d;
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(out[k++], torque[d], 1e-14) << "torque " << d;
  }
}

}  // namespace

TEST(ProbeKinds, RigidBodyReadsBackTheRigidMotionOfItsParticles) {
  const Real a = 0.7;
  Mat<2> R2;
  R2 << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  expect_rigid_motion_read_back<2>(R2, Vec<3>(0, 0, a), Vec<2>(0.3, -0.1), Vec<2>(1.0, -2.0), Vec<3>(0, 0, 3.0));
  const Vec<3> rv = 0.9 * Vec<3>(1, -2, 2).normalized();
  const Mat<3> R3 = Eigen::AngleAxis<Real>(rv.norm(), rv.normalized()).toRotationMatrix();
  expect_rigid_motion_read_back<3>(R3, rv, Vec<3>(0.1, 0.2, -0.3), Vec<3>(0.5, -1.0, 2.0), Vec<3>(1.0, -2.0, 0.5));
}
