// SPDX-License-Identifier: MIT
#include "fluid/fluid_reference.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mpsfsi {

template <int Dim>
FluidReference ideal_lattice_reference(const FluidKernels& kernels, Real l0) {
  FluidReference ref;
  ref.number_density = lattice_reference_density<Dim>(l0, kernels.number_density);
  ref.gradient = lattice_reference_density<Dim>(l0, kernels.gradient);
  ref.laplacian = lattice_reference_density<Dim>(l0, kernels.laplacian);
  ref.from_ideal_lattice = true;
  return ref;
}

template <int Dim>
FluidReference measure_fluid_reference(std::span<const Vec<Dim>> x, Range fluid, const NeighborList& nl,
                                       const FluidKernels& kernels, Real l0) {
  if (fluid.empty()) throw std::invalid_argument("measure_fluid_reference: the scene has no fluid particles");
  if (nl.size() != x.size() || nl.radius < kernels.max_re())
    throw std::invalid_argument("measure_fluid_reference: neighbour list does not cover all particles with radius >= max re");
  const Real re_max = kernels.max_re();
  const Weight wmax{kernels.number_density.function, re_max};
  std::vector<Real> count(x.size(), 0), n(x.size(), 0);
  neighbor_count<Dim>(x, nl, wmax, fluid, count);
  number_density<Dim>(x, nl, kernels.number_density, fluid, n);

  const Real best = reduce_max(fluid.begin, fluid.end, [&](Index i) { return count[i]; });
  std::vector<Index> candidates;
  for (Index i = fluid.begin; i < fluid.end; ++i)
    if (count[i] == best) candidates.push_back(i);
  // Median of n among the candidates (ties: lowest index, so the choice is deterministic).
  std::stable_sort(candidates.begin(), candidates.end(), [&](Index a, Index b) { return n[a] < n[b]; });
  const Index chosen = candidates[(candidates.size() - 1) / 2];

  const ReferenceDensity lattice_max = lattice_reference_density<Dim>(l0, wmax);
  if (best < lattice_max.neighbor_count) return ideal_lattice_reference<Dim>(kernels, l0);

  FluidReference ref;
  ref.number_density = particle_reference_density<Dim>(x, nl, chosen, kernels.number_density);
  ref.gradient = particle_reference_density<Dim>(x, nl, chosen, kernels.gradient);
  ref.laplacian = particle_reference_density<Dim>(x, nl, chosen, kernels.laplacian);
  ref.particle = chosen;
  ref.from_ideal_lattice = false;
  return ref;
}

template FluidReference ideal_lattice_reference<2>(const FluidKernels&, Real);
template FluidReference ideal_lattice_reference<3>(const FluidKernels&, Real);
template FluidReference measure_fluid_reference<2>(std::span<const Vec<2>>, Range, const NeighborList&,
                                                   const FluidKernels&, Real);
template FluidReference measure_fluid_reference<3>(std::span<const Vec<3>>, Range, const NeighborList&,
                                                   const FluidKernels&, Real);

}  // namespace mpsfsi
