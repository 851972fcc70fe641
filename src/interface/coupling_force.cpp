// SPDX-License-Identifier: MIT
#include "interface/coupling_force.hpp"

#include <cmath>

namespace mpsfsi {

template <int Dim>
Vec<Dim> fluid_solid_pair_acceleration(const Vec<Dim>& x_f, const Vec<Dim>& x_s, Real p_f, Real p_s,
                                       const CouplingForceTerms& terms) {
  const Vec<Dim> r = x_s - x_f;
  const Real r2 = r.squaredNorm();
  if (r2 >= terms.weight.re * terms.weight.re || !(r2 > 0)) return Vec<Dim>::Zero();
  const Real c = -Real(Dim) / (terms.n0 * terms.density_kg_m3);
  return (c * (p_f + p_s) * terms.weight.value(std::sqrt(r2)) / r2) * r;
}

template <int Dim>
CouplingForceResult apply_coupling_force(std::span<const Vec<Dim>> x, std::span<const Real> p, const NeighborList& nl,
                                         Range fluid, Range solid, const CouplingForceTerms& terms,
                                         std::span<Vec<Dim>> fluid_accel, std::span<Vec<Dim>> solid_force) {
  CouplingForceResult result;
  const Real re2 = terms.weight.re * terms.weight.re;
  // Serial on purpose: the pairs are few (interface layers only) and a fluid particle can touch
  // several solid particles, so a parallel loop over s would race on fluid_accel[f].
  for (Index s = solid.begin; s < solid.end; ++s) {
    Vec<Dim> force = Vec<Dim>::Zero();
    for (const Index f : nl[s]) {
      if (!fluid.contains(f) || (x[s] - x[f]).squaredNorm() >= re2) continue;
      const Vec<Dim> a = fluid_solid_pair_acceleration<Dim>(x[f], x[s], p[f], p[s], terms);  // once per pair
      fluid_accel[f] += a;
      force -= terms.fluid_mass_kg * a;
      ++result.pairs;
    }
    solid_force[s - solid.begin] = force;
  }
  return result;
}

template Vec<2> fluid_solid_pair_acceleration<2>(const Vec<2>&, const Vec<2>&, Real, Real, const CouplingForceTerms&);
template Vec<3> fluid_solid_pair_acceleration<3>(const Vec<3>&, const Vec<3>&, Real, Real, const CouplingForceTerms&);
template CouplingForceResult apply_coupling_force<2>(std::span<const Vec<2>>, std::span<const Real>, const NeighborList&,
                                                     Range, Range, const CouplingForceTerms&, std::span<Vec<2>>,
                                                     std::span<Vec<2>>);
template CouplingForceResult apply_coupling_force<3>(std::span<const Vec<3>>, std::span<const Real>, const NeighborList&,
                                                     Range, Range, const CouplingForceTerms&, std::span<Vec<3>>,
                                                     std::span<Vec<3>>);

}  // namespace mpsfsi
