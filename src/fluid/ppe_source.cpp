// SPDX-License-Identifier: MIT
#include "fluid/ppe_source.hpp"

#include "core/parallel.hpp"

#include <cmath>

namespace mpsfsi {

template <int Dim>
void source_velocity(std::span<const Vec<Dim>> u, Range fluid, const Vec<Dim>& g, Real dt, std::span<Vec<Dim>> v) {
  const Vec<Dim> dv = dt * g;
  for_each_index(0, static_cast<Index>(u.size()), [&](Index i) { v[i] = fluid.contains(i) ? u[i] : Vec<Dim>(u[i] + dv); });
}

template <int Dim>
void velocity_divergence(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, const NeighborList& nl,
                         const Weight& w, Real n0, std::span<const PpeRole> roles, std::span<Real> out, Range fluid) {
  const Real re2 = w.re * w.re;
  const Real c = Dim / n0;
  for_each_index(0, static_cast<Index>(x.size()), [&](Index i) {
    if (!is_ppe_unknown(roles[i])) {
      out[i] = 0;
      return;
    }
    const bool boundary_row = !fluid.contains(i);
    Real s = 0;
    for (const Index j : nl[i]) {
      if (boundary_row && !fluid.contains(j)) continue;
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= re2 || !(r2 > 0)) continue;
      s += (u[j] - u[i]).dot(rij) * w.value(std::sqrt(r2)) / r2;
    }
    out[i] = c * s;
  });
}

template <int Dim>
void number_density_rate(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, const NeighborList& nl,
                         const Weight& w, Index end, std::span<Real> out, Range fluid) {
  const Real re2 = w.re * w.re;
  for_each_index(0, end, [&](Index i) {
    const bool boundary_row = !fluid.contains(i);
    Real s = 0;
    for (const Index j : nl[i]) {
      if (boundary_row && !fluid.contains(j)) continue;
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= re2 || !(r2 > 0)) continue;
      const Real r = std::sqrt(r2);
      s += w.derivative(r) * rij.dot(u[j] - u[i]) / r;
    }
    out[i] = s;
  });
}

void mixed_source(std::span<const PpeRole> roles, std::span<const Real> divergence, std::span<const Real> n_star,
                  Real n0, Real rho, Real dt, Real gamma, std::span<Real> rhs, std::span<const Real> eos_pressure,
                  Real k_eos) {
  const Real a = (1 - gamma) * rho / dt;
  const Real b = gamma * rho / (dt * dt);
  for_each_index(0, static_cast<Index>(roles.size()), [&](Index i) {
    const Real eps = eos_pressure.empty() ? Real(0) : k_eos * eos_pressure[i];
    rhs[i] = is_ppe_unknown(roles[i]) ? a * divergence[i] - b * ((n_star[i] - n0) / n0 - eps) : 0;
  });
}

void hs_ecs_source(std::span<const PpeRole> roles, std::span<const Real> dndt_star, std::span<const Real> n_k,
                   std::span<const Real> dndt_k, Real n0, Real rho, Real dt, std::span<Real> rhs,
                   std::span<const Real> eos_pressure, Real k_eos) {
  const Real c = -rho / (n0 * dt);
  for_each_index(0, static_cast<Index>(roles.size()), [&](Index i) {
    if (!is_ppe_unknown(roles[i])) {
      rhs[i] = 0;
      return;
    }
    const Real dev = n_k[i] - n0 * (1 + (eos_pressure.empty() ? Real(0) : k_eos * eos_pressure[i]));
    const Real ecs = (std::abs(dev) / n0) * dndt_k[i] + (std::abs(dndt_k[i]) * dt / n0) * dev / dt;
    rhs[i] = c * (dndt_star[i] + ecs);
  });
}

template void source_velocity<2>(std::span<const Vec<2>>, Range, const Vec<2>&, Real, std::span<Vec<2>>);
template void source_velocity<3>(std::span<const Vec<3>>, Range, const Vec<3>&, Real, std::span<Vec<3>>);
template void velocity_divergence<2>(std::span<const Vec<2>>, std::span<const Vec<2>>, const NeighborList&,
                                     const Weight&, Real, std::span<const PpeRole>, std::span<Real>, Range);
template void velocity_divergence<3>(std::span<const Vec<3>>, std::span<const Vec<3>>, const NeighborList&,
                                     const Weight&, Real, std::span<const PpeRole>, std::span<Real>, Range);
template void number_density_rate<2>(std::span<const Vec<2>>, std::span<const Vec<2>>, const NeighborList&,
                                     const Weight&, Index, std::span<Real>, Range);
template void number_density_rate<3>(std::span<const Vec<3>>, std::span<const Vec<3>>, const NeighborList&,
                                     const Weight&, Index, std::span<Real>, Range);

}  // namespace mpsfsi
