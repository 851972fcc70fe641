// SPDX-License-Identifier: MIT
// Scene files: good files give the right values (SI units, defaults), overrides replace values,
// the resolved TOML reads back to the same Scene, and the examples parse.
#include "scene/scene_parser.hpp"
#include "scene/scene_schema.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace mpsfsi;

namespace {

const std::string kSource = MPSFSI_SOURCE_DIR;
std::string good(const std::string& name) { return kSource + "/tests/unit/scene/good/" + name; }

const MaterialSpec& material(const Scene& s, const std::string& name) {
  const MaterialSpec* m = find_material(s, name);
  if (!m) throw std::runtime_error("no material " + name);
  return *m;
}

constexpr const char* kSmall = R"(
[simulation]
name = "small"
dimension = 2
particle_spacing_m = 0.01
end_time_s = 1.0
gravity_m_s2 = [0, -9.81]

[domain]
min_m = [-0.1, -0.1]
max_m = [1.1, 1.1]

[fluid]

[[body]]
name = "tank"
kind = "wall"
shape = "tank"
min_m = [0, 0]
max_m = [1, 1]

[[body]]
name = "water"
kind = "fluid"
shape = "box"
min_m = [0, 0]
max_m = [0.5, 0.5]
)";

}  // namespace

// Required keys are read as written; every other key takes the documented default.
TEST(SceneParser, MinimalFileGetsValuesAndDefaults) {
  const Scene s = parse_scene_file(good("minimal_2d.toml"));
  EXPECT_EQ(s.file, good("minimal_2d.toml"));
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_DOUBLE_EQ(s.particle_spacing_m, 0.01);
  EXPECT_DOUBLE_EQ(s.end_time_s, 1.0);  // TOML integer 1 read as the number 1 s
  EXPECT_EQ(s.gravity_m_s2, (Point{0, -9.81, 0}));
  EXPECT_EQ(s.domain_min_m, (Point{0, 0, 0}));
  EXPECT_EQ(s.domain_max_m, (Point{1, 1, 0}));
  // Defaults: the default-constructed structs of scene.hpp.
  EXPECT_EQ(s.time_step, TimeStepSpec{});
  EXPECT_EQ(s.mps, MpsSpec{});
  EXPECT_EQ(s.output, OutputSpec{});
  ASSERT_TRUE(s.fluid.has_value());  // an empty [fluid] table switches the fluid model on
  EXPECT_DOUBLE_EQ(s.fluid->density_kg_m3, 1000.0);
  EXPECT_DOUBLE_EQ(s.fluid->kinematic_viscosity_m2_s, 1e-6);
  EXPECT_DOUBLE_EQ(s.time_step.courant_number, 0.2);
  EXPECT_EQ(s.mps.weight, WeightFunction::KoshizukaOka);
  // The parser fills the models' gravity and kernel from [simulation] and [mps].
  EXPECT_EQ(s.fluid->gravity_m_s2, (std::array<Real, 3>{0, -9.81, 0}));
  EXPECT_EQ(s.solid.gravity_m_s2, (std::array<Real, 3>{0, -9.81, 0}));
  ASSERT_EQ(s.bodies.size(), 1u);
  const BodySpec& b = s.bodies[0];
  EXPECT_EQ(b.name, "water");
  EXPECT_EQ(b.kind, BodyKind::Fluid);
  EXPECT_EQ(b.shape.type, ShapeSpec::Type::Box);
  EXPECT_EQ(b.shape.min_m, (Point{0.1, 0.1, 0}));
  EXPECT_EQ(b.shape.max_m, (Point{0.5, 0.4, 0}));
  EXPECT_EQ(b.velocity_m_s, (Point{0, 0, 0}));
  EXPECT_TRUE(b.material.empty());
  EXPECT_EQ(b.source_line, 15);  // line of its [[body]] header
  EXPECT_TRUE(s.probes.empty());
  EXPECT_TRUE(s.materials.empty());
}

// Every key of every table, set to a non-default value, lands in its field (3D: three components).
TEST(SceneParser, FullThreeDimensionalFileSetsEveryField) {
  const Scene s = parse_scene_file(good("full_3d.toml"));
  EXPECT_EQ(s.name, "full 3d");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_DOUBLE_EQ(s.particle_spacing_m, 5e-3);
  EXPECT_DOUBLE_EQ(s.end_time_s, 0.75);
  EXPECT_EQ(s.gravity_m_s2, (Point{0, 0, -9.80665}));
  EXPECT_EQ(s.domain_min_m, (Point{-0.1, -0.2, -0.3}));
  EXPECT_EQ(s.domain_max_m, (Point{1.0, 2.0, 3.0}));
  EXPECT_DOUBLE_EQ(s.time_step.courant_number, 0.1);
  EXPECT_DOUBLE_EQ(s.time_step.acceleration_factor, 0.5);
  EXPECT_DOUBLE_EQ(s.time_step.max_dt_s, 2e-4);
  EXPECT_DOUBLE_EQ(s.time_step.initial_dt_s, 1e-5);
  EXPECT_EQ(s.mps.weight, WeightFunction::Lee);
  EXPECT_DOUBLE_EQ(s.mps.re_number_density_l0, 2.4);
  EXPECT_DOUBLE_EQ(s.mps.re_gradient_l0, 2.6);
  EXPECT_DOUBLE_EQ(s.mps.re_laplacian_l0, 4.0);
  ASSERT_TRUE(s.fluid);
  EXPECT_DOUBLE_EQ(s.fluid->density_kg_m3, 998.2);
  EXPECT_DOUBLE_EQ(s.fluid->kinematic_viscosity_m2_s, 1.004e-6);
  EXPECT_EQ(s.fluid->amg_coarsening, AmgCoarsening::Pmis);
  EXPECT_DOUBLE_EQ(s.fluid->amg_strong_threshold, 0.5);
  // The parser fills the models' gravity and kernel from [simulation] and [mps].
  EXPECT_EQ(s.fluid->gravity_m_s2, (std::array<Real, 3>{0, 0, -9.80665}));
  EXPECT_EQ(s.fluid->weight, WeightFunction::Lee);
  EXPECT_DOUBLE_EQ(s.fluid->re_number_density_l0, 2.4);
  EXPECT_DOUBLE_EQ(s.fluid->re_gradient_l0, 2.6);
  EXPECT_DOUBLE_EQ(s.fluid->re_laplacian_l0, 4.0);
  EXPECT_EQ(s.solid.gravity_m_s2, (std::array<Real, 3>{0, 0, -9.80665}));
  EXPECT_EQ(s.solid.weight, WeightFunction::Lee);

  // Materials: the user table plus the preset a body uses, sorted by name.
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "mild_steel");
  EXPECT_EQ(s.materials[1].name, "soft_rubber");
  EXPECT_EQ(material(s, "soft_rubber").material, (SolidMaterial{StVenantKirchhoff{4.0e6, 0.45}, 1200}));
  EXPECT_EQ(material(s, "mild_steel").material, (SolidMaterial{StVenantKirchhoff{210e9, 0.303}, 7850}));

  ASSERT_EQ(s.bodies.size(), 4u);
  const auto& tank = s.bodies[0];
  EXPECT_EQ(tank.kind, BodyKind::Wall);
  EXPECT_EQ(tank.shape.type, ShapeSpec::Type::Tank);
  EXPECT_FALSE(tank.shape.open_top);
  EXPECT_EQ(tank.shape.wall_layers, 2);
  EXPECT_EQ(tank.shape.dummy_layers, 3);
  EXPECT_EQ(tank.shape.max_m, (Point{0.8, 1.5, 2.0}));
  const auto& water = s.bodies[1];
  EXPECT_EQ(water.velocity_m_s, (Point{0.5, 0, 0}));
  const auto& plate = s.bodies[2];
  EXPECT_EQ(plate.kind, BodyKind::Solid);
  EXPECT_EQ(plate.shape.type, ShapeSpec::Type::Polygon);
  ASSERT_EQ(plate.shape.vertices_m.size(), 4u);
  EXPECT_EQ(plate.shape.vertices_m[2], (Point{0.7, 0.3, 0}));
  // Polygon bounding box in x-y, extrusion range in z.
  EXPECT_EQ(plate.shape.min_m, (Point{0.6, 0.0, 0.0}));
  EXPECT_EQ(plate.shape.max_m, (Point{0.7, 0.3, 1.5}));
  EXPECT_EQ(plate.material, "soft_rubber");
  EXPECT_EQ(s.bodies[3].material, "mild_steel");
  EXPECT_EQ(s.bodies[3].velocity_m_s, (Point{0, 0, -1}));

  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_EQ(s.probes[0].quantity, "pressure");
  EXPECT_EQ(s.probes[0].position_m, (Point{0.2, 0.75, 0.01}));
  EXPECT_DOUBLE_EQ(s.probes[0].radius_m, 0.01);
  EXPECT_EQ(s.probes[1].quantity, "displacement");
  EXPECT_DOUBLE_EQ(s.probes[1].radius_m, 0.0);

  EXPECT_DOUBLE_EQ(s.output.interval_s, 0.01);
  EXPECT_DOUBLE_EQ(s.output.probe_interval_s, 0.001);
  EXPECT_FALSE(s.output.vtk);
  EXPECT_DOUBLE_EQ(s.output.checkpoint_interval_s, 0.25);
  EXPECT_EQ(s.output.checkpoints_kept, 5);
}

// The four presets carry the values of the issue (E [Pa], nu, rho [kg/m^3]).
TEST(SceneParser, MaterialPresetsHaveTheirPublishedValues) {
  const auto presets = material_presets();
  auto find = [&](const std::string& n) {
    for (const auto& m : presets)
      if (m.name == n) return m;
    throw std::runtime_error(n);
  };
  EXPECT_EQ(find("aluminium"), (MaterialSpec{"aluminium", {StVenantKirchhoff{67.5e9, 0.34}, 2700}}));
  EXPECT_EQ(find("mild_steel"), (MaterialSpec{"mild_steel", {StVenantKirchhoff{210e9, 0.303}, 7850}}));
  EXPECT_EQ(find("tin"), (MaterialSpec{"tin", {StVenantKirchhoff{50e9, 0.36}, 5769}}));
  EXPECT_EQ(find("rubber"), (MaterialSpec{"rubber", {StVenantKirchhoff{12e6, 0.4}, 1100}}));
  const Scene s = parse_scene_file(good("polygon_walls_2d.toml"));
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0], find("rubber"));
  // 2D polygon: bounding box of the outline.
  EXPECT_EQ(s.bodies[2].shape.min_m, (Point{0.4, 0.0, 0}));
  EXPECT_EQ(s.bodies[2].shape.max_m, (Point{0.6, 0.1, 0}));
  EXPECT_TRUE(s.bodies[0].shape.open_top);  // tank default
}

// `--set key=value` replaces a value, adds a key, indexes [[body]] and creates a table.
TEST(SceneParser, OverridesReplaceValues) {
  const Scene s = parse_scene_string(kSmall, "small.toml",
                                     {"simulation.particle_spacing_m=0.002", "output.vtk=false",
                                      "simulation.gravity_m_s2=[0,-1.62]", "body.1.velocity_m_s=[1,0]",
                                      "simulation.name=moon", "fluid.density_kg_m3 = 998", "body.0.open_top=false"});
  EXPECT_DOUBLE_EQ(s.particle_spacing_m, 0.002);
  EXPECT_FALSE(s.output.vtk);
  EXPECT_EQ(s.gravity_m_s2, (Point{0, -1.62, 0}));
  EXPECT_EQ(s.bodies[1].velocity_m_s, (Point{1, 0, 0}));
  EXPECT_EQ(s.name, "moon");  // not valid TOML, so taken as a string
  EXPECT_DOUBLE_EQ(s.fluid->density_kg_m3, 998);
  EXPECT_FALSE(s.bodies[0].shape.open_top);
  // Later overrides win.
  const Scene t = parse_scene_string(kSmall, "small.toml", {"simulation.end_time_s=2", "simulation.end_time_s=3"});
  EXPECT_DOUBLE_EQ(t.end_time_s, 3.0);
}

TEST(SceneParser, OverrideCanSwitchTheFluidModelOn) {
  std::string text = kSmall;
  text.replace(text.find("[fluid]"), 7, "");
  text.replace(text.find("kind = \"fluid\""), 14, "kind = \"wall\"");
  EXPECT_FALSE(parse_scene_string(text, "x.toml").fluid.has_value());
  const Scene s = parse_scene_string(text, "x.toml", {"fluid.density_kg_m3=1025"});
  ASSERT_TRUE(s.fluid.has_value());
  EXPECT_DOUBLE_EQ(s.fluid->density_kg_m3, 1025);
}

// An error caused by an override names the override instead of a line.
TEST(SceneParser, OverrideErrorsNameTheOverride) {
  try {
    (void)parse_scene_string(kSmall, "small.toml", {"fluid.densty_kg_m3=1"});
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "small.toml: --set fluid.densty_kg_m3=1: unknown key 'fluid.densty_kg_m3' (did you mean "
              "'density_kg_m3'?)");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.key_path(), "fluid.densty_kg_m3");
    EXPECT_EQ(e.location().override_text, "fluid.densty_kg_m3=1");
  }
}

// The message has the form file:line:column: key = value: expected ...
TEST(SceneParser, ErrorMessageNamesFileLineColumnKeyAndExpectation) {
  std::string text = kSmall;
  text.replace(text.find("[fluid]"), 7, "[fluid]\n  density_kg_m3 = -5");
  try {
    (void)parse_scene_string(text, "examples/x.toml");
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    // kSmall starts with a newline: [fluid] is on line 13, the value on line 14 at column 19.
    EXPECT_EQ(std::string(e.what()), "examples/x.toml:14:19: fluid.density_kg_m3 = -5: expected a number > 0 [kg/m^3]");
    EXPECT_EQ(e.file(), "examples/x.toml");
    EXPECT_EQ(e.line(), 14);
    EXPECT_EQ(e.column(), 19);
    EXPECT_EQ(e.key_path(), "fluid.density_kg_m3");
    EXPECT_EQ(e.expected(), "a number > 0 [kg/m^3]");
    EXPECT_EQ(e.message(), "fluid.density_kg_m3 = -5: expected a number > 0 [kg/m^3]");
  }
}

TEST(SceneParser, MissingFileIsASceneError) {
  EXPECT_THROW((void)parse_scene_file(kSource + "/tests/unit/scene/no_such_file.toml"), SceneError);
}

// resolved_toml holds every key, defaults included, and reads back to the same Scene; writing it
// again gives the same text (a fixed point).
TEST(SceneParser, ResolvedTomlRoundTrips) {
  const std::vector<std::string> files = {good("minimal_2d.toml"), good("full_3d.toml"), good("polygon_walls_2d.toml"),
                                          kSource + "/examples/dam_break/scene.toml",
                                          kSource + "/examples/hydrostatic_tank/scene.toml",
                                          kSource + "/examples/oscillating_plate/scene.toml",
                                          kSource + "/examples/cantilever_static/scene.toml",
                                          kSource + "/examples/clamped_plate/scene.toml",
                                          kSource + "/examples/elastic_gate/scene.toml",
                                          kSource + "/examples/waves/solitary_wave.toml",
                                          good("moving_wall_table_2d.toml"),
                                          kSource + "/examples/floating/floating_box.toml",
                                          kSource + "/examples/debris/spring_structure_dry.toml",
                                          kSource + "/examples/debris/tethered_pendulum_dry.toml"};
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const Scene a = parse_scene_file(f, {"simulation.end_time_s=0.123456789012345678"});
    const Scene b = parse_scene_string(a.resolved_toml, "resolved.toml");
    EXPECT_EQ(without_origin(a), without_origin(b));
    EXPECT_EQ(a.resolved_toml, b.resolved_toml);
    EXPECT_DOUBLE_EQ(b.end_time_s, 0.123456789012345678);
  }
  const Scene m = parse_scene_file(good("minimal_2d.toml"));
  // Defaults are written out explicitly.
  EXPECT_NE(m.resolved_toml.find("courant_number = 0.2\n"), std::string::npos);
  EXPECT_NE(m.resolved_toml.find("checkpoints_kept = 3\n"), std::string::npos);
  EXPECT_NE(m.resolved_toml.find("velocity_m_s = [0.0, 0.0]\n"), std::string::npos);
  EXPECT_NE(m.resolved_toml.find("kinematic_viscosity_m2_s = 1e-6\n"), std::string::npos);
  // Keys that do not apply (tank keys for a box, material for fluid) are not written.
  EXPECT_EQ(m.resolved_toml.find("wall_layers"), std::string::npos);
  EXPECT_EQ(m.resolved_toml.find("material"), std::string::npos);
}

// A motion table is read from its CSV (relative to the scene's folder, comment lines skipped, header
// skipped), the axis normalised; the wavemaker's keys land in MotionLawSpec.
TEST(SceneParser, MotionLawsAreReadIntoTheBody) {
  const Scene s = parse_scene_file(good("moving_wall_table_2d.toml"));
  const MotionLawSpec& m = s.bodies[1].motion_law;
  EXPECT_EQ(m.law, "table");
  ASSERT_EQ(m.table.size(), 3u);
  EXPECT_EQ(m.table[1][0], 0.5);
  EXPECT_EQ(m.table[1][1], 0.1);
  EXPECT_EQ(m.start_time_s, 0.2);
  EXPECT_EQ(m.axis[0], 1.0);
  const Scene w = parse_scene_file(kSource + "/examples/waves/solitary_wave.toml",
                                   {"body.2.motion_axis=[3.0, 4.0]"});
  const MotionLawSpec& p = w.bodies[2].motion_law;
  EXPECT_EQ(p.law, "solitary_piston");
  EXPECT_EQ(p.wave_height_m, 0.0343);
  EXPECT_EQ(p.water_depth_m, 0.114);
  EXPECT_EQ(p.axis[0], 3.0);  // kept as written (normalised where the body is set up): the resolved
  EXPECT_EQ(p.axis[1], 4.0);  // TOML reads back to the same scene bit for bit
  EXPECT_EQ(without_origin(parse_scene_string(w.resolved_toml, "r.toml")), without_origin(w));
  // A prescribed body without a law keeps the resolved text of the scenes written before the laws.
  const Scene r = parse_scene_file(kSource + "/examples/wedge/rigid.toml");
  EXPECT_EQ(r.resolved_toml.find("motion_law"), std::string::npos);
}

// Reals survive the text round trip bit for bit (shortest round-trip formatting).
TEST(SceneParser, ResolvedTomlKeepsEveryBitOfAReal) {
  for (double v : {0.1, 1.0 / 3.0, 6.02214076e23, 1e-300, 5e-324, 123456789.0}) {
    const Scene a = parse_scene_string(kSmall, "small.toml", {"simulation.end_time_s=" + format_toml_value(KeyValue{v})});
    EXPECT_EQ(a.end_time_s, v);
    EXPECT_EQ(parse_scene_string(a.resolved_toml, "r.toml").end_time_s, v);
  }
}

// Koshizuka & Oka (1996) dam break: column 0.146 m x 0.292 m in a 0.584 m wide tank.
TEST(SceneParser, DamBreakExampleHasTheKoshizukaOkaGeometry) {
  const Scene s = parse_scene_file(kSource + "/examples/dam_break/scene.toml");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_DOUBLE_EQ(s.particle_spacing_m, 0.004);
  EXPECT_DOUBLE_EQ(s.end_time_s, 0.6);
  EXPECT_EQ(s.gravity_m_s2, (Point{0, -9.81, 0}));
  ASSERT_TRUE(s.fluid);
  const BodySpec* tank = nullptr;
  const BodySpec* water = nullptr;
  for (const auto& b : s.bodies) {
    if (b.shape.type == ShapeSpec::Type::Tank) tank = &b;
    if (b.kind == BodyKind::Fluid) water = &b;
  }
  ASSERT_TRUE(tank && water);
  EXPECT_NEAR(tank->shape.max_m[0] - tank->shape.min_m[0], 0.584, 1e-12);
  EXPECT_GE(tank->shape.max_m[1] - tank->shape.min_m[1], 0.35);
  EXPECT_TRUE(tank->shape.open_top);
  EXPECT_NEAR(water->shape.max_m[0] - water->shape.min_m[0], 0.146, 1e-12);
  EXPECT_NEAR(water->shape.max_m[1] - water->shape.min_m[1], 0.292, 1e-12);
  // The column stands on the tank floor against its left wall.
  EXPECT_EQ(water->shape.min_m, tank->shape.min_m);
}

// Hydrostatic tank: 1 m x 1 m of water at l0 = 0.02 m for 2 s.
TEST(SceneParser, HydrostaticTankExampleParses) {
  const Scene s = parse_scene_file(kSource + "/examples/hydrostatic_tank/scene.toml");
  EXPECT_DOUBLE_EQ(s.particle_spacing_m, 0.02);
  EXPECT_DOUBLE_EQ(s.end_time_s, 2.0);
  const BodySpec* water = nullptr;
  for (const auto& b : s.bodies)
    if (b.kind == BodyKind::Fluid) water = &b;
  ASSERT_TRUE(water);
  EXPECT_NEAR(water->shape.max_m[0] - water->shape.min_m[0], 1.0, 1e-12);
  EXPECT_NEAR(water->shape.max_m[1] - water->shape.min_m[1], 1.0, 1e-12);
  ASSERT_FALSE(s.probes.empty());
  EXPECT_EQ(s.probes[0].quantity, "pressure");
}

TEST(SceneParser, EditDistanceCountsSingleEdits) {
  EXPECT_EQ(edit_distance("density", "density"), 0);
  EXPECT_EQ(edit_distance("densty", "density"), 1);    // deletion
  EXPECT_EQ(edit_distance("denstiy", "density"), 1);   // transposition
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);    // classic example
  EXPECT_EQ(edit_distance("", "abc"), 3);
}

TEST(SceneSchema, RangesDescribeThemselves) {
  EXPECT_EQ(bounds::gt(0).str(), "> 0");
  EXPECT_EQ(bounds::ge(0).str(), ">= 0");
  EXPECT_EQ(bounds::gt_lt(-1, 0.5).str(), "in (-1, 0.5)");
  EXPECT_EQ(bounds::gt_le(0, 1).str(), "in (0, 1]");
  EXPECT_TRUE(bounds::gt_lt(-1, 0.5).contains(0.4999));
  EXPECT_FALSE(bounds::gt_lt(-1, 0.5).contains(0.5));
  EXPECT_FALSE(bounds::gt_lt(-1, 0.5).contains(-1));
  EXPECT_TRUE(bounds::ge(0).contains(0));
  EXPECT_FALSE(bounds::gt(0).contains(0));
}

// Every key has a unit where it is a physical quantity, and every key name ends in its unit.
TEST(SceneSchema, QuantityKeysCarryTheirUnitInTheName) {
  const SceneSchema s = make_scene_schema();
  const std::vector<std::pair<std::string, std::string>> suffix = {
      {"m", "_m"}, {"s", "_s"}, {"m/s", "_m_s"}, {"m/s^2", "_m_s2"}, {"kg/m^3", "_kg_m3"},
      {"Pa", "_pa"}, {"1/Pa", "_1_pa"}, {"m^2/s", "_m2_s"}, {"l0", "_l0"},
      {"N", "_n"}, {"1/s", "_1_s"}, {"deg", "_deg"}, {"N/m", "_n_m"}, {"N s/m", "_n_s_m"}, {"N m/rad", "_n_m_rad"}, {"N m s/rad", "_n_m_s_rad"}, {"kg m^2", "_kg_m2"}, {"kg", "_kg"}};
  auto check = [&](const auto& table) {
    for (const auto& k : table.keys) {
      if (k.unit.empty()) continue;
      bool found = false;
      for (const auto& [unit, end] : suffix)
        if (unit == k.unit) {
          found = true;
          EXPECT_TRUE(k.name.size() > end.size() && k.name.compare(k.name.size() - end.size(), end.size(), end) == 0)
              << table.name << "." << k.name << " should end in " << end;
        }
      EXPECT_TRUE(found) << "unit " << k.unit << " of " << k.name << " has no key suffix";
    }
  };
  check(s.simulation);
  check(s.domain);
  check(s.time_step);
  check(s.mps);
  check(s.fluid);
  check(s.material);
  check(s.body);
  check(s.probe);
  check(s.output);
  check(s.solid);
  check(s.constraint);
  check(s.load);
  check(s.tether);
}

namespace mpsfsi {
namespace {

// The weakly compressible model takes the projection model's gc gradient and the free-surface
// Dirichlet condition unless the scene names others (docs/fluid.md §15).
TEST(SceneParser, WeaklyCompressibleModelDefaultsToTheCorrectedGradientAndTheSurfaceDirichlet) {
  const Scene proj = parse_scene_string(kSmall, "small.toml");
  EXPECT_EQ(proj.fluid->pressure_model, PressureModel::Projection);
  EXPECT_EQ(proj.fluid->gradient, PressureGradientForm::Corrected);
  const Scene wc = parse_scene_string(
      kSmall, "small.toml", {"fluid.pressure_model=\"weakly_compressible\"", "fluid.sound_speed_m_s=25"});
  EXPECT_EQ(wc.fluid->pressure_model, PressureModel::WeaklyCompressible);
  EXPECT_DOUBLE_EQ(wc.fluid->sound_speed_m_s, 25);
  EXPECT_EQ(wc.fluid->gradient, PressureGradientForm::Corrected);
  EXPECT_TRUE(wc.fluid->free_surface_dirichlet);
  const Scene chosen = parse_scene_string(kSmall, "small.toml",
                                          {"fluid.pressure_model=\"weakly_compressible\"", "fluid.sound_speed_m_s=25",
                                           "fluid.pressure_gradient=\"symmetric_sum\""});
  EXPECT_EQ(chosen.fluid->gradient, PressureGradientForm::SymmetricSum);
}

}  // namespace
}  // namespace mpsfsi
