// SPDX-License-Identifier: MIT
// First bending mode of a clamped-free Euler-Bernoulli beam, the initial velocity of the oscillating
// plate of Gray, Monaghan & Swift (2001, CMAME 190:6641) (benchmarks.md §6):
//   v_y(s) = V_tip f(s) / f(L),  f(s) = M (cos ks - cosh ks) - N (sin ks - sinh ks),  s = x - x_clamp > 0
//   M = sin kL + sinh kL,  N = cos kL + cosh kL,  kL = 1.875104 (root of 1 + cos kL cosh kL = 0)
// and v_y = 0 for s <= 0 (inside the clamp). Normalising by f(L) makes the tip velocity V_tip
// (Gray et al. write V_f c0 with c0 = sqrt(K / rho)).
#pragma once

#include "core/types.hpp"

#include <cmath>

namespace mpsfsi {

inline constexpr Real kCantileverMode1kL = 1.87510406871196;

/// Transverse velocity [m/s] at distance s [m] from the clamp of a cantilever of free length L [m]
/// whose tip moves at v_tip [m/s].
inline Real cantilever_mode1_velocity(Real s_m, Real length_m, Real v_tip_m_s) {
  if (s_m <= 0) return 0;
  const Real k = kCantileverMode1kL / length_m;
  const Real kL = kCantileverMode1kL;
  const Real M = std::sin(kL) + std::sinh(kL), N = std::cos(kL) + std::cosh(kL);
  auto f = [&](Real s) { return M * (std::cos(k * s) - std::cosh(k * s)) - N * (std::sin(k * s) - std::sinh(k * s)); };
  return v_tip_m_s * f(s_m) / f(length_m);
}

}  // namespace mpsfsi
