// SPDX-License-Identifier: MIT
// A validated scene: what a scene file describes, in SI units, with every default resolved.
// The parser (scene/scene_parser.hpp) is the only code that knows about TOML; everything after it
// works on these plain structs.
#pragma once

#include "core/periodic_axes.hpp"
#include "core/types.hpp"
#include "core/weight.hpp"
#include "fluid/fluid_params.hpp"
#include "interface/coupling_params.hpp"
#include "solid/contact_law.hpp"
#include "solid/solid_material.hpp"
#include "solid/solid_params.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace mpsfsi {

/// A point or vector with up to three components; only the first `dimension` are used.
using Point = std::array<Real, 3>;

/// Geometry of one body. Which fields apply depends on `type`.
struct ShapeSpec {
  enum class Type { Box, Polygon, Tank, Wedge, Cylinder, Sphere, Stl };
  Type type = Type::Box;
  // Box: particles on the lattice with min <= x < max (componentwise) — the region [min, max].
  Point min_m{};
  Point max_m{};
  // Polygon (2D: closed outline, vertices in order, either orientation; 3D: the outline in x-y
  // extruded over z in [min_m[2], max_m[2]]). The parser sets min_m/max_m x-y to the outline's
  // bounding box.
  std::vector<Point> vertices_m;
  // Tank: a rigid container whose inner (fluid-facing) box is [min_m, max_m]; wall_layers wall
  // particles and dummy_layers dummy particles are laid outside it; the top (max along the last
  // axis) is open when open_top.
  bool open_top = true;
  int wall_layers = 1;
  int dummy_layers = 2;
  // Wedge (core/geometry.hpp fill_wedge): two flat panels keel down, bottom surface
  // y = keel_y + |x - keel_x| tan(deadrise); the parser sets min_m/max_m x-y to its bounding box.
  Point keel_m{};
  Real deadrise_deg = 0;
  Real half_span_m = 0;
  Real thickness_m = 0;
  // Cylinder (2D: a disk about center_m's x-y; 3D: axis along x, y or z, length_m long, flat ends)
  // and sphere (3D only): the parser sets min_m/max_m to the bounding box.
  Point center_m{};
  Real radius_m = 0;
  int axis = 2;  ///< 0 x, 1 y, 2 z
  Real length_m = 0;
  // STL (3D only): a closed triangulated surface read from file (path relative to the scene file's
  // folder; the parser stores it absolute), each vertex v mapped to scale v + translate_m [m], scale
  // the metres per unit of the file (key `units`). The parser reads it into triangles_m (checked
  // closed and outwards oriented) and sets min_m/max_m to its bounding box.
  std::string file;
  Real scale = 1;  ///< metres per unit of the file
  Point translate_m{};
  std::vector<std::array<Point, 3>> triangles_m;

  friend bool operator==(const ShapeSpec&, const ShapeSpec&) = default;
};

enum class BodyKind { Fluid, Solid, Wall };

/// How a solid body moves: as an elastic body (free), rigidly with its velocity_m_s imposed on
/// every particle (prescribed: a rigid body with prescribed motion), or not at all (fixed: every
/// particle held at its reference position, a rigid obstacle). No elastic forces are computed for
/// prescribed and fixed bodies; the material only sets their mass.
enum class BodyMotion { Free, Prescribed, Fixed, Rigid };

/// A prescribed translation law of a rigid body (motion = "prescribed", issue 18; run/motion_laws.hpp):
/// the body moves with velocity_m_s + axis ds/dt, s(t) its displacement along the unit `axis`.
///   constant         s = 0 (the body moves with velocity_m_s alone)
///   solitary_piston  Goring (1978): the piston follows the depth-mean velocity of a solitary wave of
///                    height wave_height_m on water_depth_m, ds/dt = c eta / (h + eta) at the piston
///   regular_piston   first-order waves of height wave_height_m and period wave_period_s: a sine of
///                    stroke S = H / (H/S)_Biesel, ramped in over ramp_periods periods
///   table            s(t) read from the CSV file `file` (time_s, displacement_m), linear in between
/// Every law starts at start_time_s (before it the body moves with velocity_m_s alone).
struct MotionLawSpec {
  std::string law = "constant";
  Point axis{1, 0, 0};       ///< direction of s (normalised by the parser)
  Real wave_height_m = 0;    ///< H
  Real water_depth_m = 0;    ///< h, still water at the wavemaker
  Real wave_period_s = 0;    ///< T (regular_piston)
  Real ramp_periods = 2;     ///< regular_piston: the stroke is ramped in over this many periods
  Real start_time_s = 0;     ///< the law's t = 0
  std::string file;          ///< table: CSV path (stored absolute)
  std::vector<std::array<Real, 2>> table;  ///< table: (t [s], s [m]) rows read from `file`
  friend bool operator==(const MotionLawSpec&, const MotionLawSpec&) = default;
};

struct BodySpec {
  std::string name;
  BodyKind kind = BodyKind::Fluid;
  ShapeSpec shape;
  Point velocity_m_s{};  ///< initial velocity
  std::string material;  ///< solid material preset or name of a [material.NAME] table; empty for fluid/wall
  BodyMotion motion = BodyMotion::Free;  ///< solid only
  MotionLawSpec motion_law;              ///< motion = prescribed: the translation law added to velocity_m_s
  /// motion = rigid: the degrees of freedom held ("x", "y", "z": that velocity component stays 0;
  /// "rotation": the orientation stays the initial one)
  std::vector<std::string> rigid_locked;
  /// motion = rigid: a linear spring-damper from the body's centre to its initial position along
  /// spring_axis (solid/rigid_body.hpp; 2D: per metre of span); 0 and 0: none
  Point spring_axis{};
  /// motion = rigid: the body's mass [kg; 2D: kg/m] instead of its particles' (0: theirs), e.g. a
  /// hollow container modelled as a solid block; its inertia follows (scaled by the mass ratio)
  /// unless rigid_inertia_kg_m2 gives it
  Real rigid_mass_kg = 0;
  /// motion = rigid: the inertia about the centre of mass [kg m^2; 2D: kg m^2/m, the first component;
  /// 3D: the moments about x, y, z of the reference frame]; zeros: from the particles
  Point rigid_inertia_kg_m2{};
  Real spring_stiffness_n_m = 0;
  Real spring_damping_n_s_m = 0;
  /// motion = rigid: a joint to the ground (solid/rigid_body.hpp): "none", "hinge" (turns about
  /// joint_axis through joint_point_m, 2D: about z) or "slider" (translates along joint_axis only)
  std::string joint = "none";
  Point joint_point_m{};
  Point joint_axis{0, 0, 1};
  Real joint_stiffness_n_m_rad = 0;   ///< hinge: rotational spring k [N m/rad; 2D: per metre]
  Real joint_damping_n_m_s_rad = 0;   ///< hinge: rotational damper c [N m s/rad; 2D: per metre]
  /// Solid or wall body: takes part in contact with the other bodies that do ([contact]; solid/
  /// particle_contact.hpp)
  bool contact = false;
  std::string panels = "both";  ///< wedge: "right" keeps only the half x > keel_x of a symmetric scene
  /// Initial velocity field added to velocity_m_s: "uniform" (nothing added) or "cantilever_mode1"
  /// (solid only: first bending mode of a cantilever clamped at x = mode_clamp_x_m, transverse along
  /// y; solid/cantilever_mode.hpp, Gray, Monaghan & Swift 2001).
  std::string initial_velocity = "uniform";
  Real mode_clamp_x_m = 0;         ///< x of the clamp face (the mode is 0 for x <= this)
  Real mode_length_m = 0;          ///< free length L of the cantilever
  Real mode_tip_velocity_m_s = 0;  ///< transverse velocity of the tip (x = clamp + L), V_f c0 in Gray et al.
  Real perturbation_l0 = 0;        ///< fluid/solid: uniform random displacement in [-a, a] l0 per coordinate
  /// fluid: the body fills its region except where a solid or wall body is (it may overlap them:
  /// their particles take the lattice points), e.g. water around a floating or half-immersed body
  bool fill_around = false;
  int source_line = 0;   ///< line of the [[body]] header in the scene file, for messages

  friend bool operator==(const BodySpec&, const BodySpec&) = default;
};

struct ProbeSpec {
  std::string name;        ///< column name in probes.csv
  /// The probe kind's name ("pressure", "force", ...): one of the schema's choices for
  /// probe.quantity, each a class in src/run/probe_kinds/ registered in probe_kind_table.cpp.
  std::string quantity = "pressure";
  Point position_m{};      ///< probe point
  Real radius_m = 0;       ///< averaging radius (0: 1.5 particle spacings)
  int source_line = 0;
  /// force, impulse, max_pressure: the body the fluid pressure acts on; pressure (optional): the solid
  /// body the probe point is attached to (position_m is then a reference position on it)
  std::string body;
  Point direction{};           ///< deflection, strain: direction (non-zero; the sampler normalises it)
  Point rigid_velocity_m_s{};  ///< deflection: velocity of the rigid motion subtracted from the displacement
  /// force, impulse: the body is the half x >= x_s of a body mirror-symmetric about the plane x = x_s
  /// (the scene models that half, with a rigid free-slip wall on the plane): report the force on the
  /// whole body (x component 0, the others doubled).
  std::string mirror = "none";  ///< "x": mirror image across a plane normal to x

  friend bool operator==(const ProbeSpec&, const ProbeSpec&) = default;
};

struct OutputSpec {
  Real interval_s = 0;               ///< VTK + probe output interval (0: only first and last)
  Real probe_interval_s = 0;         ///< probes.csv sampling interval (0: every step)
  bool vtk = true;
  Real checkpoint_interval_s = 0;    ///< 0: checkpoint only at the end
  int checkpoints_kept = 3;          ///< keep at most this many checkpoint files

  friend bool operator==(const OutputSpec&, const OutputSpec&) = default;
};

/// Blow-up detection ([health] table, optional): limits checked after every step; breaking one stops
/// the run with exit code 3 (NumericalFailure, docs/reliability.md).
struct HealthSpec {
  /// n*/n0 above which a fluid particle that is not isolated counts as particles piled onto each
  /// other (every validated case stays below 1.4).
  Real max_number_density_ratio = 3.0;
  /// E(t) / (E(0) + W_in(t)) above which the run has gained energy it cannot have: E mechanical
  /// energy above the lowest point of the domain, W_in the work of prescribed motion and loads.
  Real max_energy_ratio = 10.0;
  /// dt_s (c_p + |v|max) / l0 above which a solid sub-step exceeds its stability limit (measured
  /// about 1.15: the wedge map of docs/stability.md blows up at 1.2 and above).
  Real max_solid_step_ratio = 1.15;
  /// dt |u|max / l0 above which a fluid particle has moved more than the limit (in l0) within one
  /// step, |u|max at the end of the step: the pair terms and the collision model assume neighbours
  /// move less than l0 per step. The adaptive step keeps this at C = 0.2 (docs/stability.md).
  Real max_courant_number = 1.0;

  friend bool operator==(const HealthSpec&, const HealthSpec&) = default;
};

struct TimeStepSpec {
  Real courant_number = 0.2;         ///< C in dt <= C l0 / |u|max
  Real acceleration_factor = 0.25;   ///< c in dt <= c sqrt(l0 / |a|max)
  /// Coupled scenes: c_s in dt <= c_s sqrt(l0 / |a_s|max), |a_s|max the largest solid acceleration
  /// of the last step (the interface's velocity change per step; docs/coupling.md §9). 0: off (the
  /// default: measured on the plate-floor scene it removes 7 % of the retries, not the cause).
  Real interface_acceleration_factor = 0;
  Real acoustic_courant_number = 0.2;  ///< weakly compressible fluid: C_a in dt <= C_a l0 / (c0 + |u|max)
  Real max_dt_s = 1e-3;              ///< user cap on the step
  Real initial_dt_s = 0;             ///< 0: derived from gravity and the cap
  /// U in dt <= C l0 / max(|u|max, U): a speed the flow reaches but the start does not show (0: none).
  /// Slamming: the spray-root speed c' = pi V / (2 tan beta), so that the root moves < C l0 per step.
  Real reference_speed_m_s = 0;
  /// Fixed step [s]; 0: adaptive. When set, the limits above are not applied; the [health] checks
  /// (max_courant_number, max_solid_step_ratio, ...) still stop a run whose step is unstable.
  Real fixed_dt_s = 0;
  /// Smallest adaptive step [s] (0: none): a stable step below it means the flow has collapsed the
  /// step (a particle ever faster or accelerating), and the run stops with exit code 3 instead of
  /// crawling on. Output-time clipping is not counted.
  Real min_dt_s = 0;
  /// Step rejection and retry (adaptive step only; docs/reliability.md "Step rejection and retry"):
  /// a step that fails a health check (NumericalFailure) or whose coupling sub-iterations do not
  /// converge is redone from the last good state with dt * retry_factor, at most max_retries times
  /// (0: off, the first failure stops the run with exit code 3 as before).
  int max_retries = 4;
  Real retry_factor = 0.5;  ///< dt of the next try = retry_factor * dt of the rejected one
  /// After a retried step the step is capped; the cap grows by this factor per accepted step until
  /// the models' own limits are the smaller again.
  Real retry_growth_factor = 1.2;

  friend bool operator==(const TimeStepSpec&, const TimeStepSpec&) = default;
};

/// MPS kernel choices (shared by fluid and solid).
struct MpsSpec {
  /// koshizuka_oka (re/r - 1) or lee (Lee et al. 2011 non-singular); parsed once, by the parser
  WeightFunction weight = WeightFunction::KoshizukaOka;
  Real re_number_density_l0 = 2.1;       ///< influence radius of number density / surface detection, in l0
  Real re_gradient_l0 = 2.1;             ///< influence radius of the gradient, in l0
  Real re_laplacian_l0 = 2.1;            ///< influence radius of the Laplacian, in l0

  friend bool operator==(const MpsSpec&, const MpsSpec&) = default;
};

/// Fluid model (present only when the scene has a [fluid] table): the projection MPS parameters
/// (src/fluid/fluid_params.hpp). Gravity and the kernel (weight, re_*_l0) come from [simulation] and
/// [mps]; the parser fills them in, so the struct is complete as it stands.
struct FluidSpec : FluidParams {
  bool hydrostatic_initial_pressure = true;  ///< start from p = rho g depth (warm start of the first PPE)
  friend bool operator==(const FluidSpec&, const FluidSpec&) = default;
};

/// A named solid material (present only for scenes with solid bodies): the law with its constants
/// and the density, the one description ElasticSolid takes (solid/solid_material.hpp).
struct MaterialSpec {
  std::string name;
  SolidMaterial material;

  friend bool operator==(const MaterialSpec&, const MaterialSpec&) = default;
};

/// Elastic solid model ([solid] table, optional: defaults apply to every scene with solid bodies).
/// Gravity and the weight function come from [simulation] and [mps]; the parser fills them in.
struct SolidSpec : SolidParams {
  friend bool operator==(const SolidSpec&, const SolidSpec&) = default;
};

/// Fluid-solid coupling options ([coupling] table, optional; used when a scene has a fluid and a
/// solid body): the {PPE <-> solid} sub-iterations against the added-mass instability
/// (src/interface/coupling_params.hpp, docs/coupling.md §7).
struct CouplingSpec : CouplingParams {
  /// A step whose sub-iterations ran to sub_iterations_max passes and whose accepted interface
  /// residual is still above this is rejected and retried with a smaller step (time_step.max_retries;
  /// docs/reliability.md). 1: the velocity error is as large as the velocity scale of the residual.
  Real rejection_residual = 1.0;
  /// The coupling's own step limit (docs/coupling.md §9): a step that ends unconverged
  /// (sub_iterations_max passes) with an interface residual r above this target r* caps the next
  /// step at dt max(1/2, r*/r), before the residual reaches rejection_residual; the cap then grows
  /// back by time_step.retry_growth_factor per step. 0: off.
  Real step_residual_target = 0.7;
  friend bool operator==(const CouplingSpec&, const CouplingSpec&) = default;
};

/// A boundary condition on the particles of one solid body inside a box (reference positions).
struct ConstraintSpec {
  enum class Type { Clamped, PrescribedVelocity };
  std::string body;      ///< name of a solid body
  Type type = Type::Clamped;
  Point min_m{};         ///< region: min_m <= X <= max_m (reference positions)
  Point max_m{};
  Point velocity_m_s{};  ///< prescribed_velocity only
  int source_line = 0;

  friend bool operator==(const ConstraintSpec&, const ConstraintSpec&) = default;
};

/// A load on the particles of one solid body inside a box: force_n shared equally among them.
struct LoadSpec {
  std::string body;      ///< name of a solid body
  Point min_m{};         ///< region: min_m <= X <= max_m (reference positions)
  Point max_m{};
  Point force_n{};       ///< total force [N; 2D: N per metre of span]
  Real ramp_time_s = 0;  ///< linear ramp from 0 (0: applied at once); every load shares one ramp
  int source_line = 0;

  friend bool operator==(const LoadSpec&, const LoadSpec&) = default;
};

/// A tether: a tension-only elastic line from a point of a free rigid body to a fixed anchor
/// (solid/rigid_body.hpp; issue 19).
struct TetherSpec {
  std::string body;          ///< name of a solid body with motion = "rigid"
  Point point_m{};           ///< the attachment on the body (a reference position, t = 0)
  Point anchor_m{};          ///< the fixed end
  Real stiffness_n_m = 0;    ///< axial stiffness k [N/m; 2D: per metre of span]
  Real damping_n_s_m = 0;    ///< axial damping c while taut [N s/m; 2D: per metre]
  Real length_m = 0;         ///< unstretched length; 0: the distance at t = 0
  int source_line = 0;

  friend bool operator==(const TetherSpec&, const TetherSpec&) = default;
};

/// Contact between bodies ([contact]; solid/particle_contact.hpp, docs/rigid_bodies.md): the pair
/// properties, and the material of the wall bodies (E, nu; a solid body brings its own).
struct ContactSpec {
  bool enabled = false;  ///< some body has contact = true
  ContactParams params;
  std::string wall_material = "mild_steel";  ///< a preset or the NAME of a [material.NAME] table
  friend bool operator==(const ContactSpec&, const ContactSpec&) = default;
};

struct Scene {
  std::string file;                 ///< path of the scene file (for messages)
  std::string name;
  int dimension = 2;
  Real particle_spacing_m = 0;      ///< l0
  Real end_time_s = 0;
  Point gravity_m_s2{};
  Point domain_min_m{};
  Point domain_max_m{};
  std::vector<std::string> domain_periodic;  ///< periodic axes ("x", "y", "z"): the domain repeats along them
  TimeStepSpec time_step;
  MpsSpec mps;
  std::optional<FluidSpec> fluid;
  SolidSpec solid;
  CouplingSpec coupling;
  ContactSpec contact;
  std::vector<MaterialSpec> materials;
  std::vector<BodySpec> bodies;
  std::vector<ConstraintSpec> constraints;
  std::vector<LoadSpec> loads;
  std::vector<TetherSpec> tethers;
  std::vector<ProbeSpec> probes;
  OutputSpec output;
  HealthSpec health;
  std::string resolved_toml;        ///< the scene with every default filled in, as TOML text

  friend bool operator==(const Scene&, const Scene&) = default;
};

/// The domain's periodic axes (core/periodic_axes.hpp): period = max_m - min_m along each axis
/// listed in domain.periodic.
inline PeriodicAxes periodic_axes(const Scene& s) {
  PeriodicAxes a;
  for (const std::string& name : s.domain_periodic) {
    const auto d = static_cast<std::size_t>(name == "x" ? 0 : name == "y" ? 1 : 2);
    a.period[d] = s.domain_max_m[d] - s.domain_min_m[d];
    a.lo[d] = s.domain_min_m[d];
  }
  return a;
}

/// The same scene apart from where it came from: no file label, no source lines, no resolved text.
/// Two parses of one scene written differently (e.g. a file and its resolved TOML) compare equal.
inline Scene without_origin(Scene s) {
  s.file.clear();
  s.resolved_toml.clear();
  for (auto& b : s.bodies) b.source_line = 0;
  for (auto& p : s.probes) p.source_line = 0;
  for (auto& c : s.constraints) c.source_line = 0;
  for (auto& l : s.loads) l.source_line = 0;
  for (auto& t : s.tethers) t.source_line = 0;
  return s;
}

}  // namespace mpsfsi
