// SPDX-License-Identifier: MIT
// Probes: point sensors sampled into probes.csv.
//   pressure: mean pressure of fluid and wall particles within radius_m of the probe point (sensors
//             average over an area; radius 0 means 1.5 l0) [Pa]
//   velocity: mean fluid velocity there, one column per component (NAME_x, NAME_y[, NAME_z]) [m/s]
//   front_x:  largest x of fluid particles whose height is within radius_m of the probe's [m]
#pragma once

#include "core/particles.hpp"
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
  };
  std::vector<Probe> probes_;
};

extern template class ProbeSampler<2>;
extern template class ProbeSampler<3>;

}  // namespace mpsfsi
