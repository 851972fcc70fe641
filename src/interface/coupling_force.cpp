// SPDX-License-Identifier: MIT
#include "interface/coupling_force.hpp"

#include "core/cell_list_search.hpp"
#include "core/parallel.hpp"

#include <cmath>
#include <vector>

namespace mpsfsi {

template <int Dim>
Vec<Dim> fluid_solid_pair_acceleration(const Vec<Dim>& r_fs, Real p_f, Real p_s, const CouplingForceTerms& terms) {
  return pressure_pair_term<Dim>(r_fs, p_f, p_s, -Real(Dim) / (terms.n0 * terms.density_kg_m3), terms.weight);
}

template <int Dim>
CouplingForceResult<Dim> apply_coupling_force(std::span<const Vec<Dim>> x, std::span<const Real> p, const NeighborList& nl,
                                         Range fluid, Range solid, const CouplingForceTerms& terms,
                                         std::span<Vec<Dim>> fluid_accel, std::span<Vec<Dim>> solid_force) {
  CouplingForceResult<Dim> result;
  const Real re2 = terms.weight.re * terms.weight.re;
  // Serial on purpose: the pairs are few (interface layers only) and a fluid particle can touch
  // several solid particles, so a parallel loop over s would race on fluid_accel[f].
  for (Index s = solid.begin; s < solid.end; ++s) {
    Vec<Dim> force = Vec<Dim>::Zero();
    for (const Index f : nl[s]) {
      if (!fluid.contains(f)) continue;
      const Vec<Dim> r_fs = nl.separation<Dim>(x[f], x[s]);
      if (r_fs.squaredNorm() >= re2) continue;
      const Vec<Dim> a = fluid_solid_pair_acceleration<Dim>(r_fs, p[f], p[s], terms);  // once per pair
      fluid_accel[f] += a;
      result.fluid_acceleration_sum += a;
      force -= terms.fluid_mass_kg * a;
      ++result.pairs;
    }
    solid_force[s - solid.begin] = force;
  }
  return result;
}

template <int Dim>
Vec<Dim> fluid_pressure_force_on_body(std::span<const Vec<Dim>> x, std::span<const Real> p, Range fluid,
                                      std::span<const Index> body, Real fluid_volume, const Weight& weight, Real n0,
                                      const PeriodicAxes& periodic) {
  // The fluid and the body gathered (fluid first), one cell list over them.
  std::vector<Index> index;
  for (Index i = fluid.begin; i < fluid.end; ++i) index.push_back(i);
  const auto n_fluid = static_cast<Index>(index.size());
  index.insert(index.end(), body.begin(), body.end());
  std::vector<Vec<Dim>> xs(index.size());
  for (std::size_t m = 0; m < index.size(); ++m) xs[m] = x[index[m]];
  CellListSearch<Dim> search;
  search.set_periodic(periodic);
  NeighborList nl;
  search.build(xs, weight.re, nl);
  const Real c = fluid_volume * Dim / n0;
  return reduce_sum<Vec<Dim>>(0, n_fluid, Vec<Dim>::Zero(), [&](Index m) -> Vec<Dim> {
    Vec<Dim> f = Vec<Dim>::Zero();
    const Real pf = p[index[m]];
    for (const Index q : nl[m])
      if (q >= n_fluid) f += pressure_pair_term<Dim>(nl.separation<Dim>(xs[m], xs[q]), pf, p[index[q]], c, weight);  // on the body
    return f;
  });
}

template Vec<2> fluid_solid_pair_acceleration<2>(const Vec<2>&, Real, Real, const CouplingForceTerms&);
template Vec<3> fluid_solid_pair_acceleration<3>(const Vec<3>&, Real, Real, const CouplingForceTerms&);
template CouplingForceResult<2> apply_coupling_force<2>(std::span<const Vec<2>>, std::span<const Real>, const NeighborList&,
                                                     Range, Range, const CouplingForceTerms&, std::span<Vec<2>>,
                                                     std::span<Vec<2>>);
template CouplingForceResult<3> apply_coupling_force<3>(std::span<const Vec<3>>, std::span<const Real>, const NeighborList&,
                                                     Range, Range, const CouplingForceTerms&, std::span<Vec<3>>,
                                                     std::span<Vec<3>>);
template Vec<2> fluid_pressure_force_on_body<2>(std::span<const Vec<2>>, std::span<const Real>, Range,
                                                std::span<const Index>, Real, const Weight&, Real, const PeriodicAxes&);
template Vec<3> fluid_pressure_force_on_body<3>(std::span<const Vec<3>>, std::span<const Real>, Range,
                                                std::span<const Index>, Real, const Weight&, Real, const PeriodicAxes&);

}  // namespace mpsfsi
