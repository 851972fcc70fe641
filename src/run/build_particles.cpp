// SPDX-License-Identifier: MIT
#include "run/build_particles.hpp"

#include "core/cell_list_search.hpp"
#include "core/geometry.hpp"
#include "core/triangle_mesh.hpp"
#include "solid/cantilever_mode.hpp"

#include <algorithm>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>

namespace mpsfsi {

namespace {

std::vector<Vec<2>> outline(const ShapeSpec& s) {
  std::vector<Vec<2>> v;
  for (const Point& p : s.vertices_m) v.emplace_back(p[0], p[1]);
  return v;
}

RoundShape round_shape(const ShapeSpec& s) {
  RoundShape r;
  r.type = s.type == ShapeSpec::Type::Sphere ? RoundShape::Type::Sphere : RoundShape::Type::Cylinder;
  r.center = Vec<3>(s.center_m[0], s.center_m[1], s.center_m[2]);
  r.radius = s.radius_m;
  r.axis = s.axis;
  r.length = s.length_m;
  return r;
}

TriangleMesh mesh(const ShapeSpec& s) {
  TriangleMesh m;
  for (const auto& t : s.triangles_m) {
    std::array<Vec<3>, 3> v;
    for (std::size_t k = 0; k < 3; ++k) v[k] = Vec<3>(t[k][0], t[k][1], t[k][2]);
    m.triangles.push_back(v);
  }
  return m;
}

/// Dimension-generic front for the 3D-only mesh fill (the parser allows STL in 3D scenes only).
template <int Dim>
std::vector<Vec<Dim>> fill_stl(const ShapeSpec& s, Real l0) {
  if constexpr (Dim == 3) {
    return fill_mesh(mesh(s), l0);
  } else {
    throw std::invalid_argument("shape \"stl\" needs a 3D scene");
  }
}

template <int Dim>
BoundaryLayers<Dim> stl_layers(const ShapeSpec& s, Real l0) {
  if constexpr (Dim == 3) {
    return mesh_layers(mesh(s), l0, s.wall_layers);
  } else {
    throw std::invalid_argument("shape \"stl\" needs a 3D scene");
  }
}

Kind particle_kind(BodyKind k) {
  switch (k) {
    case BodyKind::Fluid: return Kind::Fluid;
    case BodyKind::Solid: return Kind::Solid;
    case BodyKind::Wall: return Kind::Wall;
  }
  return Kind::Fluid;
}

template <int Dim>
BoundaryLayers<Dim> box_layers(const Vec<Dim>& lo, const Vec<Dim>& hi, Real l0, int wall_layers,
                               std::array<bool, 3> through) {
  // Outer `wall_layers` lattice layers of a solid rigid box are walls, the rest dummies; along a
  // periodic axis (`through`) the box continues into its image: no face there.
  BoundaryLayers<Dim> out;
  for (const auto& p : fill_box<Dim>(lo, hi, l0)) {
    Real depth = std::numeric_limits<Real>::infinity();
    for (int d = 0; d < Dim; ++d)
      if (!through[static_cast<std::size_t>(d)]) depth = std::min({depth, p[d] - lo[d], hi[d] - p[d]});
    (depth < wall_layers * l0 ? out.wall : out.dummy).push_back(p);
  }
  return out;
}

}  // namespace

template <int Dim>
void build_particles(const Scene& scene, ParticleSystem<Dim>& particles) {
  const Real l0 = scene.particle_spacing_m;
  const PeriodicAxes periodic = periodic_axes(scene);
  const std::array<bool, 3> through{periodic.on(0), periodic.on(1), periodic.on(2)};
  // Fluid bodies that fill around the others come last: their lattice points taken by a solid or
  // wall particle (closer than l0/2) are left out.
  std::vector<std::size_t> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t b = 0; b < scene.bodies.size(); ++b)
      if ((scene.bodies[b].kind == BodyKind::Fluid && scene.bodies[b].fill_around) == (pass == 1)) order.push_back(b);
  std::optional<CellListSearch<Dim>> taken;  // the non-fluid particles, for the bodies that fill around
  std::size_t taken_count = 0;
  for (const std::size_t b : order) {
    const BodySpec& body = scene.bodies[b];
    const ShapeSpec& s = body.shape;
    const auto id = static_cast<std::int32_t>(b);
    const Index before = particles.size();
    const Vec<Dim> lo = to_vec<Dim>(s.min_m), hi = to_vec<Dim>(s.max_m);
    if (body.kind == BodyKind::Wall) {
      BoundaryLayers<Dim> layers;
      switch (s.type) {
        case ShapeSpec::Type::Tank:
          layers = tank_layers<Dim>(lo, hi, l0, s.wall_layers, s.dummy_layers, s.open_top, through);
          break;
        case ShapeSpec::Type::Box: layers = box_layers<Dim>(lo, hi, l0, s.wall_layers, through); break;
        case ShapeSpec::Type::Wedge:
          throw std::invalid_argument("body '" + body.name + "': shape \"wedge\" is for solid and fluid bodies "
                                      "(a rigid wedge is a solid body with motion = \"prescribed\")");
        case ShapeSpec::Type::Polygon: {
          const auto v = outline(s);
          layers = polygon_layers<Dim>(v, l0, s.wall_layers, s.min_m[2], s.max_m[2]);
          break;
        }
        case ShapeSpec::Type::Cylinder:
        case ShapeSpec::Type::Sphere: layers = round_layers<Dim>(round_shape(s), l0, s.wall_layers); break;
        case ShapeSpec::Type::Stl: layers = stl_layers<Dim>(s, l0); break;
      }
      particles.add_particles(Kind::Wall, layers.wall, id);
      particles.add_particles(Kind::Dummy, layers.dummy, id);
    } else {
      std::vector<Vec<Dim>> pts;
      switch (s.type) {
        case ShapeSpec::Type::Box: pts = fill_box<Dim>(lo, hi, l0); break;
        case ShapeSpec::Type::Polygon: {
          const auto v = outline(s);
          pts = fill_polygon<Dim>(v, l0, s.min_m[2], s.max_m[2]);
          break;
        }
        case ShapeSpec::Type::Wedge:
          pts = fill_wedge<Dim>(Vec<2>(s.keel_m[0], s.keel_m[1]), s.deadrise_deg * std::numbers::pi / 180, s.half_span_m,
                                s.thickness_m, l0, s.min_m[2], s.max_m[2], body.panels == "right");
          break;
        case ShapeSpec::Type::Cylinder:
        case ShapeSpec::Type::Sphere: pts = fill_round<Dim>(round_shape(s), l0); break;
        case ShapeSpec::Type::Stl: pts = fill_stl<Dim>(s, l0); break;
        case ShapeSpec::Type::Tank:
          throw std::invalid_argument("body '" + body.name + "': shape \"tank\" is only for wall bodies");
      }
      if (body.perturbation_l0 > 0) {
        // Disordered start (stability suite, docs/stability.md §5): one generator per body, seeded by
        // its index, so a scene always gives the same particles.
        std::mt19937_64 rng(0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(id));
        std::uniform_real_distribution<Real> shift(-body.perturbation_l0 * l0, body.perturbation_l0 * l0);
        for (auto& p : pts)
          for (int d = 0; d < Dim; ++d) p[d] += shift(rng);
      }
      if (body.kind == BodyKind::Fluid && body.fill_around) {
        const auto kind = particles[particles.kind];
        const auto x = particles[particles.position];
        if (!taken) {
          std::vector<Vec<Dim>> others;
          for (Index i = 0; i < particles.size(); ++i)
            if (kind[i] != Kind::Fluid) others.push_back(x[i]);
          taken.emplace();
          NeighborList unused;
          if (!others.empty()) taken->build(others, 0.5 * l0, unused);
          taken_count = others.size();
        }
        if (taken_count > 0) {
          std::vector<Index> near;
          std::erase_if(pts, [&](const Vec<Dim>& p) {
            taken->query(p, 0.5 * l0, near);
            return !near.empty();
          });
        }
      }
      particles.add_particles(particle_kind(body.kind), pts, id);
    }
    if (particles.size() == before)
      throw std::invalid_argument(scene.file + ":" + std::to_string(body.source_line) + ": body '" + body.name +
                                  "' contains no particle at particle_spacing_m = " + std::to_string(l0) +
                                  ": expected a region at least one particle spacing wide" +
                                  (s.type == ShapeSpec::Type::Stl
                                       ? " (the surface spans " + std::to_string((to_vec<Dim>(s.max_m) - to_vec<Dim>(s.min_m)).maxCoeff()) +
                                             " m: are the STL's units right? e.g. units = \"mm\" for a file in millimetres)"
                                       : std::string()));
    // Initial velocity of fluid and solid bodies.
    if (body.kind != BodyKind::Wall) {
      const Vec<Dim> u = to_vec<Dim>(body.velocity_m_s);
      auto vel = particles[particles.velocity];
      for (Index i = before; i < particles.size(); ++i) vel[i] = u;
      if (body.initial_velocity == "cantilever_mode1") {
        // First cantilever mode along x, transverse velocity along y (Gray et al. 2001).
        const auto x = particles[particles.position];
        for (Index i = before; i < particles.size(); ++i)
          vel[i][1] += cantilever_mode1_velocity(x[i][0] - body.mode_clamp_x_m, body.mode_length_m,
                                                 body.mode_tip_velocity_m_s);
      }
    }
  }
  // Kinds contiguous, Morton order inside a kind (cell = 2 l0) for cache locality.
  Vec<Dim> origin = to_vec<Dim>(scene.domain_min_m);
  const auto x = particles[particles.position];
  std::vector<std::uint64_t> keys(particles.size());
  for (Index i = 0; i < particles.size(); ++i) keys[i] = morton_key<Dim>(x[i], origin, 2 * l0);
  particles.sort_by_kind(keys);
}

template void build_particles<2>(const Scene&, ParticleSystem<2>&);
template void build_particles<3>(const Scene&, ParticleSystem<3>&);

}  // namespace mpsfsi
