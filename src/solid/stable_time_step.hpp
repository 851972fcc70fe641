// SPDX-License-Identifier: MIT
// Stable step of the explicit (velocity Verlet) solid (method.md §2.5):
//   dt_s = C_s l0 / (c_p + |v|max),    c_p = sqrt((lambda + 2 mu) / rho)
// the dilatational wave must not cross more than C_s particle spacings per step (a CFL condition;
// SPHinXsys' solid_dynamics::AcousticTimeStep uses the same form with its own sound speed). c_p, not
// sqrt(E / rho), which underestimates it by 15-30 %. C_s = 0.2 by default; the measured threshold of
// this discretisation is in docs/solid.md (test_solid_time_step.cpp pins it).
#pragma once

#include "core/types.hpp"

namespace mpsfsi {

inline Real solid_stable_dt(Real safety, Real l0_m, Real max_wave_speed_m_s, Real max_speed_m_s) {
  return safety * l0_m / (max_wave_speed_m_s + max_speed_m_s);
}

}  // namespace mpsfsi
