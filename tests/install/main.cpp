// SPDX-License-Identifier: MIT
// Downstream consumer of the installed mpsfsi package (tests/install/check-install.sh).
#include "core/particles.hpp"
#include "core/geometry.hpp"
#include <cstdio>
int main() {
  mpsfsi::ParticleSystem<2> ps;
  auto pts = mpsfsi::fill_box<2>(mpsfsi::Vec<2>(0, 0), mpsfsi::Vec<2>(1, 1), 0.1);
  ps.add_particles(mpsfsi::Kind::Fluid, pts, 0);
  std::printf("%u\n", ps.size());
  return ps.size() == 100 ? 0 : 1;
}
