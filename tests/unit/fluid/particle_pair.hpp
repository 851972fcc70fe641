// SPDX-License-Identifier: MIT
// Two particles at the origin and at xb with their velocities and a brute-force neighbour list:
// the fixture of the pairwise-term tests (collision, dynamic stabilisation).
#pragma once

#include "core/brute_force_search.hpp"
#include "core/neighbor_list.hpp"
#include "core/types.hpp"

#include <vector>

namespace mpsfsi::test {

struct ParticlePair {
  std::vector<Vec<2>> x, u, du;
  NeighborList nl;
};

inline ParticlePair make_pair(const Vec<2>& xb, const Vec<2>& ua, const Vec<2>& ub) {
  ParticlePair p;
  p.x = {Vec<2>(0, 0), xb};
  p.u = {ua, ub};
  p.du.resize(2);
  BruteForceSearch<2> s;
  s.build(p.x, 1.0, p.nl);
  return p;
}

}  // namespace mpsfsi::test
