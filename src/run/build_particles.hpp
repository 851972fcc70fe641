// SPDX-License-Identifier: MIT
// Turn the bodies of a scene into particles of the one container.
#pragma once

#include "core/particles.hpp"
#include "scene/scene.hpp"

namespace mpsfsi {

template <int Dim>
Vec<Dim> to_vec(const Point& p) {
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d) v[d] = p[static_cast<std::size_t>(d)];
  return v;
}

/// Fill every body of the scene on the lattice of spacing scene.particle_spacing_m:
/// fluid bodies -> fluid particles; solid bodies -> solid particles; wall bodies -> wall and
/// dummy layers (tanks: layers outside the inner box; boxes/polygons: the outer `wall_layers`
/// layers are walls, deeper ones dummies). The body id of each particle is the index of its body in
/// scene.bodies. The result is sorted by kind (contiguous ranges) and, within a kind, in Morton
/// order for memory locality. Throws std::invalid_argument naming the body if a body yields no
/// particle (a region smaller than the particle spacing).
template <int Dim>
void build_particles(const Scene& scene, ParticleSystem<Dim>& particles);

}  // namespace mpsfsi
