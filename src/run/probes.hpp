// SPDX-License-Identifier: MIT
// Probes: point sensors sampled into probes.csv.
//   pressure: mean pressure of fluid and wall particles within radius_m of the probe point (sensors
//             average over an area; radius 0 means 1.5 l0) [Pa]
//   velocity: mean fluid velocity there, one column per component (NAME_x, NAME_y[, NAME_z]) [m/s]
//   front_x:  largest x of fluid particles whose height is within radius_m of the probe's [m]
//   displacement: mean displacement x - X of the solid particles whose reference position X lies
//             within radius_m of the probe point (a material point), one column per component [m]
//   force:    fluid pressure force on a wall or solid body: the sum over fluid particles i and body
//             particles j (wall, dummy, solid) of V_i (d/n0) (p_i + p_j) r_ij w_ij / r^2 with the
//             gradient kernel, the antisymmetric pair form whose lattice sum is exactly p A for a
//             uniform p; one column per component (NAME_x, NAME_y[, NAME_z]) [N/m in 2D, N in 3D]
#pragma once

#include "core/particles.hpp"
#include "core/weight.hpp"
#include "io/probe_writer.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace mpsfsi {

template <int Dim>
class ProbeSampler {
 public:
  ProbeSampler() = default;
  explicit ProbeSampler(const Scene& scene);
  [[nodiscard]] std::vector<ProbeTable::Column> columns() const;
  [[nodiscard]] std::vector<Real> sample(const ParticleSystem<Dim>& particles) const;

 private:
  struct Probe {
    ProbeSpec spec;
    Vec<Dim> position;
    Real radius = 0;
    std::int32_t body = -1;  ///< force: scene body index
  };
  [[nodiscard]] Vec<Dim> pressure_force(const ParticleSystem<Dim>& ps, std::int32_t body) const;
  std::vector<Probe> probes_;
  Real l0_ = 0;
  Weight weight_;  ///< gradient kernel of the scene (force probes)
  Real n0_ = 1;    ///< its lattice n0
};

extern template class ProbeSampler<2>;
extern template class ProbeSampler<3>;

}  // namespace mpsfsi
