// SPDX-License-Identifier: MIT
// Periodic boundaries: axes along which the domain repeats with its own length as the period.
//
// A particle that leaves through one face of a periodic axis comes back through the other (wrap),
// and every pair of particles interacts through its nearest image (minimum image convention):
//   r_ij = x_j - x_i - P round((x_j - x_i) / P)        along each periodic axis, P its period.
// The nearest image is the only one within reach when P >= 2 r for every interaction radius r,
// which the scene checks (docs/scenes.md); a pair nearer than P/2 keeps its plain difference
// bit for bit (round gives 0), so open axes and interior pairs are untouched.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cmath>

namespace mpsfsi {

struct PeriodicAxes {
  std::array<Real, 3> period{0, 0, 0};  ///< > 0 [m] along a periodic axis, 0 along an open one
  std::array<Real, 3> lo{0, 0, 0};      ///< the domain's lower face along each axis [m]

  [[nodiscard]] bool any() const { return period[0] > 0 || period[1] > 0 || period[2] > 0; }
  [[nodiscard]] bool on(int axis) const { return period[static_cast<std::size_t>(axis)] > 0; }

  /// The nearest image of the separation d = x_j - x_i.
  template <int Dim>
  [[nodiscard]] Vec<Dim> minimum_image(Vec<Dim> d) const {
    for (int a = 0; a < Dim; ++a) {
      const Real p = period[static_cast<std::size_t>(a)];
      if (p > 0) d[a] -= p * std::round(d[a] / p);
    }
    return d;
  }

  /// b - a through the nearest image (the plain difference without periodic axes). The pair loops
  /// use NeighborList::separation / SolidReference::separation, which test one stored bool instead
  /// of the three periods (measured: +7 % on the 2D dam break when each pair tested any()).
  template <int Dim>
  [[nodiscard]] Vec<Dim> separation(const Vec<Dim>& a, const Vec<Dim>& b) const {
    return any() ? minimum_image<Dim>(b - a) : Vec<Dim>(b - a);
  }

  /// x moved into [lo, lo + P) along every periodic axis.
  template <int Dim>
  [[nodiscard]] Vec<Dim> wrap(Vec<Dim> x) const {
    for (int a = 0; a < Dim; ++a) {
      const auto s = static_cast<std::size_t>(a);
      const Real p = period[s];
      if (!(p > 0)) continue;
      Real u = x[a] - lo[s];
      if (u >= 0 && u < p) continue;  // inside: unchanged, bit for bit
      u -= p * std::floor(u / p);
      if (u >= p) u = 0;  // rounding of a tiny negative u
      x[a] = lo[s] + u;
    }
    return x;
  }

  friend bool operator==(const PeriodicAxes&, const PeriodicAxes&) = default;
};

}  // namespace mpsfsi
