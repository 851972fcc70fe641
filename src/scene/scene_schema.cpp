// SPDX-License-Identifier: MIT
// The list of every scene-file key. One line per key; see scene_schema.hpp for how to add one.
#include "scene/scene_schema.hpp"

#include <charconv>
#include <cstdio>
#include <limits>
#include <cmath>
#include <sstream>

namespace mpsfsi {

// ---- the keys ----------------------------------------------------------------------------------------

namespace {

using namespace keys;

TableSchema<Scene> simulation_keys() {
  using S = Scene;
  return {"simulation", "What is simulated, in how many dimensions, at which resolution and for how long.",
          {
              text<S>("name", &S::name, "Name of the scene; used in output file names.").require(),
              integer_choice<S>("dimension", &S::dimension, {2, 3},
                                "Number of space dimensions; every vector in the file has this many components.")
                  .require(),
              number<S>("particle_spacing_m", &S::particle_spacing_m, "m", bounds::gt(0),
                        "Initial particle spacing l0 (the lattice constant of every body).")
                  .require(),
              number<S>("end_time_s", &S::end_time_s, "s", bounds::gt(0), "Simulated time at which the run stops.")
                  .require(),
              vector<S>("gravity_m_s2", &S::gravity_m_s2, "m/s^2",
                        "Gravitational acceleration g, e.g. [0, -9.81] in 2D.")
                  .require(),
          }};
}

TableSchema<Scene> domain_keys() {
  using S = Scene;
  return {"domain", "The axis-aligned box that holds the whole simulation; every body and probe lies inside it.",
          {
              vector<S>("min_m", &S::domain_min_m, "m", "Lower corner of the domain.").require(),
              vector<S>("max_m", &S::domain_max_m, "m", "Upper corner of the domain (> min_m in every component).")
                  .require(),
              choice_list<S>("periodic", &S::domain_periodic, {"x", "y", "z"},
                             "Axes along which the domain repeats, its length max_m - min_m the period (a whole "
                             "number of l0, at least 2 (re + 1) l0 for the largest influence radius re): a particle "
                             "leaving through one face comes back through the other, pairs interact through the "
                             "nearest image. [] (none) by default."),
          }};
}

TableSchema<TimeStepSpec> time_step_keys() {
  using S = TimeStepSpec;
  return {"time_step", "Adaptive time step dt = min(C l0 / |u|max, c sqrt(l0 / |a|max), max_dt_s).",
          {
              number<S>("courant_number", &S::courant_number, "", bounds::gt_le(0, 1),
                        "Courant number C in dt <= C l0 / |u|max."),
              number<S>("acceleration_factor", &S::acceleration_factor, "", bounds::gt_le(0, 1),
                        "Factor c in dt <= c sqrt(l0 / |a|max)."),
              number<S>("interface_acceleration_factor", &S::interface_acceleration_factor, "", bounds::ge_le(0, 1),
                        "Coupled scenes: factor c_s in dt <= c_s sqrt(l0 / |a_s|max), |a_s|max the largest solid "
                        "acceleration |v^{n+1} - v^n| / dt of the last step (the coupling's own step limit, "
                        "docs/coupling.md). 0: off (default; measured to remove few retries)."),
              number<S>("acoustic_courant_number", &S::acoustic_courant_number, "", bounds::gt_le(0, 1),
                        "Weakly compressible fluid only: C_a in dt <= C_a l0 / (c0 + |u|max)."),
              number<S>("max_dt_s", &S::max_dt_s, "s", bounds::gt(0), "Upper bound on the time step."),
              number<S>("initial_dt_s", &S::initial_dt_s, "s", bounds::ge(0),
                        "First time step; 0 derives it from gravity and max_dt_s."),
              number<S>("reference_speed_m_s", &S::reference_speed_m_s, "m/s", bounds::ge(0),
                        "Speed U in dt <= C l0 / max(|u|max, U), for a fast feature the particle speeds do not "
                        "show (slamming: the spray-root speed pi V / (2 tan beta)); 0: none."),
              number<S>("fixed_dt_s", &S::fixed_dt_s, "s", bounds::ge(0),
                        "Fixed time step instead of the adaptive one; 0: adaptive. The limits above are then not "
                        "applied; a step that breaks health.max_courant_number stops the run with exit code 3."),
              number<S>("min_dt_s", &S::min_dt_s, "s", bounds::ge(0),
                        "Smallest adaptive step; an automatic step below it (before clipping to output times) stops "
                        "the run with exit code 3 (the step collapsed). 0: no limit."),
              integer<S>("max_retries", &S::max_retries, bounds::ge_le(0, 30),
                         "Adaptive step only: a step that fails a health check (or whose coupling sub-iterations do "
                         "not converge) is redone from the last good state with a smaller step, at most this many "
                         "times before the run stops with exit code 3 (docs/reliability.md). 0: no retry."),
              number<S>("retry_factor", &S::retry_factor, "", bounds::gt_lt(0, 1),
                        "Each retry takes retry_factor times the step that was rejected."),
              number<S>("retry_growth_factor", &S::retry_growth_factor, "", bounds::ge_le(1, 10),
                        "After a retried step the step is capped at the accepted one; the cap grows by this factor "
                        "per accepted step until the automatic limits are the smaller again (1: stays capped)."),
          }};
}

TableSchema<MpsSpec> mps_keys() {
  using S = MpsSpec;
  return {"mps", "MPS kernel: weight function and influence radii (shared by fluid and solid).",
          {
              choice<S>("weight", &S::weight, {{"koshizuka_oka", WeightFunction::KoshizukaOka}, {"lee", WeightFunction::Lee}},
                             "Weight function: koshizuka_oka w = re/r - 1 (Koshizuka & Oka 1996) or lee "
                             "(non-singular, Lee et al. 2011)."),
              number<S>("re_number_density_l0", &S::re_number_density_l0, "l0", fluid_ranges::kernel_radius_l0,
                        "Influence radius of the particle number density and free-surface detection, in units of l0."),
              number<S>("re_gradient_l0", &S::re_gradient_l0, "l0", fluid_ranges::kernel_radius_l0,
                        "Influence radius of the gradient operator, in units of l0."),
              number<S>("re_laplacian_l0", &S::re_laplacian_l0, "l0", fluid_ranges::kernel_radius_l0,
                        "Influence radius of the Laplacian operator, in units of l0."),
          }};
}

// Fluid developers: add [fluid] keys here, one line each (and the field in FluidSpec).
TableSchema<FluidSpec> fluid_keys() {
  using S = FluidSpec;
  return {"fluid", "Fluid model (projection MPS, docs/fluid.md). The table's presence switches the fluid step on; without it there is none.",
          {
              number<S>("density_kg_m3", &S::density_kg_m3, "kg/m^3", fluid_ranges::density_kg_m3,
                        "Reference density rho0 of the fluid."),
              number<S>("kinematic_viscosity_m2_s", &S::kinematic_viscosity_m2_s, "m^2/s", fluid_ranges::kinematic_viscosity_m2_s,
                        "Kinematic viscosity nu (water at 20 C: 1e-6); 0 switches the viscous term off."),
              choice<S>("pressure_model", &S::pressure_model,
                        {{"projection", PressureModel::Projection},
                         {"weakly_compressible", PressureModel::WeaklyCompressible}},
                        "How the pressure is found: projection (pressure Poisson equation, implicit) or "
                        "weakly_compressible (number-density continuity + Tait equation of state, explicit; needs "
                        "sound_speed_m_s)."),
              number<S>("sound_speed_m_s", &S::sound_speed_m_s, "m/s", fluid_ranges::sound_speed_m_s,
                        "Weakly compressible model: speed of sound c0 of the equation of state, at least 10 x the "
                        "largest flow speed (required by that model)."),
              number<S>("eos_exponent", &S::eos_exponent, "", fluid_ranges::eos_exponent,
                        "Weakly compressible model: gamma of Tait's equation p = (rho c0^2/gamma)((n/n0)^gamma - 1); "
                        "1 is the linear law."),
              number<S>("number_density_diffusion", &S::number_density_diffusion, "", fluid_ranges::number_density_diffusion,
                        "Weakly compressible model: delta of the diffusive term delta c0 l0 <lap n> of the "
                        "number-density continuity equation (delta-SPH analogue); 0 switches it off."),
              number<S>("artificial_viscosity", &S::artificial_viscosity, "", fluid_ranges::artificial_viscosity,
                        "Weakly compressible model: alpha of the artificial viscosity nu = alpha c0 l0 / (2 (d + 2)) "
                        "(Monaghan 1992) that damps the acoustic noise; 0 switches it off."),
              boolean<S>("free_surface_dirichlet", &S::free_surface_dirichlet,
                         "Weakly compressible model: the free-surface particles (found as for the projection model) "
                         "hold p = 0 and n = n0, the Dirichlet condition of Koshizuka & Oka (1996); false lets n "
                         "evolve there too (the surface pressure then drifts: docs/fluid.md §15)."),
              boolean<S>("continuity_at_start_of_step", &S::continuity_at_start_of_step,
                         "Weakly compressible model: the continuity rate Dn/Dt from the start-of-step positions and "
                         "velocities (symplectic Euler: fluid at rest next to a wall stays at rest); false takes the "
                         "predicted ones (with gravity, before the pressure), which lifts a still column off its "
                         "floor at |g| dt (docs/fluid.md §15)."),
              boolean<S>("hydrostatic_initial_pressure", &S::hydrostatic_initial_pressure,
                         "Start from the hydrostatic pressure (warm start of the first pressure solve)."),
              choice<S>("laplacian", &S::laplacian,
                        {{"standard", LaplacianForm::Standard}, {"hl", LaplacianForm::HigherOrder}},
                        "PPE Laplacian: standard (Koshizuka & Oka 1996) or hl (Khayyer & Gotoh 2010)."),
              choice<S>("source", &S::source, {{"mixed", PpeSource::Mixed}, {"hs_ecs", PpeSource::HsEcs}},
                        "PPE source: mixed (Tanaka & Masunaga 2010) or hs_ecs (Khayyer & Gotoh 2009/2011)."),
              number<S>("mixed_source_gamma", &S::mixed_source_gamma, "", fluid_ranges::mixed_source_gamma,
                        "gamma: weight of the number-density part of the mixed source."),
              number<S>("compressibility_1_pa", &S::compressibility_1_pa, "1/Pa", fluid_ranges::compressibility_1_pa,
                        "alpha_c: quasi-compressibility diagonal -alpha_c rho/dt^2 of the PPE."),
              choice<S>("compressibility_form", &S::compressibility_form,
                        {{"absolute", CompressibilityForm::Absolute}, {"incremental", CompressibilityForm::Incremental}},
                        "How alpha_c enters: absolute -alpha_c rho/dt^2 p (Ikeda et al. 2001; screens impulsive "
                        "pressure over c dt) or incremental -alpha_c rho/dt^2 (p - p^n) (compressible continuity; "
                        "for slamming, with alpha_c = 1/(rho c^2))."),
              number<S>("ppe_relative_tolerance", &S::ppe_relative_tolerance, "", fluid_ranges::ppe_relative_tolerance,
                        "PPE convergence: relative residual |b - A p| / |b|."),
              integer<S>("ppe_max_iterations", &S::ppe_max_iterations, fluid_ranges::ppe_max_iterations,
                         "Safety limit of CG iterations; reaching it is a non-convergence (exit code 3)."),
              choice<S>("preconditioner", &S::preconditioner,
                        {{"jacobi", PpePreconditioner::Jacobi},
                         {"ic", PpePreconditioner::IncompleteCholesky},
                         {"amg", PpePreconditioner::BoomerAmg}},
                        "PPE preconditioner: jacobi, ic (incomplete Cholesky) or amg (hypre BoomerAMG V-cycle)."),
              choice<S>("ppe_amg_coarsening", &S::amg_coarsening,
                        {{"auto", AmgCoarsening::Auto},
                         {"falgout", AmgCoarsening::Falgout},
                         {"hmis", AmgCoarsening::Hmis},
                         {"pmis", AmgCoarsening::Pmis},
                         {"hmis_aggressive", AmgCoarsening::HmisAggressive}},
                        "BoomerAMG coarsening (preconditioner = amg): auto (falgout in 2D, hmis_aggressive in 3D: "
                        "the measured fastest), falgout (classical interpolation), hmis or pmis (extended+i "
                        "interpolation; sparser coarse grids), hmis_aggressive (hmis with one aggressive level)."),
              number<S>("ppe_amg_strong_threshold", &S::amg_strong_threshold, "", fluid_ranges::amg_strong_threshold,
                        "BoomerAMG strength of connection theta (preconditioner = amg)."),
              boolean<S>("clamp_negative_pressure", &S::clamp_negative_pressure,
                         "Set negative pressures to 0 after the solve."),
              number<S>("surface_number_density_ratio", &S::surface_number_density_ratio, "", fluid_ranges::surface_number_density_ratio,
                        "beta: free-surface candidate when n* < beta n0."),
              choice<S>("surface_confirmation", &S::surface_confirmation,
                        {{"neighbor_count", SurfaceConfirmation::NeighborCount},
                         {"npcd", SurfaceConfirmation::CentroidDeviation},
                         {"none", SurfaceConfirmation::None}},
                        "Second surface test: neighbour count (Lee et al. 2011), npcd, or none."),
              number<S>("surface_neighbor_ratio", &S::surface_neighbor_ratio, "", fluid_ranges::surface_neighbor_ratio,
                        "Surface confirmed when N_i < ratio N0."),
              number<S>("surface_centroid_deviation_l0", &S::surface_centroid_deviation_l0, "", fluid_ranges::surface_centroid_deviation_l0,
                        "NPCD: surface confirmed when the neighbour centroid deviates by more than this times l0."),
              integer<S>("isolated_neighbor_count", &S::isolated_neighbor_count, fluid_ranges::isolated_neighbor_count,
                         "Fluid particles with fewer neighbours are isolated: no PPE row, ballistic motion."),
              boolean<S>("collision", &S::collision, "Pairwise collision model (Lee et al. 2011)."),
              number<S>("collision_distance_l0", &S::collision_distance_l0, "", fluid_ranges::collision_distance_l0,
                        "Pairs closer than this times l0 that approach each other collide."),
              number<S>("collision_coefficient", &S::collision_coefficient, "", fluid_ranges::collision_coefficient,
                        "Fraction of the normal approach velocity a colliding pair loses."),
              boolean<S>("collision_with_boundaries", &S::collision_with_boundaries,
                         "Fluid particles also collide with wall, dummy and solid particles."),
              boolean<S>("dynamic_stabilisation", &S::dynamic_stabilisation,
                         "Dynamic stabilisation (Tsuruta et al. 2013): push apart pairs closer than the distance below."),
              number<S>("dynamic_stabilisation_distance_l0", &S::dynamic_stabilisation_distance_l0, "l0",
                        fluid_ranges::dynamic_stabilisation_distance_l0,
                        "Dynamic stabilisation acts on pairs closer than this times l0."),
              choice<S>("pressure_gradient", &S::gradient,
                        {{"cmps", PressureGradientForm::Antisymmetric},
                         {"symmetric_sum", PressureGradientForm::SymmetricSum},
                         {"original", PressureGradientForm::Original},
                         {"gc", PressureGradientForm::Corrected}},
                        "Corrector pressure gradient: gc (gradient correction, exact for linear p), symmetric_sum "
                        "(p_i + p_j, momentum-conserving), original, cmps."),
              number<S>("gc_min_rcond", &S::gc_min_rcond, "", fluid_ranges::gc_min_rcond,
                        "GC falls back to the plain gradient where the corrective matrix is worse conditioned."),
              // Optional terms of the predictor (src/fluid/fluid_terms.hpp), bound to FluidSpec::terms.
              number<S>("sponge_rate_1_s", [](auto& f) -> auto& { return f.terms.sponge_layer.rate_1_s; }, "1/s",
                        sponge_layer_ranges::rate_1_s,
                        "Sponge layer (velocity damping zone, src/fluid/sponge_layer.hpp): largest relaxation rate "
                        "c_max of du/dt = -c u, reached at sponge_end_m; 0 switches it off."),
              choice<S>("sponge_axis", [](auto& f) -> auto& { return f.terms.sponge_layer.axis; },
                        {{"x", 0}, {"y", 1}, {"z", 2}}, "Sponge layer: the axis along which the band lies."),
              number<S>("sponge_start_m", [](auto& f) -> auto& { return f.terms.sponge_layer.start_m; }, "m",
                        bounds::any(), "Sponge layer: inner edge of the band, where c = 0."),
              number<S>("sponge_end_m", [](auto& f) -> auto& { return f.terms.sponge_layer.end_m; }, "m",
                        bounds::any(),
                        "Sponge layer: outer edge of the band, where c = c_max (and beyond); c = c_max s^2 between, "
                        "s the fraction of the band crossed; equal to sponge_start_m: no ramp, c = c_max from there on."),
          }};
}

// Solid developers: add [solid] keys here, one line each (and the field in SolidParams / SolidSpec).
TableSchema<SolidSpec> solid_keys() {
  using S = SolidSpec;
  return {"solid", "Elastic solid model (total-Lagrangian St Venant-Kirchhoff, docs/solid.md); optional, its defaults apply to every solid body.",
          {
              choice<S>("plane_model", &S::plane_model,
                        {{"plane_strain", PlaneModel::PlaneStrain}, {"plane_stress", PlaneModel::PlaneStress}},
                        "2D closure: plane_strain (a section of a long body) or plane_stress (a thin plate in its plane).")
                  .only_in_dimension(2),
              number<S>("hourglass_coefficient", &S::hourglass_coefficient, "", solid_ranges::hourglass_coefficient,
                        "alpha of the hourglass-control potential (Kondo et al. 2010); 0 switches it off."),
              number<S>("time_step_safety", &S::time_step_safety, "", solid_ranges::time_step_safety,
                        "C_s in dt_s = C_s l0 / (c_p + |v|max); measured stability limit about 1.15 (above it the "
                        "run stops with exit code 3; values up to 10 are accepted for stability studies)."),
              number<S>("fixed_substep_dt_s", &S::fixed_substep_dt_s, "s", solid_ranges::fixed_substep_dt_s,
                        "Fixed solid sub-step dt_s instead of the automatic one; 0: automatic. A sub-step that breaks "
                        "health.max_solid_step_ratio stops the run with exit code 3."),
              number<S>("influence_radius_l0", &S::influence_radius_l0, "l0", solid_ranges::influence_radius_l0,
                        "Radius of the reference neighbourhood of a solid particle, in units of l0."),
              number<S>("damping_1_s", &S::damping_1_s, "1/s", solid_ranges::damping_1_s,
                        "Mass-proportional damping c (force -m c v), for static checks by dynamic relaxation; 0: none."),
          }};
}

// [coupling]: the fluid-solid coupling against the added-mass instability (docs/coupling.md §7).
TableSchema<CouplingSpec> coupling_keys() {
  using S = CouplingSpec;
  return {"coupling", "Fluid-solid coupling (docs/coupling.md): {PPE <-> solid} sub-iterations per fluid step against the added-mass instability of light, soft solids; optional.",
          {
              integer<S>("sub_iterations_max", &S::sub_iterations_max, bounds::ge(1),
                         "Most fluid solves per step: pass k re-does the step with the solid velocity of pass k-1, relaxed; 1: staggered (one PPE per step)."),
              number<S>("tolerance", &S::tolerance, "", bounds::gt(0),
                        "A pass is accepted when RMS |vbar_solid - vbar_fluid| <= tolerance (RMS |vbar_solid| + |g| dt)."),
              number<S>("relaxation", &S::relaxation, "", bounds::gt_le(0, 1),
                        "Relaxation factor of the first correction in a step (Aitken's factor after that)."),
              boolean<S>("aitken", &S::aitken, "Aitken's dynamic relaxation after the first correction; false: the fixed factor above."),
              choice<S>("substep_force", &S::substep_force,
                        {{"hold", SubstepForce::Hold}, {"interpolate", SubstepForce::Interpolate},
                         {"extrapolate", SubstepForce::Extrapolate}},
                        "Coupling force over the solid sub-steps: hold F^{n+1}, interpolate from F^n, or extrapolate (measured: only hold is stable for soft solids)."),
              number<S>("rejection_residual", &S::rejection_residual, "", bounds::gt(0),
                        "A step whose sub-iterations end unconverged (sub_iterations_max passes) with an interface residual "
                        "above this is rejected and retried with a smaller step (time_step.max_retries); with "
                        "sub_iterations_max = 1 no step is rejected."),
              number<S>("step_residual_target", &S::step_residual_target, "", bounds::ge(0),
                        "The coupling's step limit: a step that ends unconverged with an interface residual r above "
                        "this target r* caps the next step at dt max(1/2, r*/r), so that the residual stays below "
                        "rejection_residual; the cap grows back by time_step.retry_growth_factor per step. 0: off."),
          }};
}

// A choice between the alternatives of a std::variant member: each name stands for one alternative
// (default-constructed when chosen). Keys applied after it fill in the chosen alternative.
template <class S, class Ref>
KeySpec<S> alternative_choice(std::string name, Ref ref, std::vector<std::pair<std::string, field_t<S, Ref>>> options,
                              std::string doc) {
  auto k = custom<S>(std::move(name), ValueType::Choice, "", std::move(doc));
  for (const auto& o : options) k.choices.push_back(o.first);
  k.set = [ref, options](S& s, const KeyValue& v) {
    for (const auto& o : options)
      if (o.first == std::get<std::string>(v) && std::invoke(ref, s).index() != o.second.index())
        std::invoke(ref, s) = o.second;
  };
  k.get = [ref, options](const S& s, int) {
    for (const auto& o : options)
      if (o.second.index() == std::invoke(ref, s).index()) return KeyValue{o.first};
    return KeyValue{std::string("?")};
  };
  return k;
}

// [material.NAME]: the law first (it picks the alternative of MaterialLaw the keys after it fill
// in). Every law has the small-strain constants E and nu (solid/material_laws.hpp); a law with more
// parameters adds its keys here with .only_when("law", {"its_name"}).
TableSchema<MaterialSpec> material_keys() {
  using S = MaterialSpec;
  auto law = [](auto& m) -> auto& { return m.material.law; };
  auto youngs = [](auto& m) -> auto& {
    return std::visit([](auto& l) -> auto& { return l.youngs_modulus_pa; }, m.material.law);
  };
  auto poisson = [](auto& m) -> auto& {
    return std::visit([](auto& l) -> auto& { return l.poisson_ratio; }, m.material.law);
  };
  auto density = [](auto& m) -> auto& { return m.material.density_kg_m3; };
  return {"material", "A named elastic solid material (law, constants, density), referenced by body.material.",
          {
              alternative_choice<S>("law", law,
                                    {{"st_venant_kirchhoff", StVenantKirchhoff{}}, {"neo_hookean", NeoHookean{}}},
                                    "Material law (docs/solid.md §3): st_venant_kirchhoff (S = lambda tr(E) I + 2 mu "
                                    "E) or neo_hookean (compressible, Bonet & Wood §6.4.3; 3D and 2D plane strain "
                                    "only).")
                  .omit_when_default(),
              number<S>("youngs_modulus_pa", youngs, "Pa", material_ranges::youngs_modulus_pa,
                        "Young's modulus E (small strain).")
                  .require(),
              number<S>("poisson_ratio", poisson, "", material_ranges::poisson_ratio,
                        "Poisson's ratio nu (small strain).")
                  .require(),
              number<S>("density_kg_m3", density, "kg/m^3", material_ranges::density_kg_m3, "Density rho of the solid.")
                  .require(),
          }};
}

TableSchema<BodySpec> body_keys() {
  using S = BodySpec;
  auto shape_min = [](auto& b) -> auto& { return b.shape.min_m; };
  auto shape_max = [](auto& b) -> auto& { return b.shape.max_m; };
  // z extent of an extruded polygon: two numbers stored in min_m[2] and max_m[2].
  auto z_range = custom<S>("z_range_m", ValueType::Vector, "m",
                                        "The polygon outline is extruded over z in [z0, z1].");
  z_range.components = 2;
  z_range.set = [](S& b, const KeyValue& v) {
    const auto& c = std::get<std::vector<Real>>(v);
    b.shape.min_m[2] = c.at(0);
    b.shape.max_m[2] = c.at(1);
  };
  z_range.get = [](const S& b, int) { return KeyValue{std::vector<Real>{b.shape.min_m[2], b.shape.max_m[2]}}; };

  return {"body", "One body: a block of fluid, an elastic solid or a rigid wall, laid out on the l0 lattice.",
          {
              text<S>("name", &S::name, "Unique name of the body.").require(),
              choice<S>("kind", &S::kind, {{"fluid", BodyKind::Fluid}, {"solid", BodyKind::Solid}, {"wall", BodyKind::Wall}},
                        "What the body is made of: fluid particles, elastic solid particles, or rigid wall particles.")
                  .require(),
              choice<S>("shape", [](auto& b) -> auto& { return b.shape.type; },
                        {{"box", ShapeSpec::Type::Box}, {"polygon", ShapeSpec::Type::Polygon}, {"tank", ShapeSpec::Type::Tank},
                         {"wedge", ShapeSpec::Type::Wedge}, {"cylinder", ShapeSpec::Type::Cylinder},
                         {"sphere", ShapeSpec::Type::Sphere}, {"stl", ShapeSpec::Type::Stl}},
                        "Geometry: an axis-aligned box, a polygon (extruded in 3D), a tank (walls around a box; "
                        "kind must be wall), a wedge (two flat panels, keel down, each on a lattice that follows "
                        "its slope), a cylinder (in 2D a disk), a sphere (3D) or a closed triangulated surface from "
                        "an STL file (3D).")
                  .require(),
              vector<S>("center_m", [](auto& b) -> auto& { return b.shape.center_m; }, "m",
                        "Cylinder or sphere: its centre (a cylinder's: the middle of its axis).")
                  .require()
                  .only_when("shape", {"cylinder", "sphere"}),
              number<S>("radius_m", [](auto& b) -> auto& { return b.shape.radius_m; }, "m", bounds::gt(0),
                        "Cylinder or sphere: its radius.")
                  .require()
                  .only_when("shape", {"cylinder", "sphere"}),
              choice<S>("axis", [](auto& b) -> auto& { return b.shape.axis; }, {{"x", 0}, {"y", 1}, {"z", 2}},
                        "Cylinder: the coordinate axis its axis is parallel to.")
                  .require()
                  .only_when("shape", {"cylinder"})
                  .only_in_dimension(3),
              number<S>("length_m", [](auto& b) -> auto& { return b.shape.length_m; }, "m", bounds::gt(0),
                        "Cylinder: its length along the axis (flat ends at center -+ length/2).")
                  .require()
                  .only_when("shape", {"cylinder"})
                  .only_in_dimension(3),
              text<S>("file", [](auto& b) -> auto& { return b.shape.file; },
                      "STL: path of a closed triangulated surface (binary or ASCII STL), relative to the scene "
                      "file's folder; triangles counter-clockwise seen from outside (outward normals).")
                  .require()
                  .only_when("shape", {"stl"}),
              choice<S>("units", [](auto& b) -> auto& { return b.shape.scale; },
                        {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}},
                        "STL: the length unit of the file's coordinates (STL files carry none; CAD tools often "
                        "write millimetres); each vertex v becomes v [units] in metres + translate_m.")
                  .only_when("shape", {"stl"}),
              vector<S>("translate_m", [](auto& b) -> auto& { return b.shape.translate_m; }, "m",
                        "STL: shift added to every vertex after its conversion to metres.")
                  .only_when("shape", {"stl"}),
              vector<S>("keel_m", [](auto& b) -> auto& { return b.shape.keel_m; }, "m",
                        "Wedge: the keel (apex) point of the bottom surface.")
                  .require()
                  .only_when("shape", {"wedge"}),
              number<S>("deadrise_deg", [](auto& b) -> auto& { return b.shape.deadrise_deg; }, "deg",
                        bounds::ge_lt(0, 80), "Wedge: deadrise angle beta between each panel and the horizontal.")
                  .require()
                  .only_when("shape", {"wedge"}),
              number<S>("half_span_m", [](auto& b) -> auto& { return b.shape.half_span_m; }, "m", bounds::gt(0),
                        "Wedge: horizontal distance from the keel to each chine.")
                  .require()
                  .only_when("shape", {"wedge"}),
              number<S>("thickness_m", [](auto& b) -> auto& { return b.shape.thickness_m; }, "m", bounds::gt(0),
                        "Wedge: panel thickness normal to the panel (a whole number of particle spacings).")
                  .require()
                  .only_when("shape", {"wedge"}),
              text_choice<S>("panels", &S::panels, {"both", "right"},
                             "Wedge: both panels, or only the right one (x > keel_x: the half of a scene symmetric "
                             "about x = keel_x, with a rigid wall on that plane).")
                  .only_when("shape", {"wedge"}),
              vector<S>("min_m", shape_min, "m", "Lower corner of the box (for a tank: of its inner, fluid side).")
                  .require()
                  .only_when("shape", {"box", "tank"}),
              vector<S>("max_m", shape_max, "m", "Upper corner of the box (for a tank: of its inner, fluid side).")
                  .require()
                  .only_when("shape", {"box", "tank"}),
              point_list<S>("vertices_m", [](auto& b) -> auto& { return b.shape.vertices_m; }, "m", 3, 2,
                            "Outline of the polygon in the x-y plane, vertices in order (either orientation), "
                            "not self-intersecting.")
                  .require()
                  .only_when("shape", {"polygon"}),
              z_range.require().only_when("shape", {"polygon", "wedge"}).only_in_dimension(3),
              boolean<S>("open_top", [](auto& b) -> auto& { return b.shape.open_top; },
                         "No wall on the top (max side of the last axis) of the tank.")
                  .only_when("shape", {"tank"}),
              integer<S>("wall_layers", [](auto& b) -> auto& { return b.shape.wall_layers; }, bounds::ge(1),
                         "Layers of wall particles (pressure unknowns) on the surface of a wall body: around a "
                         "tank's inner box, or the outer layers of a wall box or polygon (the rest of it is dummy "
                         "particles).")
                  .only_when("kind", {"wall"}),
              integer<S>("dummy_layers", [](auto& b) -> auto& { return b.shape.dummy_layers; }, bounds::ge(0),
                         "Layers of dummy particles outside the wall layers (count in number density only).")
                  .only_when("shape", {"tank"}),
              vector<S>("velocity_m_s", &S::velocity_m_s, "m/s", "Initial velocity of every particle of the body."),
              text<S>("material", &S::material,
                      "Solid material: a built-in preset (aluminium, mild_steel, tin, rubber) or the NAME of a "
                      "[material.NAME] table.")
                  .require()
                  .only_when("kind", {"solid"}),
              choice<S>("motion", &S::motion,
                        {{"free", BodyMotion::Free}, {"prescribed", BodyMotion::Prescribed}, {"fixed", BodyMotion::Fixed},
                         {"rigid", BodyMotion::Rigid}},
                        "Solid: free (elastic), rigid (a free rigid body: Newton-Euler motion under the fluid force, "
                        "gravity and the pair terms, mass and inertia from its particles and material density, "
                        "docs/rigid_bodies.md), prescribed (rigid, every particle moves with velocity_m_s plus "
                        "the motion_law for the whole run: a moving wall or a wavemaker) or fixed (rigid and held in place: a fixed obstacle whose fluid force the coupling "
                        "and the force probes give); no elastic forces are computed for prescribed and fixed bodies, "
                        "the material only sets the mass.")
                  .only_when("kind", {"solid"}),
              boolean<S>("contact", &S::contact,
                         "Solid or wall body: takes part in contact with the other bodies that do ([contact], "
                         "docs/rigid_bodies.md); a free rigid or elastic body feels it, a wall or a fixed or "
                         "prescribed body is a kinematic partner.")
                  .only_when("kind", {"solid", "wall"}),
              choice_list<S>("rigid_locked", &S::rigid_locked, {"x", "y", "z", "rotation"},
                             "Free rigid body: the degrees of freedom held, e.g. [\"x\", \"rotation\"] for a body "
                             "that only heaves: a listed axis keeps its velocity component 0, rotation keeps the "
                             "initial orientation (the constraint's force and torque are whatever holds it; they do no "
                             "work). [] (none) by default.")
                  .only_when("motion", {"rigid"}),
              number<S>("spring_stiffness_n_m", &S::spring_stiffness_n_m, "N/m", bounds::ge(0),
                        "Free rigid body: stiffness k of a linear spring from the body's centre to its initial "
                        "position along spring_axis (2D: per metre of span, N/m per m): the force -(k s + c ds/dt) "
                        "on the centre, s the displacement along the axis (a structure on a force transducer; "
                        "docs/rigid_bodies.md). 0: none.")
                  .only_when("motion", {"rigid"}),
              number<S>("spring_damping_n_s_m", &S::spring_damping_n_s_m, "N s/m", bounds::ge(0),
                        "Free rigid body: damping c of the spring-damper (2D: per metre of span). 0: none.")
                  .only_when("motion", {"rigid"}),
              vector<S>("spring_axis", &S::spring_axis, "",
                        "Free rigid body: the direction of the spring-damper (normalised; required with a "
                        "spring).")
                  .only_when("motion", {"rigid"}),
              number<S>("rigid_mass_kg", &S::rigid_mass_kg, "kg", bounds::ge(0),
                        "Free rigid body: its mass (2D: per metre of span, kg/m) instead of its particles' (e.g. a "
                        "hollow container modelled as a solid block); the inertia is scaled with it unless "
                        "rigid_inertia_kg_m2 is given. 0: from the particles and the material's density.")
                  .only_when("motion", {"rigid"}),
              vector<S>("rigid_inertia_kg_m2", &S::rigid_inertia_kg_m2, "kg m^2",
                        "Free rigid body: the moments of inertia about its centre of mass (2D: the first component, "
                        "per metre of span; 3D: about x, y and z of the reference frame, the products 0). Zeros: from "
                        "the particles (scaled by rigid_mass_kg).")
                  .only_when("motion", {"rigid"}),
              text_choice<S>("joint", &S::joint, {"none", "hinge", "slider"},
                             "Free rigid body: a joint to the ground (docs/rigid_bodies.md, \"Joints\"): hinge (the "
                             "body turns about joint_axis through joint_point_m; in 2D about z) or slider (it "
                             "translates along joint_axis without turning; a spring_* spring-damper acts along "
                             "spring_axis). Exact: no drift. Not with rigid_locked.")
                  .only_when("motion", {"rigid"})
                  .omit_when_default(),
              vector<S>("joint_point_m", &S::joint_point_m, "m", "Hinge: the pivot (fixed), a point of the body at t = 0.")
                  .require()
                  .only_when("joint", {"hinge"}),
              vector<S>("joint_axis", &S::joint_axis, "",
                        "Hinge (3D) and slider: the fixed direction of the axis (normalised); the 2D hinge turns about z.")
                  .only_when("joint", {"hinge", "slider"}),
              number<S>("joint_stiffness_n_m_rad", &S::joint_stiffness_n_m_rad, "N m/rad", bounds::ge(0),
                        "Hinge: stiffness of a rotational spring that holds the initial angle (2D: per metre of span). 0: none.")
                  .only_when("joint", {"hinge"}),
              number<S>("joint_damping_n_m_s_rad", &S::joint_damping_n_m_s_rad, "N m s/rad", bounds::ge(0),
                        "Hinge: rotational damping (2D: per metre of span). 0: none.")
                  .only_when("joint", {"hinge"}),
              text_choice<S>("motion_law", [](auto& b) -> auto& { return b.motion_law.law; },
                             {"constant", "solitary_piston", "regular_piston", "table"},
                             "Prescribed motion: the translation s(t) along motion_axis added to velocity_m_s: "
                             "constant (none), solitary_piston (Goring 1978: a piston wavemaker making a solitary "
                             "wave), regular_piston (first-order regular waves, stroke from the Biesel transfer "
                             "function, ramped in) or table (s(t) from the CSV motion_file).")
                  .only_when("motion", {"prescribed"})
                  .omit_when_default(),
              vector<S>("motion_axis", [](auto& b) -> auto& { return b.motion_law.axis; }, "",
                        "Prescribed motion law: the direction of the translation s(t) (normalised; a piston "
                        "wavemaker moves along +x).")
                  .only_when("motion_law", {"solitary_piston", "regular_piston", "table"}),
              number<S>("wave_height_m", [](auto& b) -> auto& { return b.motion_law.wave_height_m; }, "m",
                        bounds::gt(0), "Piston wavemaker: the target wave height H.")
                  .require()
                  .only_when("motion_law", {"solitary_piston", "regular_piston"}),
              number<S>("water_depth_m", [](auto& b) -> auto& { return b.motion_law.water_depth_m; }, "m",
                        bounds::gt(0), "Piston wavemaker: the still-water depth h at the piston.")
                  .require()
                  .only_when("motion_law", {"solitary_piston", "regular_piston"}),
              number<S>("wave_period_s", [](auto& b) -> auto& { return b.motion_law.wave_period_s; }, "s",
                        bounds::gt(0), "Regular waves: the period T (the wavenumber from omega^2 = g k tanh(k h)).")
                  .require()
                  .only_when("motion_law", {"regular_piston"}),
              number<S>("ramp_periods", [](auto& b) -> auto& { return b.motion_law.ramp_periods; }, "",
                        bounds::ge(0), "Regular waves: the stroke is ramped in with a half cosine over this many "
                        "periods (0: at once, with a start-up transient).")
                  .only_when("motion_law", {"regular_piston"}),
              number<S>("motion_start_s", [](auto& b) -> auto& { return b.motion_law.start_time_s; }, "s",
                        bounds::ge(0), "Prescribed motion law: the time at which the law starts (s = 0 before).")
                  .only_when("motion_law", {"solitary_piston", "regular_piston", "table"}),
              text<S>("motion_file", [](auto& b) -> auto& { return b.motion_law.file; },
                      "Motion table: CSV file (relative to the scene file's folder) with a header line and rows "
                      "time_s, displacement_m (times increasing, at least two rows); s(t) is linear between rows "
                      "and constant after the last.")
                  .require()
                  .only_when("motion_law", {"table"}),
              text_choice<S>("initial_velocity", &S::initial_velocity, {"uniform", "cantilever_mode1"},
                             "Initial velocity field added to velocity_m_s: uniform (none) or cantilever_mode1 (solid: "
                             "first bending mode of a cantilever along x, transverse velocity along y; Gray et al. 2001).")
                  .only_when("kind", {"solid"}),
              number<S>("mode_clamp_x_m", &S::mode_clamp_x_m, "m", bounds::any(),
                        "x of the clamp face of the cantilever mode (zero velocity for x <= it).")
                  .require()
                  .only_when("initial_velocity", {"cantilever_mode1"}),
              number<S>("mode_length_m", &S::mode_length_m, "m", bounds::gt(0), "Free length L of the cantilever mode.")
                  .require()
                  .only_when("initial_velocity", {"cantilever_mode1"}),
              number<S>("mode_tip_velocity_m_s", &S::mode_tip_velocity_m_s, "m/s", bounds::any(),
                        "Transverse (y) velocity of the cantilever tip, V_f c0 in Gray et al. (2001).")
                  .require()
                  .only_when("initial_velocity", {"cantilever_mode1"}),
              boolean<S>("fill_around", &S::fill_around,
                         "Fluid: fill the body's region except where a solid or wall body is: the fluid may overlap "
                         "them (their particles take the lattice points), e.g. water around a half-immersed "
                         "cylinder; false: bodies must not overlap.")
                  .only_when("kind", {"fluid"}),
              number<S>("perturbation_l0", &S::perturbation_l0, "l0", bounds::ge_lt(0, 0.5),
                        "Fluid and solid bodies: displace every particle by an independent uniform amount in "
                        "[-a, a] l0 per coordinate (fixed seed per body: reproducible), to test the method on a "
                        "disordered start; 0: the regular lattice.")
                  .only_when("kind", {"fluid", "solid"}),
          }};
}

TableSchema<ProbeSpec> probe_keys() {
  using S = ProbeSpec;
  return {"probe", "A point where a quantity is sampled into probes.csv.",
          {
              text<S>("name", &S::name, "Unique column name in probes.csv.").require(),
              // The probe kinds: each name is a class of src/run/probe_kinds/ in probe_kind_table.cpp.
              text_choice<S>("quantity", &S::quantity,
                             {"pressure", "velocity", "displacement", "force", "front_x", "deflection", "strain",
                              "max_pressure", "impulse", "kinetic_energy", "water_height", "wave_gauge", "rigid_body"},
                             "Sampled quantity: pressure [Pa] (mean over fluid and wall particles within radius_m), "
                             "velocity [m/s] (mean fluid velocity, one column per component: NAME_x, NAME_y, NAME_z), "
                             "front_x [m] (largest x of fluid particles whose height is within radius_m of the probe's: "
                             "a surge front), force [N/m in 2D, N in 3D] (fluid pressure force on the body named by "
                             "probe.body, one column per component), displacement [m] (mean x - X of the solid particles whose "
                             "reference position lies within radius_m, one column per component), deflection [m] "
                             "((mean displacement - rigid_velocity_m_s t) . direction there: one column), strain [-] "
                             "(Green-Lagrange strain direction . E . direction, mean over the same particles), "
                             "max_pressure [Pa] (largest pressure over the wetted surface of probe.body: each of its PPE "
                             "particles averaged with its wetted neighbours within radius_m), impulse [N s/m in 2D] "
                             "(time integral of the force on probe.body over every step, one column per component), "
                             "kinetic_energy [J/m in 2D, J in 3D] (sum of m |u|^2 / 2 over the whole fluid, m = rho "
                             "l0^d; position_m and radius_m are not used), water_height [m] (a wave gauge: the top of "
                             "the continuous water column over the probe point, horizontally within radius_m, "
                             "counted up from the probe's height with gaps of at most 2 l0, plus l0/2; spray above "
                             "a gap does not count; 0 when dry), wave_gauge [m] (the same height from the particles' volume: "
                             "the probe's height plus the sum of l0^d W over that continuous column, W a Hann window "
                             "over the horizontal axes of half-width max(2, round(radius_m / l0)) l0 with integral 1: "
                             "exact on the lattice, and smooth in time where water_height moves in steps of l0), rigid_body (the "
                             "motion of the solid body probe.body as a whole, from its particles: centre NAME_x, NAME_y[, "
                             "NAME_z] [m], orientation NAME_angle [rad] in 2D or the rotation vector NAME_rot_x, _y, _z "
                             "in 3D, velocity NAME_vx, NAME_vy[, NAME_vz] [m/s], angular velocity NAME_omega [rad/s] (3D: "
                             "NAME_omega_x, _y, _z) and the fluid torque about the centre NAME_torque [N m/m] (3D: "
                             "NAME_torque_x, _y, _z [N m]); position_m and radius_m are not used).")
                  .require(),
              vector<S>("position_m", &S::position_m, "m", "Probe point (inside the domain).").require(),
              number<S>("radius_m", &S::radius_m, "m", bounds::ge(0),
                        "Averaging radius (front_x: half-height of the band; water_height: horizontal radius of "
                        "the gauge; wave_gauge: the window's half-width, rounded to a whole number >= 2 of l0); 0 "
                        "means 1.5 l0."),
              text<S>("body", &S::body,
                      "force, impulse, max_pressure (required): the wall or solid body the fluid pushes on; rigid_body "
                      "(required): the solid body whose motion it records; pressure "
                      "(optional): a solid body the probe is attached to, position_m then being a reference (t = 0) "
                      "position on it that moves with the body; displacement, deflection, strain (optional): only "
                      "particles of this solid body count.")
                  .only_when("quantity", {"force", "impulse", "max_pressure", "pressure", "displacement", "deflection", "strain",
                                          "rigid_body"}),
              vector<S>("direction", &S::direction, "", "deflection, strain: the direction (any non-zero length; it is normalised).")
                  .require()
                  .only_when("quantity", {"deflection", "strain"}),
              text_choice<S>("mirror", &S::mirror, {"none", "x"},
                             "force, impulse: x when the body is the half of a body mirror-symmetric about a plane "
                             "x = const (a symmetric scene modelled by its half, with a rigid free-slip wall on the "
                             "plane): the probe reports the whole body, x component 0 and the others doubled.")
                  .only_when("quantity", {"force", "impulse"}),
              vector<S>("rigid_velocity_m_s", &S::rigid_velocity_m_s, "m/s",
                        "deflection: velocity of the rigid-body motion subtracted from the displacement.")
                  .only_when("quantity", {"deflection"}),
          }};
}

TableSchema<ConstraintSpec> constraint_keys() {
  using S = ConstraintSpec;
  using T = ConstraintSpec::Type;
  return {"constraint", "A boundary condition on the particles of a solid body whose reference position lies in a box.",
          {
              text<S>("body", &S::body, "Name of the solid body.").require(),
              choice<S>("type", &S::type, {{"clamped", T::Clamped}, {"prescribed_velocity", T::PrescribedVelocity}},
                        "clamped (x held at the reference position, v = 0) or prescribed_velocity (v = velocity_m_s).")
                  .require(),
              vector<S>("min_m", &S::min_m, "m", "Lower corner of the region (reference positions, inclusive).").require(),
              vector<S>("max_m", &S::max_m, "m", "Upper corner of the region (inclusive).").require(),
              vector<S>("velocity_m_s", &S::velocity_m_s, "m/s", "Velocity of the particles of the region.")
                  .require()
                  .only_when("type", {"prescribed_velocity"}),
          }};
}

TableSchema<LoadSpec> load_keys() {
  using S = LoadSpec;
  return {"load", "A force on the particles of a solid body whose reference position lies in a box, shared equally among them.",
          {
              text<S>("body", &S::body, "Name of the solid body.").require(),
              vector<S>("min_m", &S::min_m, "m", "Lower corner of the region (reference positions, inclusive).").require(),
              vector<S>("max_m", &S::max_m, "m", "Upper corner of the region (inclusive).").require(),
              vector<S>("force_n", &S::force_n, "N",
                        "Total force on the region (2D: per metre of span, N/m), e.g. a tip load or q times the loaded length.")
                  .require(),
              number<S>("ramp_time_s", &S::ramp_time_s, "s", bounds::ge(0),
                        "The load grows linearly from 0 over this time (0: at once); every load uses the same ramp."),
          }};
}

TableSchema<TetherSpec> tether_keys() {
  using S = TetherSpec;
  return {"tether", "A tension-only elastic line from a point of a free rigid body to a fixed anchor (docs/rigid_bodies.md).",
          {
              text<S>("body", &S::body, "Name of a solid body with motion = \"rigid\".").require(),
              vector<S>("point_m", &S::point_m, "m", "The attachment on the body (a reference position, t = 0).").require(),
              vector<S>("anchor_m", &S::anchor_m, "m", "The fixed end of the tether.").require(),
              number<S>("stiffness_n_m", &S::stiffness_n_m, "N/m", bounds::gt(0),
                        "Axial stiffness k (2D: per metre of span): tension k (L - L0) while stretched, none when slack.")
                  .require(),
              number<S>("damping_n_s_m", &S::damping_n_s_m, "N s/m", bounds::ge(0),
                        "Axial damping c while taut (2D: per metre of span); the tension never turns into a push."),
              number<S>("length_m", &S::length_m, "m", bounds::ge(0),
                        "Unstretched length L0; 0: the distance from the attachment to the anchor at t = 0."),
          }};
}

TableSchema<OutputSpec> output_keys() {
  using S = OutputSpec;
  return {"output", "What is written, and how often.",
          {
              number<S>("interval_s", &S::interval_s, "s", bounds::ge(0),
                        "Simulated time between VTK frames; 0 writes only the first and the last."),
              number<S>("probe_interval_s", &S::probe_interval_s, "s", bounds::ge(0),
                        "Simulated time between probes.csv rows; 0 samples every step."),
              boolean<S>("vtk", &S::vtk, "Write VTK frames."),
              number<S>("checkpoint_interval_s", &S::checkpoint_interval_s, "s", bounds::ge(0),
                        "Simulated time between HDF5 checkpoints; 0 writes one only at the end."),
              integer<S>("checkpoints_kept", &S::checkpoints_kept, bounds::ge(1),
                         "Most checkpoint files kept; older ones are deleted."),
          }};
}

TableSchema<ContactSpec> contact_keys() {
  using S = ContactSpec;
  return {"contact", "Contact between the bodies with contact = true (docs/rigid_bodies.md): Hertz-Mindlin particle pairs "
                     "with restitution damping and Coulomb friction; optional (the defaults below).",
          {
              number<S>("restitution", [](auto& c) -> auto& { return c.params.restitution; }, "", bounds::gt_le(0, 1),
                        "Coefficient of restitution e of a normal impact (Tsuji et al. 1992 damping: the same e at "
                        "every impact speed); 1: elastic."),
              number<S>("friction_coefficient", [](auto& c) -> auto& { return c.params.friction_coefficient; }, "",
                        bounds::ge(0), "Coulomb friction coefficient mu (0: frictionless), with Mindlin's tangential spring "
                                       "(a body at rest on a slope flatter than atan(mu) stays)."),
              number<S>("steps_per_contact", [](auto& c) -> auto& { return c.params.steps_per_contact; }, "",
                        bounds::ge(5), "The solid's step is at most Hertz's contact time of one particle on a plane "
                                       "at the fastest approach over this many."),
              text<S>("wall_material", &S::wall_material,
                      "E and nu of the wall bodies that take part: a preset (aluminium, mild_steel, tin, rubber) or "
                      "the NAME of a [material.NAME] table."),
          }};
}

TableSchema<HealthSpec> health_keys() {
  using S = HealthSpec;
  return {"health", "Blow-up detection (docs/reliability.md): limits checked after every step besides finite values, the "
                    "domain, PPE convergence and det F > 0; breaking one stops the run with exit code 3.",
          {
              number<S>("max_number_density_ratio", &S::max_number_density_ratio, "", bounds::gt(1),
                        "Largest n*/n0 of a fluid particle that is not isolated: above it particles have piled onto "
                        "each other (validated cases stay below 1.4)."),
              number<S>("max_energy_ratio", &S::max_energy_ratio, "", bounds::gt(1),
                        "Largest E(t) / (E(0) + W_in(t)): E the mechanical energy of fluid and solid above the lowest "
                        "point of the domain, W_in the work done by prescribed motion and loads since the start."),
              number<S>("max_solid_step_ratio", &S::max_solid_step_ratio, "", bounds::gt(0),
                        "Largest dt_s (c_p + |v|max) / l0 of a solid sub-step, with |v|max at the end of the step: "
                        "the measured stability limit of the solid integrator is about 1.15 (docs/stability.md)."),
              number<S>("max_courant_number", &S::max_courant_number, "", bounds::gt(0),
                        "Largest dt |u|max / l0 of a fluid particle, with |u|max at the end of the step: a particle "
                        "that moves more than this many l0 in one step outruns the pair terms (the adaptive step "
                        "keeps it near time_step.courant_number)."),
          }};
}

}  // namespace

SceneSchema make_scene_schema() {
  return {simulation_keys(), domain_keys(),  time_step_keys(),  mps_keys(),  fluid_keys(), solid_keys(),
          material_keys(),   body_keys(),    probe_keys(),      constraint_keys(), load_keys(),  tether_keys(), output_keys(),
          coupling_keys(),   contact_keys(), health_keys()};
}

std::vector<MaterialSpec> material_presets() {
  // name, Young's modulus E [Pa], Poisson's ratio nu, density rho [kg/m^3]
  // (St Venant-Kirchhoff)
  return {
      {"aluminium", {StVenantKirchhoff{67.5e9, 0.34}, 2700}},  // aluminium alloy (Antoci et al. 2007 elastic gate)
      {"mild_steel", {StVenantKirchhoff{210e9, 0.303}, 7850}},
      {"tin", {StVenantKirchhoff{50e9, 0.36}, 5769}},
      {"rubber", {StVenantKirchhoff{12e6, 0.4}, 1100}},  // rubber gate (Antoci et al. 2007)
  };
}

// ---- ranges, descriptions, formatting ------------------------------------------------------------------

namespace {
std::string short_number(Real x) {
  // Shortest text that reads back as x, without a forced ".0" (for prose: "> 0", "in (-1, 0.5)").
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}
}  // namespace

std::string describe_expected(ValueType type, const std::string& unit, const NumberRange& range,
                              const std::vector<std::string>& choices, int components, int min_points, int dimension) {
  const std::string u = unit.empty() ? "" : " [" + unit + "]";
  const std::string r = range.str().empty() ? "" : " " + range.str();
  auto count = [&](int n) { return n > 0 ? std::to_string(n) : dimension > 0 ? std::to_string(dimension) : "2 or 3"; };
  auto join_choices = [&](bool quoted) {
    std::string s;
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (i > 0) s += i + 1 == choices.size() ? (choices.size() > 2 ? ", or " : " or ") : ", ";
      s += quoted ? "\"" + choices[i] + "\"" : choices[i];
    }
    return s;
  };
  switch (type) {
    case ValueType::Boolean: return "a boolean (true or false)";
    case ValueType::Integer:
      if (!choices.empty()) return "the integer " + join_choices(false);
      return "an integer" + r;
    case ValueType::Number: return "a number" + r + u;
    case ValueType::String: return "a non-empty string";
    case ValueType::Choice: return "one of " + join_choices(true);
    case ValueType::Vector: return "an array of " + count(components) + " numbers" + u;
    case ValueType::PointList:
      return "an array of at least " + std::to_string(min_points) + " points, each an array of " + count(components) +
             " numbers" + u;
    case ValueType::ChoiceList: return "an array of distinct strings, each one of " + join_choices(true);
  }
  return {};
}

namespace {
std::string toml_real(Real x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = short_number(x);
  if (const auto e = s.find('e'); e != std::string::npos) {
    // to_chars writes "2e-04", "2.1e+11": drop the '+' and the exponent's leading zeros.
    std::string exponent = s.substr(e + 1);
    std::string sign;
    if (exponent[0] == '+' || exponent[0] == '-') {
      if (exponent[0] == '-') sign = "-";
      exponent.erase(0, 1);
    }
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    return s.substr(0, e) + "e" + sign + exponent;
  }
  if (s.find('.') == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string toml_reals(const std::vector<Real>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_real(v[i]);
  return s + "]";
}
}  // namespace

std::string format_toml_value(const KeyValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(Real x) const { return toml_real(x); }
    std::string operator()(const std::string& s) const { return toml_string(s); }
    std::string operator()(const std::vector<Real>& v) const { return toml_reals(v); }
    std::string operator()(const std::vector<std::vector<Real>>& pts) const {
      std::string s = "[";
      for (std::size_t i = 0; i < pts.size(); ++i) s += (i ? ", " : "") + toml_reals(pts[i]);
      return s + "]";
    }
    std::string operator()(const std::vector<std::string>& names) const {
      std::string s = "[";
      for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + toml_string(names[i]);
      return s + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

// ---- docs/scenes.md key table ----------------------------------------------------------------------

namespace {
std::string type_name(ValueType t, int components) {
  switch (t) {
    case ValueType::Boolean: return "boolean";
    case ValueType::Integer: return "integer";
    case ValueType::Number: return "number";
    case ValueType::String: return "string";
    case ValueType::Choice: return "string (choice)";
    case ValueType::Vector: return components > 0 ? "array of " + std::to_string(components) + " numbers" : "vector";
    case ValueType::PointList:
      return components > 0 ? "array of points (" + std::to_string(components) + " numbers each)"
                            : "array of vectors";
    case ValueType::ChoiceList: return "array of strings (choices)";
  }
  return {};
}

// A '|' inside a cell would end it: escape it.
std::string escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

template <class S>
void markdown_rows(std::ostringstream& out, const TableSchema<S>& table, const std::string& prefix) {
  static const S defaults{};  // static: GCC 12 warns a false maybe-uninitialized on a local copy
  for (const auto& k : table.keys) {
    std::string allowed;
    switch (k.type) {
      case ValueType::Integer:
      case ValueType::Number: {
        if (k.choices.empty()) {
          allowed = k.range.str();
        } else {
          for (std::size_t i = 0; i < k.choices.size(); ++i)
            allowed += (i ? (i + 1 == k.choices.size() ? " or " : ", ") : "") + k.choices[i];
        }
        break;
      }
      case ValueType::Choice:
      case ValueType::ChoiceList: allowed = describe_expected(k, 0); break;
      case ValueType::String: allowed = "non-empty"; break;
      case ValueType::PointList: allowed = "at least " + std::to_string(k.min_points) + " points"; break;
      case ValueType::Boolean:
      case ValueType::Vector: break;
    }
    if (allowed.empty()) allowed = "any";

    std::string def;
    if (k.required) {
      def = "required";
    } else {
      const KeyValue v = k.get(defaults, 2);
      if (const auto* vec = std::get_if<std::vector<Real>>(&v); vec && k.components == 0) {
        bool all_zero = true;
        for (Real x : *vec) all_zero = all_zero && x == 0;
        def = all_zero ? "zero vector" : "`" + format_toml_value(v) + "`";
      } else {
        def = "`" + format_toml_value(v) + "`";
      }
    }

    std::string meaning = k.doc;
    if (k.when) {
      meaning += " Only for " + k.when->key + " = ";
      for (std::size_t i = 0; i < k.when->values.size(); ++i)
        meaning += (i ? (i + 1 == k.when->values.size() ? " or " : ", ") : "") + std::string("`") + k.when->values[i] + "`";
      meaning += ".";
    }
    if (k.only_dimension > 0) meaning += " Only in " + std::to_string(k.only_dimension) + "D scenes.";
    out << "| `" << prefix << k.name << "` | " << type_name(k.type, k.components) << " | "
        << (k.unit.empty() ? "-" : k.unit) << " | " << def << " | " << escape_cell(allowed) << " | "
        << escape_cell(meaning) << " |\n";
  }
}
}  // namespace

std::string scene_schema_markdown() {
  const SceneSchema s = make_scene_schema();
  std::ostringstream out;
  out << "| Key | Type | Unit | Default | Allowed | Meaning |\n";
  out << "|---|---|---|---|---|---|\n";
  markdown_rows(out, s.simulation, "simulation.");
  markdown_rows(out, s.domain, "domain.");
  markdown_rows(out, s.time_step, "time_step.");
  markdown_rows(out, s.mps, "mps.");
  markdown_rows(out, s.fluid, "fluid.");
  markdown_rows(out, s.solid, "solid.");
  markdown_rows(out, s.coupling, "coupling.");
  markdown_rows(out, s.contact, "contact.");
  markdown_rows(out, s.material, "material.NAME.");
  markdown_rows(out, s.body, "body[].");
  markdown_rows(out, s.probe, "probe[].");
  markdown_rows(out, s.constraint, "constraint[].");
  markdown_rows(out, s.load, "load[].");
  markdown_rows(out, s.tether, "tether[].");
  markdown_rows(out, s.output, "output.");
  markdown_rows(out, s.health, "health.");
  return out.str();
}

}  // namespace mpsfsi
