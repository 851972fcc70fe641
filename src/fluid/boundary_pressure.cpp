// SPDX-License-Identifier: MIT
#include "fluid/boundary_pressure.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace mpsfsi {

Index clamp_negative_pressure(std::span<const PpeRole> roles, std::span<Real> p) {
  const Index n = static_cast<Index>(p.size());
  const Index clamped = reduce_sum<Index>(0, n, Index{0}, [&](Index i) {
    return has_ppe_pressure(roles[i]) && p[i] < 0 ? Index{1} : Index{0};
  });
  for_each_index(0, n, [&](Index i) {
    if (has_ppe_pressure(roles[i]) && p[i] < 0) p[i] = 0;
  });
  return clamped;
}

template <int Dim>
void extrapolate_excluded_pressure(std::span<const Vec<Dim>> x, const NeighborList& nl, std::span<const PpeRole> roles,
                                   const Weight& w, Real rho, const Vec<Dim>& g, bool clamp, std::span<Real> p) {
  const Real re2 = w.re * w.re;
  for_each_index(0, static_cast<Index>(x.size()), [&](Index e) {
    if (roles[e] == PpeRole::Excluded) {
      Real sw = 0, sp = 0;
      for (const Index j : nl[e]) {
        if (!has_ppe_pressure(roles[j])) continue;
        const Vec<Dim> rje = nl.separation<Dim>(x[j], x[e]);
        const Real r2 = rje.squaredNorm();
        if (r2 >= re2 || !(r2 > 0)) continue;
        const Real wij = w.value(std::sqrt(r2));
        sw += wij;
        sp += wij * (p[j] + rho * g.dot(rje));
      }
      Real pe = sw > 0 ? sp / sw : 0;
      if (clamp) pe = std::max(pe, Real{0});
      p[e] = pe;
    } else if (roles[e] == PpeRole::Isolated) {
      p[e] = 0;
    }
  });
}

template void extrapolate_excluded_pressure<2>(std::span<const Vec<2>>, const NeighborList&, std::span<const PpeRole>,
                                               const Weight&, Real, const Vec<2>&, bool, std::span<Real>);
template void extrapolate_excluded_pressure<3>(std::span<const Vec<3>>, const NeighborList&, std::span<const PpeRole>,
                                               const Weight&, Real, const Vec<3>&, bool, std::span<Real>);

}  // namespace mpsfsi
