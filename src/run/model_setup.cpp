// SPDX-License-Identifier: MIT
#include "run/model_setup.hpp"

#include "core/lattice.hpp"
#include "run/build_particles.hpp"
#include "run/motion_laws.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace mpsfsi {

template <int Dim>
std::unique_ptr<MpsFluid<Dim>> make_fluid(const Scene& scene, ParticleSystem<Dim>& particles,
                                                 NeighborSearch<Dim>& search) {
  if (!scene.fluid) return nullptr;
  // The parser filled in gravity and the kernel: FluidSpec is complete.
  auto fluid = std::make_unique<MpsFluid<Dim>>(particles, *scene.fluid, scene.particle_spacing_m);
  fluid->initialize(search, scene.fluid->hydrostatic_initial_pressure);
  return fluid;
}

template <int Dim>
std::unique_ptr<ElasticSolid<Dim>> make_solid(const Scene& scene, ParticleSystem<Dim>& particles) {
  if (particles.count(Kind::Solid) == 0) return nullptr;
  // The material of each solid body: the scene's description, as the solid takes it.
  std::vector<std::optional<SolidMaterial>> materials(scene.bodies.size());
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    if (scene.bodies[b].kind != BodyKind::Solid) continue;
    for (const MaterialSpec& m : scene.materials)
      if (m.name == scene.bodies[b].material) materials[b] = m.material;
  }
  // The parser filled in gravity and the weight function: SolidSpec is complete.
  auto solid = std::make_unique<ElasticSolid<Dim>>(particles, scene.solid, materials, scene.particle_spacing_m);
  solid->set_periodic(periodic_axes(scene));
  solid->initialize();
  auto body_index = [&](const std::string& name) {
    for (std::size_t b = 0; b < scene.bodies.size(); ++b)
      if (scene.bodies[b].name == name) return static_cast<std::int32_t>(b);
    return std::int32_t{-1};
  };
  auto region = [&](std::int32_t body, const Point& lo, const Point& hi) {
    const Vec<Dim> a = to_vec<Dim>(lo), c = to_vec<Dim>(hi);
    return [=](const Vec<Dim>& X, std::int32_t b) {
      return b == body && (X.array() >= a.array()).all() && (X.array() <= c.array()).all();
    };
  };
  auto none_selected = [&](const std::string& what, int line) {
    return std::invalid_argument(scene.file + ":" + std::to_string(line) + ": " + what +
                                 " selects no particle: expected a region holding at least one particle of the body "
                                 "(particles sit at (k + 1/2) l0)");
  };
  // Rigid bodies: with prescribed motion every particle moves with the body's velocity_m_s; a fixed
  // body has every particle clamped at its reference position; a free rigid one moves as a whole.
  std::vector<std::ptrdiff_t> rigid_index(scene.bodies.size(), -1);  // body -> its free rigid body
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const BodySpec& body = scene.bodies[b];
    if (body.kind != BodyKind::Solid || body.motion == BodyMotion::Free) continue;
    const auto id = static_cast<std::int32_t>(b);
    const auto whole_body = [id](const Vec<Dim>&, std::int32_t bb) { return bb == id; };
    if (body.motion == BodyMotion::Fixed) {
      solid->clamp(whole_body);
      continue;
    }
    if (body.motion == BodyMotion::Rigid) {  // a free rigid body (solid/rigid_body.hpp)
      std::array<bool, Dim> held{};
      bool held_rotation = false;
      for (const std::string& a : body.rigid_locked) {
        if (a == "rotation") held_rotation = true;
        const int d = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
        if (d >= 0 && d < Dim) held[static_cast<std::size_t>(d)] = true;
      }
      if (solid->make_rigid(whole_body, held, held_rotation) == 0) continue;
      rigid_index[b] = static_cast<std::ptrdiff_t>(solid->rigid_bodies().size()) - 1;
      if (body.rigid_mass_kg > 0 || body.rigid_inertia_kg_m2 != Point{}) {  // given mass properties
        const auto r = static_cast<std::size_t>(rigid_index[b]);
        auto mp = solid->rigid_bodies()[r].mass_properties();
        const Real scale = body.rigid_mass_kg > 0 ? body.rigid_mass_kg / mp.mass_kg : 1.0;
        mp.mass_kg *= scale;
        if constexpr (Dim == 2) {
          mp.inertia_kg_m2 = body.rigid_inertia_kg_m2[0] > 0 ? body.rigid_inertia_kg_m2[0] : scale * mp.inertia_kg_m2;
        } else {
          if (body.rigid_inertia_kg_m2 != Point{})
            mp.inertia_kg_m2 = Vec<3>(body.rigid_inertia_kg_m2[0], body.rigid_inertia_kg_m2[1], body.rigid_inertia_kg_m2[2]).asDiagonal();
          else
            mp.inertia_kg_m2 *= scale;
        }
        solid->set_rigid_mass_properties_keeping_motion(r, mp);
      }
      if (body.spring_stiffness_n_m > 0 || body.spring_damping_n_s_m > 0) {
        typename RigidBody<Dim>::Spring spring;
        spring.axis = to_vec<Dim>(body.spring_axis).normalized();  // the parser checked |axis| > 0
        spring.stiffness_n_m = body.spring_stiffness_n_m;
        spring.damping_n_s_m = body.spring_damping_n_s_m;
        solid->set_rigid_spring(solid->rigid_bodies().size() - 1, spring);
      }
      if (body.joint != "none") {  // a hinge or slider to the ground (the parser checked the axis)
        using Joint = typename RigidBody<Dim>::Joint;
        Joint joint;
        joint.type = body.joint == "hinge" ? Joint::Type::Hinge : Joint::Type::Slider;
        joint.point_m = to_vec<Dim>(body.joint_point_m);
        joint.axis = Vec<3>(body.joint_axis[0], body.joint_axis[1], body.joint_axis[2]);
        if (Dim == 2 && joint.type == Joint::Type::Hinge) joint.axis = Vec<3>(0, 0, 1);
        joint.stiffness_n_m_rad = body.joint_stiffness_n_m_rad;
        joint.damping_n_m_s_rad = body.joint_damping_n_m_s_rad;
        solid->set_rigid_joint(solid->rigid_bodies().size() - 1, joint);
      }
      continue;
    }
    const Vec<Dim> v = to_vec<Dim>(body.velocity_m_s);
    if (body.motion_law.law == "constant") {
      solid->prescribe_velocity(whole_body, [v](Real) { return v; });
      continue;
    }
    // A moving wall or wavemaker: velocity_m_s plus the law's ds/dt along its axis (run/motion_laws.hpp).
    Real g = 0;
    for (const Real gc : scene.gravity_m_s2) g += gc * gc;
    const TranslationLaw law(body.motion_law, std::sqrt(g));
    const Vec<Dim> axis = to_vec<Dim>(body.motion_law.axis).normalized();  // the parser checked |axis| > 0
    solid->prescribe_velocity(whole_body, [v, axis, law](Real t) { return Vec<Dim>(v + law.velocity_m_s(t) * axis); });
  }
  for (const TetherSpec& ts : scene.tethers) {  // the parser checked: a free rigid body
    const std::int32_t b = body_index(ts.body);
    if (b < 0 || rigid_index[static_cast<std::size_t>(b)] < 0) continue;
    typename RigidBody<Dim>::Tether t;
    t.point_m = to_vec<Dim>(ts.point_m);
    t.anchor_m = to_vec<Dim>(ts.anchor_m);
    t.stiffness_n_m = ts.stiffness_n_m;
    t.damping_n_s_m = ts.damping_n_s_m;
    t.length_m = ts.length_m;
    solid->add_rigid_tether(static_cast<std::size_t>(rigid_index[static_cast<std::size_t>(b)]), t);
  }
  for (std::size_t c = 0; c < scene.constraints.size(); ++c) {
    const ConstraintSpec& cs = scene.constraints[c];
    const auto select = region(body_index(cs.body), cs.min_m, cs.max_m);
    const Vec<Dim> v = to_vec<Dim>(cs.velocity_m_s);
    const Index n = cs.type == ConstraintSpec::Type::Clamped ? solid->clamp(select)
                                                             : solid->prescribe_velocity(select, [v](Real) { return v; });
    if (n == 0) throw none_selected("constraint." + std::to_string(c), cs.source_line);
  }
  if (scene.contact.enabled) {  // contact between the bodies with contact = true (solid/particle_contact.hpp)
    std::vector<std::optional<ContactMaterial>> contact_material(scene.bodies.size());
    std::vector<bool> takes_part(scene.bodies.size(), false);
    auto constants = [&](const std::string& name) -> std::optional<ContactMaterial> {
      for (const MaterialSpec& m : scene.materials)
        if (m.name == name) return ContactMaterial{youngs_modulus_pa(m.material), poisson_ratio(m.material)};
      return std::nullopt;
    };
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      const BodySpec& body = scene.bodies[b];
      if (!body.contact) continue;
      takes_part[b] = true;
      contact_material[b] = constants(body.kind == BodyKind::Wall ? scene.contact.wall_material : body.material);
    }
    solid->enable_contact(scene.contact.params, contact_material, takes_part);
  }
  for (std::size_t l = 0; l < scene.loads.size(); ++l) {
    const LoadSpec& ls = scene.loads[l];
    if (solid->add_load(region(body_index(ls.body), ls.min_m, ls.max_m), to_vec<Dim>(ls.force_n), ls.ramp_time_s) == 0)
      throw none_selected("load." + std::to_string(l), ls.source_line);
  }
  return solid;
}

template <int Dim>
std::vector<Real> particle_masses(const Scene& scene) {
  std::vector<Real> m;
  for (const BodySpec& b : scene.bodies) {
    Real rho = 0;
    if (b.kind == BodyKind::Fluid && scene.fluid) rho = scene.fluid->density_kg_m3;
    if (b.kind == BodyKind::Solid)
      for (const MaterialSpec& mat : scene.materials)
        if (mat.name == b.material) rho = mat.material.density_kg_m3;
    m.push_back(particle_mass<Dim>(rho, scene.particle_spacing_m));
  }
  return m;
}

#define MPSFSI_INSTANTIATE(D)                                                                                 \
  template std::unique_ptr<MpsFluid<D>> make_fluid<D>(const Scene&, ParticleSystem<D>&, NeighborSearch<D>&); \
  template std::unique_ptr<ElasticSolid<D>> make_solid<D>(const Scene&, ParticleSystem<D>&);                  \
  template std::vector<Real> particle_masses<D>(const Scene&);
MPSFSI_INSTANTIATE(2)
MPSFSI_INSTANTIATE(3)
#undef MPSFSI_INSTANTIATE

}  // namespace mpsfsi
