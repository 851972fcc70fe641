// SPDX-License-Identifier: MIT
// build_particles: the perturbation_l0 key of fluid and solid bodies (stability suite, case 5).
#include "core/particles.hpp"
#include "run/build_particles.hpp"
#include "scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mpsfsi {
namespace {

constexpr const char* kScene = R"(
[simulation]
name = "perturbed"
dimension = 2
particle_spacing_m = 0.01
end_time_s = 0.1
gravity_m_s2 = [0.0, -9.81]
[domain]
min_m = [-0.1, -0.1]
max_m = [0.3, 0.3]
[fluid]
[[body]]
name = "water"
kind = "fluid"
shape = "box"
min_m = [0.0, 0.0]
max_m = [0.2, 0.1]
)";

// Every coordinate moves by at most a l0, the mean shift is small against a l0 (independent,
// centred), the shifts are not all alike, and the same scene gives the same particles.
TEST(BuildParticles, PerturbationMovesEachCoordinateByAtMostItsAmplitudeReproducibly) {
  const Scene flat = parse_scene_string(kScene, "p.toml");
  const Scene jittered = parse_scene_string(kScene, "p.toml", {"body.0.perturbation_l0=0.3"});
  ParticleSystem<2> a, b, c;
  build_particles<2>(flat, a);
  build_particles<2>(jittered, b);
  build_particles<2>(jittered, c);
  ASSERT_EQ(a.size(), b.size());
  const auto xa = a[a.position], xb = b[b.position], xc = c[c.position];
  const auto ida = a[a.id], idb = b[b.id];
  Real max_shift = 0, mean_x = 0, mean_y = 0;
  for (Index i = 0; i < a.size(); ++i) {
    // match by id (the Morton order can differ)
    const Index j = static_cast<Index>(std::find(idb.begin(), idb.end(), ida[i]) - idb.begin());
    ASSERT_LT(j, b.size());
    const Vec<2> d = xb[j] - xa[i];
    max_shift = std::max({max_shift, std::abs(d[0]), std::abs(d[1])});
    mean_x += d[0] / static_cast<Real>(a.size());
    mean_y += d[1] / static_cast<Real>(a.size());
  }
  EXPECT_LE(max_shift, 0.3 * 0.01 + 1e-15);
  EXPECT_GT(max_shift, 0.25 * 0.01);  // 200 particles: the largest of 400 uniform shifts is near a
  // 4 standard deviations of the mean of N uniform shifts in [-a, a]: 4 a / sqrt(3 N)
  const Real mean_bound = 4 * 0.003 / std::sqrt(3.0 * static_cast<Real>(a.size()));
  EXPECT_LT(std::abs(mean_x), mean_bound);
  EXPECT_LT(std::abs(mean_y), mean_bound);
  for (Index i = 0; i < b.size(); ++i) EXPECT_EQ(xb[i], xc[i]);
}

}  // namespace
}  // namespace mpsfsi

namespace mpsfsi {
namespace {

// A 3D scene with the cube of tests/unit/scene/stl/cube_100mm.stl as a wall (units = "mm", moved
// by translate_m), a sphere of fluid and a z-axis cylinder of solid; the file label puts the scene
// in tests/unit/scene/, so the STL path resolves relative to it.
std::string shapes_scene(const std::string& stl_body) {
  return R"(
[simulation]
name = "shapes"
dimension = 3
particle_spacing_m = 0.01
end_time_s = 0.1
gravity_m_s2 = [0.0, 0.0, -9.81]
[domain]
min_m = [-0.5, -0.5, -0.5]
max_m = [0.5, 0.5, 0.5]
[fluid]
[[body]]
name = "ball"
kind = "fluid"
shape = "sphere"
center_m = [0.2, 0.2, 0.2]
radius_m = 0.1
[[body]]
name = "rod"
kind = "solid"
material = "aluminium"
shape = "cylinder"
center_m = [-0.2, -0.2, 0.0]
radius_m = 0.05
axis = "z"
length_m = 0.3
[[body]]
name = "block"
kind = "wall"
shape = "stl"
)" + stl_body;
}

const std::string kSceneLabel = std::string(MPSFSI_SOURCE_DIR) + "/tests/unit/scene/shapes.toml";

// The STL cube fills as the box it is: 10^3 particles, 2 wall layers (10^3 - 6^3) over 6^3 dummies.
TEST(BuildParticles, StlCubeCylinderAndSphereFillTheirVolumes) {
  const Scene scene = parse_scene_string(
      shapes_scene("file = \"stl/cube_100mm.stl\"\nunits = \"mm\"\ntranslate_m = [-0.3, 0.1, -0.4]\nwall_layers = 2\n"),
      kSceneLabel);
  ASSERT_EQ(scene.bodies[2].shape.triangles_m.size(), 12u);
  EXPECT_NEAR(scene.bodies[2].shape.max_m[0], -0.2, 1e-12);
  ParticleSystem<3> ps;
  build_particles<3>(scene, ps);
  EXPECT_EQ(ps.range(Kind::Wall).size(), 1000u - 216u);
  EXPECT_EQ(ps.range(Kind::Dummy).size(), 216u);
  const Real l3 = 1e-6;
  const Real ball = 4.0 / 3 * std::numbers::pi * 1e-3, rod = std::numbers::pi * 0.05 * 0.05 * 0.3;
  EXPECT_NEAR(ps.range(Kind::Fluid).size() * l3, ball, 0.05 * ball);
  EXPECT_NEAR(ps.range(Kind::Solid).size() * l3, rod, 0.08 * rod);
}

// A surface read in the wrong units that fills nothing says so (exit 2 in the app): a 0.1 m cube
// written in metres, read as millimetres, is 0.1 mm across.
TEST(BuildParticles, AnStlThatFillsNothingAsksAboutItsUnits) {
  const Scene scene = parse_scene_string(shapes_scene("file = \"stl/cube_0.1m.stl\"\nunits = \"mm\"\n"), kSceneLabel);
  ParticleSystem<3> ps;
  try {
    build_particles<3>(scene, ps);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contains no particle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("are the STL's units right?"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mpsfsi

namespace mpsfsi {
namespace {

// fill_around: the water fills its box except the lattice points a solid body takes (a half-immersed
// cylinder): together they tile the lattice, no fluid particle within l0/2 of a solid one; without
// fill_around the overlap is a scene error.
TEST(BuildParticles, FluidFillsAroundASolidBody) {
  const std::string scene = std::string(kScene) + R"(
fill_around = true
[[body]]
name = "cylinder"
kind = "solid"
shape = "cylinder"
center_m = [0.1, 0.1]
radius_m = 0.05
material = "aluminium"
motion = "fixed"
)";
  const Scene s = parse_scene_string(scene, "f.toml");
  ParticleSystem<2> ps;
  build_particles<2>(s, ps);
  const Index fluid = ps.count(Kind::Fluid), solid = ps.count(Kind::Solid);
  ASSERT_GT(solid, 0u);
  const auto x = ps[ps.position];
  Index solid_in_box = 0;
  Real closest = 1;
  for (Index i = ps.range(Kind::Solid).begin; i < ps.range(Kind::Solid).end; ++i) {
    if (x[i].y() < 0.1) ++solid_in_box;  // the box is [0, 0.2] x [0, 0.1]: the lower half of the cylinder
    for (Index j = ps.range(Kind::Fluid).begin; j < ps.range(Kind::Fluid).end; ++j)
      closest = std::min(closest, (x[i] - x[j]).norm());
  }
  EXPECT_EQ(fluid + solid_in_box, 200u);  // 20 x 10 lattice points
  EXPECT_GE(closest, 0.01 * (1 - 1e-9));  // the nearest water is a lattice spacing away
  std::string without = scene;
  without.replace(without.find("fill_around = true"), 18, "");
  EXPECT_THROW(parse_scene_string(without, "f.toml"), SceneError);
}

}  // namespace
}  // namespace mpsfsi

#include "run/model_setup.hpp"

namespace mpsfsi {
namespace {

// rigid_mass_kg / rigid_inertia_kg_m2: a hollow body modelled as a solid block (seed 003's
// container). The body has the given mass, its inertia scaled by the mass ratio (or the given one);
// on a spring it oscillates at sqrt(k / M_given); its energy (kinetic, gravity, spring) is the
// body's: constant to the integrator's O(h^2).
TEST(BuildParticles, RigidBodyTakesTheGivenMassAndInertia) {
  const std::string scene = R"(
[simulation]
name = "given_mass"
dimension = 2
particle_spacing_m = 0.01
end_time_s = 0.1
gravity_m_s2 = [0.0, -9.81]
[domain]
min_m = [-0.5, -0.5]
max_m = [0.5, 0.5]
[material.block]
youngs_modulus_pa = 1.0e9
poisson_ratio = 0.3
density_kg_m3 = 1000.0
[[body]]
name = "box"
kind = "solid"
shape = "box"
min_m = [0.0, 0.0]
max_m = [0.1, 0.05]
material = "block"
motion = "rigid"
rigid_mass_kg = 0.5
spring_axis = [0.0, 1.0]
spring_stiffness_n_m = 2000.0
)";
  for (const bool inertia_given : {false, true}) {
    const Scene s = parse_scene_string(scene, "g.toml", inertia_given ? std::vector<std::string>{"body.0.rigid_inertia_kg_m2=[0.01, 0.0]"} : std::vector<std::string>{});
    ParticleSystem<2> ps;
    build_particles<2>(s, ps);
    auto solid = make_solid<2>(s, ps);
    const auto& mp = solid->rigid_bodies().at(0).mass_properties();
    EXPECT_NEAR(mp.mass_kg, 0.5, 1e-15);
    const Real particles_mass = 1000.0 * 0.1 * 0.05;  // 5 kg/m
    const Real I_particles = particles_mass * (0.1 * 0.1 + 0.05 * 0.05) / 12;
    EXPECT_NEAR(mp.inertia_kg_m2, inertia_given ? 0.01 : I_particles * 0.5 / particles_mass, 1e-15);
    // on the spring, under gravity: it oscillates about the sag M g / k at sqrt(k / M)
    const Real w = std::sqrt(2000.0 / 0.5), h = 0.02 / w;
    const Real E0 = solid->totals().mechanical_energy_j();
    const Real y0 = solid->rigid_bodies()[0].state().centre_m.y();
    Real lowest = 0;
    int first_turn = -1;
    Real prev_v = 0;
    for (int k = 0; k < static_cast<int>(1.2 * std::numbers::pi / w / h); ++k) {
      solid->advance_substeps(1, h);
      const Real v = solid->rigid_bodies()[0].state().velocity_m_s.y();
      lowest = std::min(lowest, solid->rigid_bodies()[0].state().centre_m.y() - y0);
      if (first_turn < 0 && prev_v < 0 && v >= 0) first_turn = k;
      prev_v = v;
    }
    EXPECT_NEAR(lowest, -2 * 0.5 * 9.81 / 2000.0, 1e-3 * 2 * 0.5 * 9.81 / 2000.0);  // twice the sag, released at rest
    EXPECT_NEAR((first_turn + 1) * h, std::numbers::pi / w, 2 * h);  // half a period
    EXPECT_NEAR(solid->totals().mechanical_energy_j(), E0, 1e-3 * 0.5 * 9.81 * 9.81 * 0.5 / 2000.0);
  }
}

}  // namespace
}  // namespace mpsfsi
