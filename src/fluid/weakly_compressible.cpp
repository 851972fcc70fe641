// SPDX-License-Identifier: MIT
#include "fluid/weakly_compressible.hpp"

#include "core/parallel.hpp"

#include <cmath>

namespace mpsfsi {

Real EquationOfState::pressure(Real n) const {
  const Real b = density_kg_m3 * sound_speed_m_s * sound_speed_m_s / exponent;
  if (exponent == 1) return b * (n / n0 - 1);
  return b * (std::pow(n / n0, exponent) - 1);
}

Real EquationOfState::number_density(Real p_pa) const {
  const Real b = density_kg_m3 * sound_speed_m_s * sound_speed_m_s / exponent;
  if (exponent == 1) return n0 * (1 + p_pa / b);
  return n0 * std::pow(1 + p_pa / b, 1 / exponent);
}

template <int Dim>
void number_density_diffusion(std::span<const Vec<Dim>> x, const NeighborList& nl, std::span<const Real> n,
                              std::span<const PpeRole> roles, Range fluid, const Weight& w_lap, Real n0,
                              Real n0_laplacian, Real lambda0_laplacian, Real coefficient_m2_s, const Vec<Dim>& g, Real sound_speed_m_s,
                              std::span<Real> out) {
  const Real re2 = w_lap.re * w_lap.re;
  const Real c = coefficient_m2_s * 2 * Dim / (lambda0_laplacian * n0_laplacian);
  const Vec<Dim> hydro = n0 * g / (sound_speed_m_s * sound_speed_m_s);  // n_H,j - n_H,i = hydro . r_ij
  for_each_index(0, static_cast<Index>(x.size()), [&](Index i) {
    if (!fluid.contains(i) || roles[i] == PpeRole::Isolated || coefficient_m2_s == 0) {
      out[i] = 0;
      return;
    }
    Real s = 0;
    for (const Index j : nl[i]) {
      if (!fluid.contains(j) || roles[j] == PpeRole::Isolated) continue;
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= re2 || !(r2 > 0)) continue;
      s += (n[j] - n[i] - hydro.dot(rij)) * w_lap.value(std::sqrt(r2));
    }
    out[i] = c * s;
  });
}

template void number_density_diffusion<2>(std::span<const Vec<2>>, const NeighborList&, std::span<const Real>,
                                          std::span<const PpeRole>, Range, const Weight&, Real, Real, Real, Real,
                                          const Vec<2>&, Real, std::span<Real>);
template void number_density_diffusion<3>(std::span<const Vec<3>>, const NeighborList&, std::span<const Real>,
                                          std::span<const PpeRole>, Range, const Weight&, Real, Real, Real, Real,
                                          const Vec<3>&, Real, std::span<Real>);

}  // namespace mpsfsi
