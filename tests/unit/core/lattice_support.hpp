// SPDX-License-Identifier: MIT
// Test-only particle arrangements: a block of the square (2D) / cubic (3D) lattice, random
// perturbations with a fixed seed, and the particle sets "interior" and "near a free edge".
#pragma once

#include "core/brute_force_search.hpp"
#include "core/neighbor_list.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace mpsfsi::test {

/// n^Dim as an index count.
template <int Dim>
Index ipow(int n) {
  Index p = 1;
  for (int a = 0; a < Dim; ++a) p *= static_cast<Index>(n);
  return p;
}

/// Lattice block of n^Dim particles with spacing l0: x = origin + l0 * (i_1, ..., i_d), 0 <= i_a < n,
/// particle index k = i_1 + n i_2 + n^2 i_3.
template <int Dim>
std::vector<Vec<Dim>> lattice_block(int n, Real l0, const Vec<Dim>& origin = Vec<Dim>::Zero()) {
  std::vector<Vec<Dim>> x;
  std::vector<int> idx(Dim, 0);
  while (true) {
    Vec<Dim> p;
    for (int a = 0; a < Dim; ++a) p[a] = origin[a] + l0 * idx[static_cast<std::size_t>(a)];
    x.push_back(p);
    int a = 0;
    for (; a < Dim; ++a) {
      auto& ia = idx[static_cast<std::size_t>(a)];
      if (++ia < n) break;
      ia = 0;
    }
    if (a == Dim) break;
  }
  return x;
}

/// Uniform number in [-1, 1) from the 53 high bits of mt19937_64 (portable: the engine is fully
/// specified by the standard, unlike std::uniform_real_distribution).
inline Real symmetric_unit(std::mt19937_64& gen) {
  return static_cast<Real>(gen() >> 11) * 0x1.0p-52 - 1.0;
}

/// Shift every coordinate of every particle by an independent uniform amount in [-amplitude, amplitude].
template <int Dim>
std::vector<Vec<Dim>> perturbed(std::vector<Vec<Dim>> x, Real amplitude, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  for (auto& p : x)
    for (int a = 0; a < Dim; ++a) p[a] += amplitude * symmetric_unit(gen);
  return x;
}

/// Index of the lattice node i of lattice_block (for lookup of "the particle at a node").
template <int Dim>
Index block_index(const std::array<int, Dim>& node, int n) {
  Index k = 0, stride = 1;
  for (int a = 0; a < Dim; ++a) {
    k += static_cast<Index>(node[static_cast<std::size_t>(a)]) * stride;
    stride *= static_cast<Index>(n);
  }
  return k;
}

/// Lattice-node distance (in units of l0) of block particle k from the nearest face of the block in
/// each axis; returned per axis.
template <int Dim>
std::array<int, Dim> face_distance(Index k, int n) {
  std::array<int, Dim> d{};
  for (int a = 0; a < Dim; ++a) {
    const int i = static_cast<int>(k % static_cast<Index>(n));
    k /= static_cast<Index>(n);
    d[static_cast<std::size_t>(a)] = std::min(i, n - 1 - i);
  }
  return d;
}

/// Particles of a block whose lattice node lies at least `margin` (in l0) from every face: their
/// whole neighbourhood of radius < margin l0 (minus perturbation) lies inside the block.
template <int Dim>
std::vector<Index> interior_particles(int n, Real margin) {
  std::vector<Index> out;
  const Index total = ipow<Dim>(n);
  for (Index k = 0; k < total; ++k) {
    bool in = true;
    for (const int d : face_distance<Dim>(k, n)) in = in && d >= margin;
    if (in) out.push_back(k);
  }
  return out;
}

/// Particles near the free edge x_{Dim-1} = max of the block: node distance from that face < `depth`
/// (in l0), and at least `margin` from every other face. The last axis is truncated there, so their
/// neighbourhood is cut by a free surface (no particles beyond it).
template <int Dim>
std::vector<Index> free_edge_particles(int n, Real depth, Real margin) {
  std::vector<Index> out;
  const Index total = ipow<Dim>(n);
  const Index stride_last = ipow<Dim - 1>(n);
  for (Index k = 0; k < total; ++k) {
    const auto d = face_distance<Dim>(k, n);
    const int top = n - 1 - static_cast<int>(k / stride_last);
    bool in = top < depth;
    for (int a = 0; a + 1 < Dim; ++a) in = in && d[static_cast<std::size_t>(a)] >= margin;
    const int bottom = static_cast<int>(k / stride_last);
    in = in && bottom >= margin;
    if (in) out.push_back(k);
  }
  return out;
}

template <int Dim>
NeighborList brute_force_neighbors(const std::vector<Vec<Dim>>& x, Real radius) {
  BruteForceSearch<Dim> search;
  NeighborList nl;
  search.build(x, radius, nl);
  return nl;
}

}  // namespace mpsfsi::test
