// SPDX-License-Identifier: MIT
#include "fluid/artificial_viscosity.hpp"

#include "core/parallel.hpp"

#include <cmath>

namespace mpsfsi {

template <int Dim>
void artificial_viscosity_acceleration(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, const NeighborList& nl,
                                       const Weight& w, Real n0, Real lambda0, Real nu_art_m2_s, Range fluid,
                                       std::span<Vec<Dim>> accel) {
  const Real re2 = w.re * w.re;
  const Real c = nu_art_m2_s * (Dim + 2) * 2 * Dim / (lambda0 * n0);
  for_each_index(fluid.begin, fluid.end, [&](Index i) {
    Vec<Dim> a = Vec<Dim>::Zero();
    for (const Index j : nl[i]) {
      if (!fluid.contains(j)) continue;
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= re2 || !(r2 > 0)) continue;
      const Real approach = (u[j] - u[i]).dot(rij);
      if (approach >= 0) continue;
      a += (approach / r2) * w.value(std::sqrt(r2)) * rij;  // (u_ij . e) e w
    }
    accel[i] = c * a;
  });
}

template void artificial_viscosity_acceleration<2>(std::span<const Vec<2>>, std::span<const Vec<2>>, const NeighborList&,
                                                   const Weight&, Real, Real, Real, Range, std::span<Vec<2>>);
template void artificial_viscosity_acceleration<3>(std::span<const Vec<3>>, std::span<const Vec<3>>, const NeighborList&,
                                                   const Weight&, Real, Real, Real, Range, std::span<Vec<3>>);

}  // namespace mpsfsi
