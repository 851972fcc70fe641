// SPDX-License-Identifier: MIT
// Consistency of the discrete MPS operators (method.md §1.2, §4.2) on a regular lattice and on
// lattices perturbed by random shifts of 0.1, 0.2, 0.3 l0, in the interior and near a free edge,
// in 2D and 3D. Each test names the mathematical fact it checks. The error tables printed with the
// prefix "[operators]" are the numbers recorded in docs/operators.md.
#include "core/mps_operators.hpp"
#include "core/parallel.hpp"
#include "unit/core/lattice_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

using namespace mpsfsi;

namespace {

constexpr WeightFunction kFunctions[] = {WeightFunction::KoshizukaOka, WeightFunction::Lee};
constexpr Real kAmplitudes[] = {0.0, 0.1, 0.2, 0.3};
constexpr Real kReOverL0 = 2.1;
constexpr Real kMinRcond = 1e-3;
constexpr Real kRoundOff = 1e-10;  // relative error allowed for "exact" statements

const char* kernel_name(WeightFunction f) { return f == WeightFunction::Lee ? "lee" : "koshizuka_oka"; }

/// A lattice block centred on the origin, perturbed by `amp` l0 per coordinate, with its neighbour
/// list, the ideal-lattice reference values and three particle sets:
///   interior: full neighbourhood within re;  deep: full neighbourhood within 2 re (so neighbours
///   have full neighbourhoods too);  edge: within re of the truncated face x_{d-1} = max.
template <int Dim>
struct Cloud {
  Real l0 = 0.01;
  Weight w;
  std::vector<Vec<Dim>> x;
  NeighborList nl;
  ReferenceDensity ref;
  std::vector<Index> interior, deep, edge;
  [[nodiscard]] Range all() const { return {0, static_cast<Index>(x.size())}; }
};

template <int Dim>
Cloud<Dim> make_cloud(WeightFunction f, int n, Real amp, std::uint64_t seed = 20240611) {
  Cloud<Dim> c;
  c.w = {f, kReOverL0 * c.l0};
  const Vec<Dim> origin = Vec<Dim>::Constant(-0.5 * (n - 1) * c.l0);
  c.x = test::perturbed<Dim>(test::lattice_block<Dim>(n, c.l0, origin), amp * c.l0, seed);
  c.nl = test::brute_force_neighbors<Dim>(c.x, c.w.re);
  c.ref = lattice_reference_density<Dim>(c.l0, c.w);
  c.interior = test::interior_particles<Dim>(n, kReOverL0);
  c.deep = test::interior_particles<Dim>(n, 2 * kReOverL0);
  c.edge = test::free_edge_particles<Dim>(n, kReOverL0, kReOverL0);
  return c;
}

template <int Dim>
int block_size() {
  return Dim == 2 ? 21 : 11;
}

struct Stats {
  Real max = 0;
  Real rms = 0;
};

Stats stats(const std::vector<Real>& e) {
  Stats s;
  for (const Real v : e) {
    s.max = std::max(s.max, v);
    s.rms += v * v;
  }
  s.rms = e.empty() ? 0 : std::sqrt(s.rms / static_cast<Real>(e.size()));
  return s;
}

void report(const char* op, int dim, WeightFunction f, Real amp, const char* region, const char* form,
            const Stats& s) {
  std::printf("[operators] %-10s d=%d %-13s amp=%.1f %-8s %-14s max=%.3e rms=%.3e\n", op, dim, kernel_name(f), amp,
              region, form, s.max, s.rms);
}

template <int Dim>
Vec<Dim> test_vector() {
  Vec<Dim> a;
  for (int k = 0; k < Dim; ++k) a[k] = 1.7 - 0.9 * k + 0.3 * k * k;  // (1.7, 0.8, 0.5)
  return a;
}

template <int Dim>
Mat<Dim> test_matrix() {
  Mat<Dim> B;
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) B(r, c) = 0.7 * r - 1.3 * c + 0.4 * r * c + (r == c ? 2.0 : 0.5);
  return B;
}

// ---- gradient --------------------------------------------------------------------------------------

template <int Dim>
void check_gradient_of_linear_field() {
  const Vec<Dim> a = test_vector<Dim>();
  for (const auto f : kFunctions) {
    std::vector<Real> rms_difference;
    for (const Real amp : kAmplitudes) {
      const auto c = make_cloud<Dim>(f, block_size<Dim>(), amp);
      const Index n = static_cast<Index>(c.x.size());
      std::vector<Real> phi(n);
      for (Index i = 0; i < n; ++i) phi[i] = a.dot(c.x[i]) + 3.0;
      std::vector<Mat<Dim>> C(n);
      std::vector<std::uint8_t> ok(n, 2);
      corrective_matrix<Dim>(c.x, c.nl, c.w, c.ref.n0, kMinRcond, c.all(), C, ok);
      std::vector<Vec<Dim>> gc(n), gd(n), go(n), ga(n);
      corrected_gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, C, phi, c.all(), gc);
      gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, phi, GradientForm::Difference, c.all(), gd);
      gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, phi, GradientForm::Original, c.all(), go);
      gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, phi, GradientForm::Antisymmetric, c.all(), ga);

      auto errors = [&](const std::vector<Vec<Dim>>& g, const std::vector<Index>& set) {
        std::vector<Real> e;
        for (const Index i : set) e.push_back((g[i] - a).norm() / a.norm());
        return stats(e);
      };
      for (const auto& [region, set] : {std::pair{"interior", &c.interior}, std::pair{"edge", &c.edge}}) {
        ASSERT_FALSE(set->empty());
        // GC: the inner matrix is a true inverse at every interior and edge particle of these
        // lattices (the truncated neighbourhood is still two-/three-dimensional) ...
        for (const Index i : *set) EXPECT_EQ(ok[i], 1) << region << " particle " << i;
        // ... and there (1/n0) sum (a.r) w C r / r^2 = C M a = a exactly.
        const Stats sc = errors(gc, *set);
        EXPECT_LT(sc.max, kRoundOff) << "GC gradient of a linear field, " << region << ", amp " << amp;
        report("grad", Dim, f, amp, region, "corrected", sc);
        report("grad", Dim, f, amp, region, "difference", errors(gd, *set));
        report("grad", Dim, f, amp, region, "original", errors(go, *set));
        report("grad", Dim, f, amp, region, "antisymmetric", errors(ga, *set));
      }
      const Stats sd = errors(gd, c.interior);
      rms_difference.push_back(sd.rms);
      if (amp == 0) {
        // Regular interior: sum r w/r^2 = 0 and sum r (x) r w/r^2 = (n0/d) I by lattice symmetry, so
        // Difference and Original ((phi_i - phihat_i) sum r w/r^2 = 0) are exact ...
        EXPECT_LT(sd.max, kRoundOff);
        EXPECT_LT(errors(go, c.interior).max, kRoundOff);
        // ... and C_i = d I exactly (the GC operator reduces to the uncorrected one).
        for (const Index i : c.interior)
          EXPECT_LT((C[i] - Real(Dim) * Mat<Dim>::Identity()).norm(), kRoundOff * Dim);
        // CMPS: for linear phi on the regular lattice phihat_j - phihat_i = phi_j - phi_i, so the pair
        // scalar (phi_i + phi_j) - (phihat_i + phihat_j) = 2 (phi_i - phihat_i) is the same for every
        // pair and its sum against r w/r^2 vanishes: the antisymmetric form returns 0, not a.
        for (const Index i : c.deep) EXPECT_LT(ga[i].norm(), kRoundOff * a.norm()) << "particle " << i;
        // At the free edge the truncated sums leave an O(1) error in the uncorrected gradient.
        EXPECT_GT(errors(gd, c.edge).max, 0.1);
      }
    }
    // On perturbed lattices the uncorrected error grows with the perturbation amplitude.
    EXPECT_GT(rms_difference[1], 1e-3);
    EXPECT_LT(rms_difference[1], rms_difference[2]);
    EXPECT_LT(rms_difference[2], rms_difference[3]);
  }
}

TEST(MpsGradient, LinearFieldCorrectedExactEverywherePlainExactOnRegularInterior2D) {
  check_gradient_of_linear_field<2>();
}
TEST(MpsGradient, LinearFieldCorrectedExactEverywherePlainExactOnRegularInterior3D) {
  check_gradient_of_linear_field<3>();
}

// A degenerate neighbourhood (particles on one line in 2D, on one plane in 3D) has a singular inner
// matrix: GC falls back to C = d I (ok = 0), which is the uncorrected Difference gradient.
template <int Dim>
void check_degenerate_fallback() {
  const Real l0 = 0.01;
  const Weight w{WeightFunction::KoshizukaOka, kReOverL0 * l0};
  std::vector<Vec<Dim>> x;
  for (int k = 0; k < 9; ++k)
    for (int m = 0; m < (Dim == 3 ? 9 : 1); ++m) {
      Vec<Dim> p = Vec<Dim>::Zero();
      p[0] = k * l0;
      if (Dim == 3) p[1] = m * l0;
      x.push_back(p);
    }
  const auto nl = test::brute_force_neighbors<Dim>(x, w.re);
  const auto ref = lattice_reference_density<Dim>(l0, w);
  const Index n = static_cast<Index>(x.size());
  std::vector<Mat<Dim>> C(n);
  std::vector<std::uint8_t> ok(n, 2);
  corrective_matrix<Dim>(x, nl, w, ref.n0, kMinRcond, {0, n}, C, ok);
  std::vector<Real> phi(n);
  for (Index i = 0; i < n; ++i) phi[i] = test_vector<Dim>().dot(x[i]);
  std::vector<Vec<Dim>> gc(n), gd(n);
  corrected_gradient<Dim>(x, nl, w, ref.n0, C, phi, {0, n}, gc);
  gradient<Dim>(x, nl, w, ref.n0, phi, GradientForm::Difference, {0, n}, gd);
  for (Index i = 0; i < n; ++i) {
    EXPECT_EQ(ok[i], 0);
    EXPECT_EQ(C[i], Real(Dim) * Mat<Dim>::Identity());
    EXPECT_LT((gc[i] - gd[i]).norm(), 1e-12 * gd[i].norm() + 1e-300);
  }
}

TEST(MpsGradient, DegenerateNeighbourhoodFallsBackToUncorrected2D) { check_degenerate_fallback<2>(); }
TEST(MpsGradient, DegenerateNeighbourhoodFallsBackToUncorrected3D) { check_degenerate_fallback<3>(); }

// CMPS pair terms are equal and opposite: summed over every particle of a system (symmetric
// neighbour list), the antisymmetric gradient vanishes to round-off for any phi, so equal-mass
// pressure forces conserve linear momentum; the Difference form does not.
template <int Dim>
void check_antisymmetric_momentum() {
  const auto c = make_cloud<Dim>(WeightFunction::Lee, Dim == 2 ? 12 : 7, 0.3, 99);
  const Index n = static_cast<Index>(c.x.size());
  std::vector<Real> phi(n);
  for (Index i = 0; i < n; ++i) phi[i] = std::sin(40 * c.x[i][0]) + c.x[i].squaredNorm() / (c.l0 * c.l0);
  std::vector<Vec<Dim>> ga(n), gd(n);
  gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, phi, GradientForm::Antisymmetric, c.all(), ga);
  gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, phi, GradientForm::Difference, c.all(), gd);
  Vec<Dim> sa = Vec<Dim>::Zero(), sd = Vec<Dim>::Zero();
  Real scale = 0;
  for (Index i = 0; i < n; ++i) {
    sa += ga[i];
    sd += gd[i];
    scale += ga[i].norm();
  }
  EXPECT_LT(sa.norm(), 1e-12 * scale);
  EXPECT_GT(sd.norm(), 1e-3 * scale);
}

TEST(MpsGradient, AntisymmetricFormSumsToZeroOverTheSystem2D) { check_antisymmetric_momentum<2>(); }
TEST(MpsGradient, AntisymmetricFormSumsToZeroOverTheSystem3D) { check_antisymmetric_momentum<3>(); }

// ---- divergence ------------------------------------------------------------------------------------

template <int Dim>
void check_divergence_of_affine_field() {
  const Mat<Dim> B = test_matrix<Dim>();
  const Vec<Dim> c0 = test_vector<Dim>();
  const Real exact = B.trace();
  for (const auto f : kFunctions) {
    std::vector<Real> rms_plain;
    for (const Real amp : kAmplitudes) {
      const auto c = make_cloud<Dim>(f, block_size<Dim>(), amp);
      const Index n = static_cast<Index>(c.x.size());
      std::vector<Vec<Dim>> u(n);
      for (Index i = 0; i < n; ++i) u[i] = B * c.x[i] + c0;
      std::vector<Mat<Dim>> C(n);
      std::vector<std::uint8_t> ok(n);
      corrective_matrix<Dim>(c.x, c.nl, c.w, c.ref.n0, kMinRcond, c.all(), C, ok);
      std::vector<Real> dc(n), dp(n);
      corrected_divergence<Dim>(c.x, c.nl, c.w, c.ref.n0, C, u, c.all(), dc);
      divergence<Dim>(c.x, c.nl, c.w, c.ref.n0, u, c.all(), dp);
      auto errors = [&](const std::vector<Real>& d, const std::vector<Index>& set) {
        std::vector<Real> e;
        for (const Index i : set) e.push_back(std::abs(d[i] - exact) / B.norm());
        return stats(e);
      };
      for (const auto& [region, set] : {std::pair{"interior", &c.interior}, std::pair{"edge", &c.edge}}) {
        for (const Index i : *set) ASSERT_EQ(ok[i], 1);
        // (1/n0) sum (B r).(C r) w/r^2 = tr(B^T C M) = tr B exactly wherever C = M^-1.
        const Stats sc = errors(dc, *set);
        EXPECT_LT(sc.max, kRoundOff) << "corrected divergence, " << region << ", amp " << amp;
        report("div", Dim, f, amp, region, "corrected", sc);
        report("div", Dim, f, amp, region, "plain", errors(dp, *set));
      }
      rms_plain.push_back(errors(dp, c.interior).rms);
      if (amp == 0) {
        // Regular interior: (d/n0) sum r^T B r w/r^2 = (d/n0) tr(B (n0/d) I) = tr B.
        EXPECT_LT(errors(dp, c.interior).max, kRoundOff);
        EXPECT_GT(errors(dp, c.edge).max, 0.05);
      }
    }
    EXPECT_LT(rms_plain[1], rms_plain[2]);
    EXPECT_LT(rms_plain[2], rms_plain[3]);
  }
}

TEST(MpsDivergence, AffineFieldCorrectedExactEverywherePlainExactOnRegularInterior2D) {
  check_divergence_of_affine_field<2>();
}
TEST(MpsDivergence, AffineFieldCorrectedExactEverywherePlainExactOnRegularInterior3D) {
  check_divergence_of_affine_field<3>();
}

// ---- Laplacian of a quadratic --------------------------------------------------------------------------

template <int Dim>
void check_laplacian_of_quadratic() {
  const Vec<Dim> a = test_vector<Dim>();
  for (const auto f : kFunctions) {
    const Real kappa_std = lattice_laplacian_constant<Dim>(LaplacianForm::Standard, 0.01, {f, kReOverL0 * 0.01});
    const Real kappa_hl = lattice_laplacian_constant<Dim>(LaplacianForm::HigherOrder, 0.01, {f, kReOverL0 * 0.01});
    // With the lattice lambda0 the standard form is normalised by construction: kappa = 1.
    EXPECT_NEAR(kappa_std, 1.0, 1e-14);
    const auto nodes = make_cloud<Dim>(f, block_size<Dim>(), 0.0).x;
    for (const Real amp : kAmplitudes) {
      const auto c = make_cloud<Dim>(f, block_size<Dim>(), amp);
      const Index n = static_cast<Index>(c.x.size());
      // Linear field a.x: exact Laplacian 0; the error l0 |L(a.x)| / |a| measures the first-moment
      // defect (2d/(lambda0 n0)) sum r w, which is O(amp/l0) relative to a second derivative.
      std::vector<Real> lin(n), ll_s(n), ll_h(n);
      for (Index i = 0; i < n; ++i) lin[i] = a.dot(c.x[i]);
      laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, LaplacianForm::Standard, lin, c.all(), ll_s);
      laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, LaplacianForm::HigherOrder, lin, c.all(), ll_h);
      for (const auto& [region, set] : {std::pair{"interior", &c.interior}, std::pair{"edge", &c.edge}}) {
        // phi = |x - X_i|^2 centred on the lattice node X_i of the target particle i (so grad phi at
        // x_i is only 2 (x_i - X_i) = O(amp l0)): exact lap = 2d; this measures the second moment.
        std::vector<Real> phi(n), ls(n), lh(n), es, eh, els, elh;
        for (const Index i : *set) {
          for (Index k = 0; k < n; ++k) phi[k] = (c.x[k] - nodes[i]).squaredNorm();
          laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, LaplacianForm::Standard, phi, {i, i + 1}, ls);
          laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, LaplacianForm::HigherOrder, phi, {i, i + 1}, lh);
          es.push_back(std::abs(ls[i] - 2 * Dim) / (2 * Dim));
          eh.push_back(std::abs(lh[i] / kappa_hl - 2 * Dim) / (2 * Dim));
          els.push_back(c.l0 * std::abs(ll_s[i]) / a.norm());
          elh.push_back(c.l0 * std::abs(ll_h[i] / kappa_hl) / a.norm());
        }
        report("lap|x|^2", Dim, f, amp, region, "standard", stats(es));
        report("lap|x|^2", Dim, f, amp, region, "HL/kappa", stats(eh));
        report("l0*lap(ax)", Dim, f, amp, region, "standard", stats(els));
        report("l0*lap(ax)", Dim, f, amp, region, "HL/kappa", stats(elh));
        if (amp == 0 && std::string(region) == "interior") {
          // Regular interior: sum r w = 0 and sum r^2 w = lambda0 n0, so the standard form returns 2d
          // exactly and HL returns 2d kappa exactly (cubic symmetry of the lattice); linear fields
          // give 0.
          EXPECT_LT(stats(es).max, kRoundOff);
          EXPECT_LT(stats(eh).max, kRoundOff);
          EXPECT_LT(stats(els).max, kRoundOff);
          EXPECT_LT(stats(elh).max, kRoundOff);
        }
      }
    }
  }
}

TEST(MpsLaplacian, QuadraticStandardExactOnRegularInteriorAndHLEqualsTruncationConstant2D) {
  check_laplacian_of_quadratic<2>();
}
TEST(MpsLaplacian, QuadraticStandardExactOnRegularInteriorAndHLEqualsTruncationConstant3D) {
  check_laplacian_of_quadratic<3>();
}

// HL pair coefficient for Koshizuka-Oka reduces to the published values: 3 re/(n0 r^3) in 2D
// (Khayyer & Gotoh 2010) and 2 re/(n0 r^3) in 3D (OpenMps, VoxarMPS).
TEST(MpsLaplacian, HigherOrderCoefficientIsFiveMinusDimReOverR3ForKoshizukaOka) {
  const Weight w{WeightFunction::KoshizukaOka, 0.021};
  const Real n0 = 6.5, lambda0 = 1e-4;
  for (const Real r : {0.003, 0.01, 0.02}) {
    const Real base = w.re / (n0 * r * r * r);
    EXPECT_NEAR(laplacian_pair_coefficient<2>(LaplacianForm::HigherOrder, w, r, n0, lambda0), 3 * base, 1e-12 * base);
    EXPECT_NEAR(laplacian_pair_coefficient<3>(LaplacianForm::HigherOrder, w, r, n0, lambda0), 2 * base, 1e-12 * base);
    EXPECT_NEAR(laplacian_pair_coefficient<2>(LaplacianForm::Standard, w, r, n0, lambda0),
                4 * w.value(r) / (lambda0 * n0), 1e-12 * w.value(r) / (lambda0 * n0));
  }
  EXPECT_EQ(laplacian_pair_coefficient<2>(LaplacianForm::HigherOrder, w, w.re, n0, lambda0), 0.0);
  EXPECT_EQ(laplacian_pair_coefficient<3>(LaplacianForm::Standard, w, 1.1 * w.re, n0, lambda0), 0.0);
}

// Continuum limit of the HL truncation constant (re/l0 -> infinity). Integrating by parts (w(re) = 0),
//   (1/n0) int r^2 (w'' + (d-3) w'/r) dV = 4d + S_d re^(d+1) w'(re) / n0,   n0 = int w dV,
// so kappa_inf = 2 + S_d re^(d+1) w'(re) / (2d n0): for Koshizuka-Oka (w'(re) = -1/re,
// n0 = S_d re^d / (d (d-1))) kappa_inf = 2 - (d-1)/2, i.e. 1.5 in 2D and 1 in 3D; for Lee
// (w'(re) = -0.85/re) kappa_inf = 2 - 0.85 / (2d I_d), I_d = int_0^1 (1/(0.85 s + 0.15) - 1) s^(d-1) ds.
// The lattice constant approaches it as re/l0 grows, an independent check of the coefficient's
// d-dependence. The lattice sum differs from the integral by O(l0/re), hence the 0.05 tolerance.
Real lee_continuum_kappa(int d) {
  const int steps = 100000;
  Real I = 0;
  for (int k = 0; k < steps; ++k) {
    const Real s = (k + 0.5) / steps;
    I += (1 / (0.85 * s + 0.15) - 1) * std::pow(s, d - 1) / steps;
  }
  return 2 - 0.85 / (2 * d * I);
}

TEST(MpsLaplacian, HLTruncationConstantTendsToContinuumValue) {
  const Real continuum[2][2] = {{1.5, lee_continuum_kappa(2)}, {1.0, lee_continuum_kappa(3)}};
  for (int fi = 0; fi < 2; ++fi) {
    const auto f = kFunctions[fi];
    const Real k2 = lattice_laplacian_constant<2>(LaplacianForm::HigherOrder, 1.0, {f, 40.0});
    const Real k3 = lattice_laplacian_constant<3>(LaplacianForm::HigherOrder, 1.0, {f, 16.0});
    std::printf("[operators] HL kappa %-13s: 2D re=40 l0 %.4f (continuum %.4f), 3D re=16 l0 %.4f (continuum %.4f)\n",
                kernel_name(f), k2, continuum[0][fi], k3, continuum[1][fi]);
    EXPECT_NEAR(k2, continuum[0][fi], 0.05);
    EXPECT_NEAR(k3, continuum[1][fi], 0.05);
    for (const Real re : {2.1, 3.1, 4.0}) {
      const Real c2 = lattice_laplacian_constant<2>(LaplacianForm::HigherOrder, 1.0, {f, re});
      const Real c3 = lattice_laplacian_constant<3>(LaplacianForm::HigherOrder, 1.0, {f, re});
      std::printf("[operators] HL truncation constant %-13s re=%.1f l0: kappa 2D %.4f (lap|x|^2 = %.3f of 4), "
                  "3D %.4f (lap|x|^2 = %.3f of 6)\n",
                  kernel_name(f), re, c2, 4 * c2, c3, 6 * c3);
    }
  }
  // method.md §1.2 computed lap|x|^2 = 8.5 (re = 2.1 l0) and 7.4 (re = 3.1 l0) for 2D Koshizuka-Oka HL.
  const auto ko = WeightFunction::KoshizukaOka;
  EXPECT_NEAR(4 * lattice_laplacian_constant<2>(LaplacianForm::HigherOrder, 1.0, {ko, 2.1}), 8.5, 0.05);
  EXPECT_NEAR(4 * lattice_laplacian_constant<2>(LaplacianForm::HigherOrder, 1.0, {ko, 3.1}), 7.4, 0.05);
}

// ---- HL convergence ----------------------------------------------------------------------------------

/// Max error, relative to d k^2, of a Laplacian of phi = sin(kx) cos(ky) [cos(kz)] (k = 2 pi,
/// exact lap = -d k^2 phi) at three fixed physical points, each the centre particle of a regular
/// lattice patch of spacing l0. `kappa` divides the operator.
template <int Dim>
Real laplacian_error_at_points(WeightFunction f, LaplacianForm form, Real l0, bool normalise) {
  const Real k = 2 * std::numbers::pi;
  const Weight w{f, kReOverL0 * l0};
  const auto ref = lattice_reference_density<Dim>(l0, w);
  const Real kappa = normalise ? lattice_laplacian_constant<Dim>(form, l0, w) : 1.0;
  const int m = static_cast<int>(std::ceil(kReOverL0)) + 1, n = 2 * m + 1;
  auto field = [k](const Vec<Dim>& p) {
    Real v = std::sin(k * p[0]);
    for (int a = 1; a < Dim; ++a) v *= std::cos(k * p[a]);
    return v;
  };
  const Real points[3][3] = {{0.1, 0.2, 0.05}, {0.37, 0.71, 0.13}, {0.83, 0.45, 0.9}};
  Real err = 0;
  for (const auto& pt : points) {
    Vec<Dim> P;
    for (int a = 0; a < Dim; ++a) P[a] = pt[a];
    const auto x = test::lattice_block<Dim>(n, l0, P - Vec<Dim>::Constant(m * l0));
    std::array<int, Dim> centre;
    centre.fill(m);
    const Index ic = test::block_index<Dim>(centre, n);
    const auto nl = test::brute_force_neighbors<Dim>(x, w.re);
    std::vector<Real> phi(x.size()), out(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) phi[i] = field(x[i]);
    laplacian<Dim>(x, nl, w, ref.n0, ref.lambda0, form, phi, {ic, ic + 1}, out);
    err = std::max(err, std::abs(out[ic] / kappa + Dim * k * k * field(x[ic])));
  }
  return err / (Dim * k * k);
}

// On the regular lattice at fixed re/l0, Taylor expansion with the lattice's cubic symmetry gives
//   HL phi = kappa lap phi + O(l0^2),
// so HL/kappa converges to lap phi at second order as l0 -> 0, while raw HL converges to
// kappa lap phi (its relative error tends to kappa - 1, not to 0). Same for the standard form
// (kappa = 1). Observed orders at l0 = 1/16, 1/32, 1/64 are asserted to be 2 within 0.2.
template <int Dim>
void check_laplacian_convergence() {
  const Real l0s[3] = {1.0 / 16, 1.0 / 32, 1.0 / 64};
  for (const auto f : kFunctions) {
    for (const auto form : {LaplacianForm::HigherOrder, LaplacianForm::Standard}) {
      Real e[3];
      for (int r = 0; r < 3; ++r) e[r] = laplacian_error_at_points<Dim>(f, form, l0s[r], true);
      const Real p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]);
      std::printf("[operators] convergence d=%d %-13s %-8s (normalised) err(l0=1/16,1/32,1/64) = %.3e %.3e %.3e  "
                  "order %.2f %.2f\n",
                  Dim, kernel_name(f), form == LaplacianForm::Standard ? "standard" : "HL", e[0], e[1], e[2], p1, p2);
      EXPECT_LT(e[1], e[0]);
      EXPECT_LT(e[2], e[1]);
      EXPECT_NEAR(p1, 2.0, 0.2);
      EXPECT_NEAR(p2, 2.0, 0.2);
      if (form == LaplacianForm::HigherOrder) {
        const Real kappa = lattice_laplacian_constant<Dim>(form, 1.0, {f, kReOverL0});
        const Real raw = laplacian_error_at_points<Dim>(f, form, l0s[2], false);
        // Raw HL at the finest l0: relative error ~ |kappa - 1| (evaluated where |phi| is largest,
        // so within a factor of the field amplitude at the points: between 0.3 and 1 of it).
        EXPECT_GT(raw, 0.3 * std::abs(kappa - 1));
        EXPECT_LT(raw, 1.01 * std::abs(kappa - 1));
      }
    }
  }
}

TEST(MpsLaplacian, NormalisedHLAndStandardConvergeAtSecondOrderOnRegularLattice2D) {
  check_laplacian_convergence<2>();
}
TEST(MpsLaplacian, NormalisedHLAndStandardConvergeAtSecondOrderOnRegularLattice3D) {
  check_laplacian_convergence<3>();
}

// ---- assembly consistency and threads ---------------------------------------------------------------

// laplacian() is the sum over neighbours of laplacian_pair_coefficient * (phi_j - phi_i): the same
// numbers a PPE assembled from laplacian_pair_coefficient would give. The vector Laplacian is the
// scalar one applied to each component.
template <int Dim>
void check_laplacian_matches_assembled_coefficients() {
  const auto c = make_cloud<Dim>(WeightFunction::Lee, Dim == 2 ? 12 : 7, 0.2, 5);
  const Index n = static_cast<Index>(c.x.size());
  std::vector<Real> phi(n);
  std::vector<Vec<Dim>> u(n);
  for (Index i = 0; i < n; ++i) {
    phi[i] = std::cos(50 * c.x[i][0]) * std::exp(c.x[i].sum());
    u[i] = c.x[i].array().sin() * 10;
  }
  for (const auto form : {LaplacianForm::Standard, LaplacianForm::HigherOrder}) {
    std::vector<Real> out(n);
    std::vector<Vec<Dim>> outv(n);
    laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, form, phi, c.all(), out);
    laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, form, u, c.all(), outv);
    Real phi_max = 0;
    for (const Real p : phi) phi_max = std::max(phi_max, std::abs(p));
    for (Index i = 0; i < n; ++i) {
      Real pairwise = 0, row = 0, diag = 0;
      for (const Index j : c.nl[i]) {
        const Real a = laplacian_pair_coefficient<Dim>(form, c.w, (c.x[j] - c.x[i]).norm(), c.ref.n0, c.ref.lambda0);
        pairwise += a * (phi[j] - phi[i]);
        row += a * phi[j];  // matrix row: off-diagonal a_ij ...
        diag -= a;          // ... and diagonal -sum_j a_ij
      }
      row += diag * phi[i];
      EXPECT_EQ(out[i], pairwise);  // same terms in the same order: the very same number
      EXPECT_NEAR(out[i], row, 1e-12 * 2 * std::abs(diag) * phi_max);
    }
    std::vector<Real> comp(n), lc(n);
    for (int a = 0; a < Dim; ++a) {
      for (Index k = 0; k < n; ++k) comp[k] = u[k][a];
      laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, form, comp, c.all(), lc);
      for (Index k = 0; k < n; ++k) EXPECT_EQ(outv[k][a], lc[k]);
    }
  }
}

TEST(MpsLaplacian, ExplicitOperatorEqualsAssembledPairCoefficients2D) {
  check_laplacian_matches_assembled_coefficients<2>();
}
TEST(MpsLaplacian, ExplicitOperatorEqualsAssembledPairCoefficients3D) {
  check_laplacian_matches_assembled_coefficients<3>();
}

/// Every operator on one perturbed cloud, flattened into one vector of numbers.
template <int Dim>
std::vector<Real> all_operator_outputs(const Cloud<Dim>& c) {
  const Index n = static_cast<Index>(c.x.size());
  std::vector<Real> phi(n), res;
  std::vector<Vec<Dim>> u(n);
  for (Index i = 0; i < n; ++i) {
    phi[i] = std::sin(30 * c.x[i][0]) + c.x[i][Dim - 1];
    u[i] = c.x[i].array().cos();
  }
  std::vector<Real> s(n);
  std::vector<Vec<Dim>> v(n);
  std::vector<Mat<Dim>> C(n);
  std::vector<std::uint8_t> ok(n);
  auto push_s = [&] { res.insert(res.end(), s.begin(), s.end()); };
  auto push_v = [&] {
    for (const auto& q : v) res.insert(res.end(), q.data(), q.data() + Dim);
  };
  number_density<Dim>(c.x, c.nl, c.w, c.all(), s);
  push_s();
  neighbor_count<Dim>(c.x, c.nl, c.w, c.all(), s);
  push_s();
  for (const auto form : {GradientForm::Original, GradientForm::Antisymmetric, GradientForm::Difference}) {
    gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, phi, form, c.all(), v);
    push_v();
  }
  corrective_matrix<Dim>(c.x, c.nl, c.w, c.ref.n0, kMinRcond, c.all(), C, ok);
  for (Index i = 0; i < n; ++i) {
    res.insert(res.end(), C[i].data(), C[i].data() + Dim * Dim);
    res.push_back(ok[i]);
  }
  corrected_gradient<Dim>(c.x, c.nl, c.w, c.ref.n0, C, phi, c.all(), v);
  push_v();
  divergence<Dim>(c.x, c.nl, c.w, c.ref.n0, u, c.all(), s);
  push_s();
  corrected_divergence<Dim>(c.x, c.nl, c.w, c.ref.n0, C, u, c.all(), s);
  push_s();
  for (const auto form : {LaplacianForm::Standard, LaplacianForm::HigherOrder}) {
    laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, form, phi, c.all(), s);
    push_s();
    laplacian<Dim>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, form, u, c.all(), v);
    push_v();
  }
  return res;
}

// Gather loops write only entry i and do the same arithmetic whatever the thread: 1 and 2 threads
// give bit-identical results.
template <int Dim>
void check_thread_independence() {
  const auto c = make_cloud<Dim>(WeightFunction::KoshizukaOka, Dim == 2 ? 15 : 8, 0.3, 11);
  const int saved = thread_count();
  set_thread_count(1);
  const auto one = all_operator_outputs<Dim>(c);
  set_thread_count(2);
  const auto two = all_operator_outputs<Dim>(c);
  set_thread_count(saved);
  ASSERT_EQ(one.size(), two.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < one.size(); ++k) differing += (one[k] != two[k]);
  EXPECT_EQ(differing, 0u);
}

TEST(MpsOperators, OneAndTwoThreadsGiveIdenticalResults2D) { check_thread_independence<2>(); }
TEST(MpsOperators, OneAndTwoThreadsGiveIdenticalResults3D) { check_thread_independence<3>(); }

// Entries outside `targets` are left untouched.
TEST(MpsOperators, EntriesOutsideTargetsAreUntouched) {
  const auto c = make_cloud<2>(WeightFunction::Lee, 8, 0.1);
  const Index n = static_cast<Index>(c.x.size());
  std::vector<Real> phi(n, 1.0), out(n, -7.0);
  laplacian<2>(c.x, c.nl, c.w, c.ref.n0, c.ref.lambda0, LaplacianForm::Standard, phi, {10, 20}, out);
  for (Index i = 0; i < n; ++i) {
    if (i >= 10 && i < 20)
      EXPECT_EQ(out[i], 0.0);  // Laplacian of a constant
    else
      EXPECT_EQ(out[i], -7.0);
  }
}

}  // namespace
