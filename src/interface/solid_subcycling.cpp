// SPDX-License-Identifier: MIT
#include "interface/solid_subcycling.hpp"

#include <algorithm>
#include <cmath>

namespace mpsfsi {

template <int Dim>
SolidStepStats subcycle_solid(ElasticSolid<Dim>& solid, ParticleSystem<Dim>& ps, Real dt_f,
                              std::vector<Vec<Dim>>& average_velocity) {
  const Range s = ps.range(Kind::Solid);
  const auto x = ps[ps.position];
  std::vector<Vec<Dim>> x_start(static_cast<std::size_t>(s.size()));
  for (Index i = s.begin; i < s.end; ++i) x_start[i - s.begin] = x[i];
  const int n = std::max(1, static_cast<int>(std::ceil(dt_f / solid.stable_dt() * (1 - 1e-12))));
  const SolidStepStats st = solid.advance_substeps(n, dt_f / n);
  average_velocity.resize(x_start.size());
  for (Index i = s.begin; i < s.end; ++i) average_velocity[i - s.begin] = (x[i] - x_start[i - s.begin]) / dt_f;
  return st;
}

template SolidStepStats subcycle_solid<2>(ElasticSolid<2>&, ParticleSystem<2>&, Real, std::vector<Vec<2>>&);
template SolidStepStats subcycle_solid<3>(ElasticSolid<3>&, ParticleSystem<3>&, Real, std::vector<Vec<3>>&);

}  // namespace mpsfsi
