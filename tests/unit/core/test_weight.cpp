// SPDX-License-Identifier: MIT
// MPS weight functions (method.md §1.1) and the reference values n0, lambda0, N0 (§1.2).
#include "core/mps_operators.hpp"
#include "core/weight.hpp"
#include "unit/core/lattice_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace mpsfsi;

namespace {

constexpr WeightFunction kFunctions[] = {WeightFunction::KoshizukaOka, WeightFunction::Lee};

}  // namespace

// w(re) = 0 and w = 0 beyond re (compact support); w > 0 on (0, re); w decreases monotonically.
TEST(Weight, VanishesAtAndBeyondRePositiveAndDecreasingInside) {
  for (const auto f : kFunctions) {
    const Weight w{f, 0.021};
    EXPECT_EQ(w.value(w.re), 0.0);
    EXPECT_EQ(w.value(1.5 * w.re), 0.0);
    EXPECT_EQ(w.derivative(w.re), 0.0);
    EXPECT_EQ(w.second_derivative(w.re), 0.0);
    Real prev = w.value(1e-3 * w.re);
    for (int k = 2; k < 1000; ++k) {
      const Real r = k * 1e-3 * w.re;
      EXPECT_GT(w.value(r), 0.0) << "r/re = " << r / w.re;
      EXPECT_LT(w.value(r), prev) << "r/re = " << r / w.re;
      prev = w.value(r);
    }
    // Just inside re the kernel tends to 0 continuously (no jump at the cut-off).
    EXPECT_LT(w.value(w.re * (1 - 1e-9)), 1e-8);
  }
}

// Lee et al. (2011) kernel is finite at r = 0: w(0) = re/(0.15 re) - 1 = 1/0.15 - 1.
TEST(Weight, LeeKernelValueAtOriginIsOneOver0p15MinusOne) {
  const Weight w{WeightFunction::Lee, 2.1e-3};
  EXPECT_NEAR(w.value(0), 1 / 0.15 - 1, 1e-12);
  // and it is scale-free: w(r) depends on r/re only.
  const Weight w2{WeightFunction::Lee, 7.0};
  EXPECT_NEAR(w.value(0.37 * w.re), w2.value(0.37 * w2.re), 1e-12);
}

// Koshizuka-Oka: w(r) = re/r - 1 exactly, e.g. w(re/2) = 1.
TEST(Weight, KoshizukaOkaClosedForm) {
  const Weight w{WeightFunction::KoshizukaOka, 3.0};
  EXPECT_DOUBLE_EQ(w.value(1.5), 1.0);
  EXPECT_DOUBLE_EQ(w.value(1.0), 2.0);
  EXPECT_DOUBLE_EQ(w.derivative(1.0), -3.0);
  EXPECT_DOUBLE_EQ(w.second_derivative(1.0), 6.0);
}

// dw/dr and d2w/dr2 match central finite differences of w (relative error ~ h^2 ~ 1e-8).
TEST(Weight, DerivativesMatchCentralFiniteDifferences) {
  for (const auto f : kFunctions) {
    const Weight w{f, 0.03};
    for (const Real s : {0.1, 0.25, 0.5, 0.75, 0.9}) {
      const Real r = s * w.re;
      const Real h = 1e-5 * r;  // step relative to r: truncation error ~ (h/r)^2
      const Real d1 = (w.value(r + h) - w.value(r - h)) / (2 * h);
      EXPECT_NEAR(w.derivative(r), d1, 1e-7 * std::abs(w.derivative(r))) << "r/re = " << s;
      const Real h2 = 1e-4 * r;
      const Real d2 = (w.derivative(r + h2) - w.derivative(r - h2)) / (2 * h2);
      EXPECT_NEAR(w.second_derivative(r), d2, 1e-6 * std::abs(w.second_derivative(r))) << "r/re = " << s;
    }
  }
}

// Scene names parse; unknown names are rejected with a message naming the valid choices.
TEST(Weight, ParseWeightFunctionAcceptsKnownNamesOnly) {
  EXPECT_EQ(parse_weight_function("koshizuka_oka"), WeightFunction::KoshizukaOka);
  EXPECT_EQ(parse_weight_function("lee"), WeightFunction::Lee);
  EXPECT_THROW(parse_weight_function("wendland"), std::invalid_argument);
}

// N0 = number of lattice offsets o != 0 with |o| < re/l0, counted by hand:
//   2D, re = 2.1: |o|^2 in {1, 2, 4}           -> 4 + 4 + 4           = 12
//   2D, re = 3.1: |o|^2 in {1, 2, 4, 5, 8, 9}  -> 4 + 4 + 4 + 8 + 4 + 4 = 28
//   3D, re = 2.1: |o|^2 in {1, 2, 3, 4}        -> 6 + 12 + 8 + 6      = 32
TEST(ReferenceDensity, LatticeNeighbourCountMatchesHandCount) {
  const Real l0 = 0.01;
  EXPECT_EQ(lattice_reference_density<2>(l0, {WeightFunction::KoshizukaOka, 2.1 * l0}).neighbor_count, 12);
  EXPECT_EQ(lattice_reference_density<2>(l0, {WeightFunction::KoshizukaOka, 3.1 * l0}).neighbor_count, 28);
  EXPECT_EQ(lattice_reference_density<3>(l0, {WeightFunction::Lee, 2.1 * l0}).neighbor_count, 32);
}

// n0 = sum_o w(|o| l0) and lambda0 = sum_o |o|^2 l0^2 w / n0, written out for the 2D
// Koshizuka-Oka kernel at re = 2.1 l0 (shells r = 1, sqrt 2, 2 with 4 offsets each).
TEST(ReferenceDensity, LatticeValuesMatchClosedFormShellSums2D) {
  const Real l0 = 0.002;
  const Weight w{WeightFunction::KoshizukaOka, 2.1 * l0};
  const Real w1 = 2.1 - 1, w2 = 2.1 / std::sqrt(2.0) - 1, w4 = 2.1 / 2 - 1;
  const Real n0 = 4 * (w1 + w2 + w4);
  const Real lambda0 = 4 * (1 * w1 + 2 * w2 + 4 * w4) * l0 * l0 / n0;
  const auto ref = lattice_reference_density<2>(l0, w);
  EXPECT_NEAR(ref.n0, n0, 1e-12 * n0);
  EXPECT_NEAR(ref.lambda0, lambda0, 1e-12 * lambda0);
}

// The ideal-lattice reference values equal the ones measured at an interior particle of a
// generated lattice block (the lattice function is what the scene's first particle would give).
template <int Dim>
void expect_lattice_matches_generated(WeightFunction f, Real re_over_l0, int n) {
  const Real l0 = 1.3e-3;
  const Weight w{f, re_over_l0 * l0};
  const auto x = test::lattice_block<Dim>(n, l0, Vec<Dim>::Constant(-0.7));
  const auto nl = test::brute_force_neighbors<Dim>(x, w.re);
  const auto ideal = lattice_reference_density<Dim>(l0, w);
  const auto interior = test::interior_particles<Dim>(n, re_over_l0);
  ASSERT_FALSE(interior.empty());
  for (const Index i : interior) {
    const auto measured = particle_reference_density<Dim>(x, nl, i, w);
    EXPECT_NEAR(measured.n0, ideal.n0, 1e-10 * ideal.n0);
    EXPECT_NEAR(measured.lambda0, ideal.lambda0, 1e-10 * ideal.lambda0);
    EXPECT_EQ(measured.neighbor_count, ideal.neighbor_count);
  }
  // A particle on the free face sees fewer neighbours and a smaller density.
  const auto edge = test::free_edge_particles<Dim>(n, 1, re_over_l0);
  ASSERT_FALSE(edge.empty());
  const auto measured = particle_reference_density<Dim>(x, nl, edge.front(), w);
  EXPECT_LT(measured.n0, 0.8 * ideal.n0);
  EXPECT_LT(measured.neighbor_count, ideal.neighbor_count);
}

TEST(ReferenceDensity, IdealLatticeEqualsInteriorOfGeneratedLattice2D) {
  for (const auto f : kFunctions) {
    expect_lattice_matches_generated<2>(f, 2.1, 11);
    expect_lattice_matches_generated<2>(f, 3.1, 11);
  }
}

TEST(ReferenceDensity, IdealLatticeEqualsInteriorOfGeneratedLattice3D) {
  for (const auto f : kFunctions) expect_lattice_matches_generated<3>(f, 2.1, 7);
}

// number_density and neighbor_count at every particle agree with particle_reference_density.
TEST(ReferenceDensity, NumberDensityAndCountAgreeWithPerParticleSums) {
  const Real l0 = 0.01;
  const Weight w{WeightFunction::Lee, 2.1 * l0};
  const auto x = test::perturbed(test::lattice_block<2>(9, l0), 0.2 * l0, 7);
  const auto nl = test::brute_force_neighbors<2>(x, w.re * 1.2);  // list radius > re is allowed
  std::vector<Real> n(x.size(), -1), c(x.size(), -1);
  const Range all{0, static_cast<Index>(x.size())};
  number_density<2>(x, nl, w, all, n);
  neighbor_count<2>(x, nl, w, all, c);
  for (Index i = 0; i < x.size(); ++i) {
    const auto ref = particle_reference_density<2>(x, nl, i, w);
    EXPECT_DOUBLE_EQ(n[i], ref.n0);
    EXPECT_EQ(c[i], ref.neighbor_count);
  }
}

// Mismatched sizes are reported, not silently read out of bounds.
TEST(ReferenceDensity, SizeMismatchThrows) {
  const Weight w{WeightFunction::KoshizukaOka, 2.1};
  const auto x = test::lattice_block<2>(4, 1.0);
  const auto nl = test::brute_force_neighbors<2>(x, w.re);
  std::vector<Real> small(3);
  EXPECT_THROW(number_density<2>(x, nl, w, {0, 16}, small), std::invalid_argument);
  std::vector<Real> out(16);
  EXPECT_THROW(number_density<2>(x, nl, w, {0, 17}, out), std::invalid_argument);
  EXPECT_THROW(lattice_reference_density<2>(0.0, w), std::invalid_argument);
}

// The strain sensitivity K of the number density is what a compression does to n: scale the ideal
// lattice by (1 - e), uniformly or along one axis, and measure n directly (no derivative of w used):
//   uniform:  (n - n0)/n0 = K d e,   uniaxial: (n - n0)/n0 = K e   (dV/V = -d e or -e),
// to first order in e (e = 1e-6 here, so the central difference is exact to ~1e-9). The values of the
// Koshizuka-Oka kernel at re = 2.1 l0 by hand, K = sum(re/r) / (d sum(re/r - 1)) over the shells:
//   2D: r = 1, sqrt 2, 2 (4 each): 2.1 (4 + 2.828 + 2) / (2 (18.54 - 12)) = 1.417
//   3D: r = 1, sqrt 2, sqrt 3, 2 (6, 12, 8, 6): 2.1 x 22.10 / (3 (46.42 - 32)) = 1.073
template <int Dim>
Real measured_strain_response(const Weight& w, Real l0, Real e, bool uniaxial) {
  // The centre particle of a lattice block (test::lattice_block) wider than 2 re, scaled by (1 - e).
  const int m = static_cast<int>(std::ceil(w.re / l0)) + 1, n = 2 * m + 1;
  std::vector<Vec<Dim>> x = test::lattice_block<Dim>(n, l0, Vec<Dim>::Constant(-m * l0));
  for (auto& p : x)
    for (int a = 0; a < Dim; ++a)
      if (!uniaxial || a == 0) p[a] *= 1 - e;
  const Vec<Dim> centre = Vec<Dim>::Zero();
  Real sum = 0;
  for (const auto& p : x) {
    const Real r = (p - centre).norm();
    if (r > 0 && r < w.re) sum += w.value(r);
  }
  return sum;
}

template <int Dim>
void expect_strain_sensitivity(WeightFunction f, Real re_l0, Real by_hand) {
  const Real l0 = 0.01, e = 1e-6;
  const Weight w{f, re_l0 * l0};
  const auto ref = lattice_reference_density<Dim>(l0, w);
  for (const bool uniaxial : {false, true}) {
    const Real dn = (measured_strain_response<Dim>(w, l0, e, uniaxial) - measured_strain_response<Dim>(w, l0, -e, uniaxial)) /
                    (2 * ref.n0);
    const Real volumetric = uniaxial ? e : Dim * e;
    EXPECT_NEAR(dn / volumetric, ref.strain_sensitivity, 1e-6 * ref.strain_sensitivity)
        << "dim " << Dim << " re " << re_l0 << (uniaxial ? " uniaxial" : " uniform");
  }
  if (by_hand > 0) {
    EXPECT_NEAR(ref.strain_sensitivity, by_hand, 5e-4);
  }
}

TEST(ReferenceDensity, StrainSensitivityIsTheMeasuredResponseOfNToACompression) {
  expect_strain_sensitivity<2>(WeightFunction::KoshizukaOka, 2.1, 1.417);
  expect_strain_sensitivity<3>(WeightFunction::KoshizukaOka, 2.1, 1.073);
  expect_strain_sensitivity<2>(WeightFunction::KoshizukaOka, 3.1, 0);
  expect_strain_sensitivity<2>(WeightFunction::Lee, 2.1, 0);
  expect_strain_sensitivity<3>(WeightFunction::Lee, 2.1, 0);
}
