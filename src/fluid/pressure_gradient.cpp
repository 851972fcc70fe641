// SPDX-License-Identifier: MIT
#include "fluid/pressure_gradient.hpp"

#include "core/mps_operators.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mpsfsi {

template <int Dim>
void pressure_gradient_acceleration(std::span<const Vec<Dim>> x, const NeighborList& nl, std::span<const Real> p,
                                    Range fluid, const PressureGradientTerms& terms, std::span<Real> p_hat,
                                    std::span<Vec<Dim>> accel) {
  const Real re2 = terms.weight.re * terms.weight.re;
  const Index n = static_cast<Index>(x.size());
  // Local minimum phat over i and its neighbours inside re (all particles: CMPS needs phat_j too).
  for_each_index(0, n, [&](Index i) {
    Real m = p[i];
    for (const Index j : nl[i])
      if (nl.separation<Dim>(x[i], x[j]).squaredNorm() < re2) m = std::min(m, p[j]);
    p_hat[i] = m;
  });

  std::vector<Mat<Dim>> C;
  std::vector<std::uint8_t> ok;
  if (terms.form == PressureGradientForm::Corrected) {
    C.assign(n, Mat<Dim>::Identity());
    ok.assign(n, 0);
    corrective_matrix<Dim>(x, nl, terms.weight, terms.n0, terms.gc_min_rcond, fluid, C, ok);
  }

  const Real c = -Real(Dim) / (terms.n0 * terms.density_kg_m3);
  const Real c_gc = -1 / (terms.n0 * terms.density_kg_m3);
  for_each_index(fluid, [&](Index i) {
    // Next to a coupled (solid) particle: symmetric sum over the other pairs, coupled pairs skipped.
    bool touches_coupled = false;
    if (!terms.coupled.empty())
      for (const Index j : nl[i])
        if (terms.coupled.contains(j) && nl.separation<Dim>(x[i], x[j]).squaredNorm() < re2) {
          touches_coupled = true;
          break;
        }
    const bool corrected = !touches_coupled && terms.form == PressureGradientForm::Corrected && ok[i] != 0;
    Vec<Dim> s = Vec<Dim>::Zero();
    for (const Index j : nl[i]) {
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= re2 || !(r2 > 0)) continue;
      if (touches_coupled) {
        if (!terms.coupled.contains(j)) s += ((p[i] + p[j]) * terms.weight.value(std::sqrt(r2)) / r2) * rij;
        continue;
      }
      Real diff;
      switch (terms.form) {
        case PressureGradientForm::Antisymmetric: diff = (p[i] + p[j]) - (p_hat[i] + p_hat[j]); break;
        case PressureGradientForm::SymmetricSum: diff = p[i] + p[j]; break;
        case PressureGradientForm::Corrected: diff = corrected ? p[j] - p[i] : p[j] - p_hat[i]; break;
        case PressureGradientForm::Original:
        default: diff = p[j] - p_hat[i]; break;
      }
      s += (diff * terms.weight.value(std::sqrt(r2)) / r2) * rij;
    }
    accel[i] = corrected ? Vec<Dim>(c_gc * (C[i] * s)) : Vec<Dim>(c * s);
  });
}

template <int Dim>
void apply_pressure_correction(std::span<const Vec<Dim>> accel, Real dt, Range fluid, std::span<Vec<Dim>> u,
                               std::span<Vec<Dim>> x) {
  for_each_index(fluid, [&](Index i) {
    u[i] += dt * accel[i];
    x[i] += (dt * dt) * accel[i];
  });
}

template void pressure_gradient_acceleration<2>(std::span<const Vec<2>>, const NeighborList&, std::span<const Real>,
                                                Range, const PressureGradientTerms&, std::span<Real>, std::span<Vec<2>>);
template void pressure_gradient_acceleration<3>(std::span<const Vec<3>>, const NeighborList&, std::span<const Real>,
                                                Range, const PressureGradientTerms&, std::span<Real>, std::span<Vec<3>>);
template void apply_pressure_correction<2>(std::span<const Vec<2>>, Real, Range, std::span<Vec<2>>, std::span<Vec<2>>);
template void apply_pressure_correction<3>(std::span<const Vec<3>>, Real, Range, std::span<Vec<3>>, std::span<Vec<3>>);

}  // namespace mpsfsi
