// SPDX-License-Identifier: MIT
// Solid sub-cycling inside one fluid step (method.md §2.6, docs/coupling.md):
//   n = ceil(dt_f / dt_s),  dt_sub = dt_f / n  (dt_s = ElasticSolid::stable_dt()),
// n velocity-Verlet sub-steps with the coupling force F_C (ElasticSolid::external_force_field) held
// fixed; internal, hourglass and gravity forces are recomputed every sub-step. Hands back the
// time-averaged velocity over the sub-steps
//   vbar_s = (x_s^end - x_s^start) / dt_f,
// which the fluid sees in its next PPE source and collision (the volume the solid swept), as in
// SPHinXsys solid_dynamics::AverageVelocityAndAcceleration.
#pragma once

#include "core/particles.hpp"
#include "core/types.hpp"
#include "solid/elastic_solid.hpp"

#include <span>
#include <vector>

namespace mpsfsi {

/// Advances `solid` by dt_f [s] and writes vbar into average_velocity (one entry per solid
/// particle, k = i - range(Solid).begin; resized).
template <int Dim>
SolidStepStats subcycle_solid(ElasticSolid<Dim>& solid, ParticleSystem<Dim>& ps, Real dt_f,
                              std::vector<Vec<Dim>>& average_velocity);

}  // namespace mpsfsi
