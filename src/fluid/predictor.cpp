// SPDX-License-Identifier: MIT
#include "fluid/predictor.hpp"

#include "core/parallel.hpp"

#include <cmath>

namespace mpsfsi {

template <int Dim>
void predict_velocity(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, const NeighborList& nl,
                      const ViscousLaplacian<Dim>& lap, Real nu_m2_s, const Vec<Dim>& g, Real dt, Range fluid,
                      std::span<Vec<Dim>> u_star, const SolidPairReaction<Dim>* solid) {
  if (nu_m2_s == 0) {
    for_each_index(fluid, [&](Index i) { u_star[i] = u[i] + dt * g; });
    return;
  }
  const Real re2 = lap.weight.re * lap.weight.re;
  for_each_index(fluid, [&](Index i) {
    // nu <lap u>_i = nu sum_j a_ij (u_j - u_i): a_ij = a_ji, so the viscous pair forces cancel.
    Vec<Dim> s = Vec<Dim>::Zero();
    for (const Index j : nl[i]) {
      if (solid && solid->partner(j)) continue;  // the pass over the solid below supplies it
      const Real r2 = nl.separation<Dim>(x[i], x[j]).squaredNorm();
      if (r2 >= re2) continue;
      s += laplacian_pair_coefficient<Dim>(lap.form, lap.weight, std::sqrt(r2), lap.n0, lap.lambda0) * (u[j] - u[i]);
    }
    u_star[i] = u[i] + dt * (nu_m2_s * s + g);
  });
  if (!solid) return;
  // Fluid-solid pairs, once each: du_f = dt nu a_fs (u_s - u_f) (a_fs = a_sf), the solid gets
  // -m_f du_f = dt nu m_f a_fs (u_f - u_s): the fluid drags the solid (solid_pair_reaction.hpp).
  solid->for_each_pair(x, nl, fluid, re2, [&](Index k, Index f, const Vec<Dim>&, Real r2) {
    const Vec<Dim> change =
        (dt * nu_m2_s * laplacian_pair_coefficient<Dim>(lap.form, lap.weight, std::sqrt(r2), lap.n0, lap.lambda0)) *
        (u[k] - u[f]);
    u_star[f] += change;
    solid->react(k, change);
  });
}

template <int Dim>
Real advance_positions(std::span<const Vec<Dim>> x_old, std::span<const Vec<Dim>> u, Real dt, Range fluid,
                       std::span<Vec<Dim>> x) {
  for_each_index(fluid, [&](Index i) { x[i] = x_old[i] + dt * u[i]; });
  return reduce_max(fluid.begin, fluid.end, [&](Index i) { return (x[i] - x_old[i]).norm(); }, 0.0);
}

template void predict_velocity<2>(std::span<const Vec<2>>, std::span<const Vec<2>>, const NeighborList&,
                                  const ViscousLaplacian<2>&, Real, const Vec<2>&, Real, Range, std::span<Vec<2>>,
                                  const SolidPairReaction<2>*);
template void predict_velocity<3>(std::span<const Vec<3>>, std::span<const Vec<3>>, const NeighborList&,
                                  const ViscousLaplacian<3>&, Real, const Vec<3>&, Real, Range, std::span<Vec<3>>,
                                  const SolidPairReaction<3>*);
template Real advance_positions<2>(std::span<const Vec<2>>, std::span<const Vec<2>>, Real, Range, std::span<Vec<2>>);
template Real advance_positions<3>(std::span<const Vec<3>>, std::span<const Vec<3>>, Real, Range, std::span<Vec<3>>);

}  // namespace mpsfsi
