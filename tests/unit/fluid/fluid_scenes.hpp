// SPDX-License-Identifier: MIT
// Test-only scenes for the fluid: a fluid box in a tank of wall + dummy layers, built with the
// scene-independent geometry helpers, kinds sorted.
#pragma once

#include "core/geometry.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/types.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace mpsfsi::test {

/// Sets the OpenMP thread count for the lifetime of the guard. The long-running small scenes (a few
/// hundred particles, hundreds of steps, ~25 parallel loops per step) use one thread: threading
/// does not help there, and on an oversubscribed machine every parallel region can cost
/// milliseconds, which made these tests 50x slower.
class ScopedThreadCount {
 public:
  explicit ScopedThreadCount(int n) : previous_(thread_count()) { set_thread_count(n); }
  ~ScopedThreadCount() { set_thread_count(previous_); }
  ScopedThreadCount(const ScopedThreadCount&) = delete;
  ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;

 private:
  int previous_;
};

/// Fluid in [fluid_min, fluid_max) inside a tank whose inner box is [tank_min, tank_max], with
/// 1 wall layer and 2 dummy layers (open top). Kinds sorted.
template <int Dim>
void build_tank_scene(ParticleSystem<Dim>& ps, const Vec<Dim>& fluid_min, const Vec<Dim>& fluid_max,
                      const Vec<Dim>& tank_min, const Vec<Dim>& tank_max, Real l0, bool open_top = true) {
  const auto fluid = fill_box<Dim>(fluid_min, fluid_max, l0);
  const auto layers = tank_layers<Dim>(tank_min, tank_max, l0, 1, 2, open_top);
  ps.add_particles(Kind::Fluid, fluid, 0);
  ps.add_particles(Kind::Wall, layers.wall, 1);
  ps.add_particles(Kind::Dummy, layers.dummy, 1);
  ps.sort_by_kind();
}

/// Mean pressure of the floor wall row (y = -l0/2) of a build_tank_scene tank of width W, away from
/// the side walls (2 l0 < x < W - 2 l0): the still tank's wall pressure at depth H.
inline Real floor_wall_pressure(const ParticleSystem<2>& ps, Real l0, Real W) {
  const auto x = ps[ps.position];
  const auto p = ps[ps.pressure];
  Real sum = 0;
  int count = 0;
  for (Index i = ps.range(Kind::Wall).begin; i < ps.range(Kind::Wall).end; ++i)
    if (std::abs(x[i][1] + l0 / 2) < 1e-9 && x[i][0] > 2 * l0 && x[i][0] < W - 2 * l0) {
      sum += p[i];
      ++count;
    }
  return count > 0 ? sum / count : 0;
}

/// Fluid block only (no walls), kinds sorted.
template <int Dim>
void build_block_scene(ParticleSystem<Dim>& ps, const Vec<Dim>& fluid_min, const Vec<Dim>& fluid_max, Real l0) {
  ps.add_particles(Kind::Fluid, fill_box<Dim>(fluid_min, fluid_max, l0), 0);
  ps.sort_by_kind();
}

}  // namespace mpsfsi::test
