// SPDX-License-Identifier: MIT
// Golden-value tests of the fluid pair terms (issue 15, in the spirit of LAMMPS' force-style tests):
// a tiny, fixed, irregular configuration (six particles at non-lattice distances, given pressures
// and velocities), each term's output compared with the formula of its header written out by hand
// here (own kernel, own 2x2 algebra, own pair loop over all particles with the r < re test), to a
// relative 1e-12 of the largest expected value, plus the equal-and-opposite property wherever the
// header claims it. A few literal values, computed by hand (python, double precision) and quoted in
// the comments, pin the constants so that a silent change of a factor shows.
#include "core/brute_force_search.hpp"
#include "core/mps_operators.hpp"
#include "fluid/artificial_viscosity.hpp"
#include "fluid/boundary_pressure.hpp"
#include "fluid/dynamic_stabilisation.hpp"
#include "fluid/particle_collision.hpp"
#include "fluid/ppe_assembly.hpp"
#include "fluid/ppe_source.hpp"
#include "fluid/predictor.hpp"
#include "fluid/pressure_gradient.hpp"
#include "fluid/weakly_compressible.hpp"
#include "interface/coupling_force.hpp"
#include "unit/golden.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace mpsfsi {
namespace {

using golden::expect_all_near;
using golden::kRel;
using golden::w_ko;

constexpr Real kL0 = 0.01;
constexpr Real kRe = 2.1 * kL0;
constexpr Real kRho = 1000;

// Particles 0-4 fluid, 5 a wall; positions in l0. 5 sees only 1 and 4 inside re (2.1 l0); every
// pair among 0-4 lies inside re (3-4 at 1.994 l0, close to the edge). The neighbour list is built
// with 1.5 re, so the terms themselves must drop the pairs beyond re.
struct Config {
  std::vector<Vec<2>> x, u;
  std::vector<Real> p;
  NeighborList nl;
  static constexpr Index kFluid = 5;
};

Config make_config() {
  Config c;
  const Real pos[6][2] = {{0, 0}, {0.93, 0.17}, {0.41, 1.07}, {-0.62, 0.71}, {1.35, 1.02}, {2.6, -0.3}};
  const Real vel[6][2] = {{0.12, -0.30}, {-0.45, 0.08}, {0.33, 0.27}, {0.05, -0.61}, {-0.2, 0.4}, {0, 0}};
  c.p = {1234.5, 987.25, 1530.0, 410.75, 2011.0, 760.0};
  for (int i = 0; i < 6; ++i) {
    c.x.emplace_back(pos[i][0] * kL0, pos[i][1] * kL0);
    c.u.emplace_back(vel[i][0], vel[i][1]);
  }
  BruteForceSearch<2> s;
  s.build(c.x, 1.5 * kRe, c.nl);
  return c;
}

// n0 and lambda0 of the ideal square lattice for the Koshizuka kernel at re = 2.1 l0, by hand: the
// offsets inside re are 4 at l0 (w = 1.1), 4 at sqrt(2) l0 (w = 2.1/sqrt(2) - 1) and 4 at 2 l0
// (w = 0.05), so n0 = 4.4 + 4 (2.1/sqrt 2 - 1) + 0.2 = 6.539696961967 and
// lambda0 = l0^2 [4 (1.1) + 8 (2.1/sqrt 2 - 1) + 16 (0.05)] / n0 = 1.38835086 l0^2.
Real lattice_n0() { return 4 * 1.1 + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * 0.05; }
Real lattice_lambda0() {
  return kL0 * kL0 * (4 * 1.1 + 8 * (2.1 / std::sqrt(2.0) - 1) + 16 * 0.05) / lattice_n0();
}

TEST(GoldenFluid, LatticeReferenceDensityMatchesTheHandCount) {
  const Weight w{WeightFunction::KoshizukaOka, kRe};
  const ReferenceDensity ref = lattice_reference_density<2>(kL0, w);
  EXPECT_NEAR(ref.n0, lattice_n0(), kRel * lattice_n0());
  EXPECT_NEAR(ref.lambda0, lattice_lambda0(), kRel * lattice_lambda0());
  EXPECT_EQ(ref.neighbor_count, 12);
  EXPECT_NEAR(ref.n0, 6.539696961967, 1e-11);                     // literal (hand value above)
  EXPECT_NEAR(ref.lambda0 / (kL0 * kL0), 1.38835086, 1e-8);         // literal
  const ReferenceDensity ref3 = lattice_reference_density<3>(kL0, w);
  EXPECT_NEAR(ref3.n0, golden::lattice_n0_re21<3>(), kRel * ref3.n0);
  EXPECT_NEAR(ref3.n0, 14.418575408, 1e-8);  // literal (golden.hpp)
  EXPECT_EQ(ref3.neighbor_count, 32);
}

// ---- pressure gradient (pressure_gradient.hpp) -----------------------------------------------------

// accel_i = -(d/(n0 rho)) sum_j s_ij r_ij w_ij / r^2 with the s_ij of each form; GC:
// -(1/(n0 rho)) C_i sum_j (p_j - p_i) r_ij w / r^2, C_i = M_i^-1, M_i = (1/n0) sum_j w r r^T / r^2,
// falling back to the Koshizuka form where lambda_min(M) < min_rcond lambda_max(M).
std::vector<Vec<2>> expected_gradient(const Config& c, PressureGradientForm form, Real n0, Real min_rcond, Index nfluid,
                                      int* corrected_count = nullptr) {
  const Index n = static_cast<Index>(c.x.size());
  std::vector<Real> phat(n);
  for (Index i = 0; i < n; ++i) {
    phat[i] = c.p[i];
    for (Index j = 0; j < n; ++j)
      if (j != i && (c.x[j] - c.x[i]).norm() < kRe) phat[i] = std::min(phat[i], c.p[j]);
  }
  std::vector<Vec<2>> a(n, Vec<2>::Zero());
  if (corrected_count) *corrected_count = 0;
  for (Index i = 0; i < nfluid; ++i) {
    Mat<2> M = Mat<2>::Zero();
    Vec<2> s_orig = Vec<2>::Zero(), s_form = Vec<2>::Zero(), s_diff = Vec<2>::Zero();
    for (Index j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec<2> r = c.x[j] - c.x[i];
      const Real d = r.norm();
      if (d >= kRe) continue;
      const Real k = w_ko(d, kRe) / (d * d);
      M += k * r * r.transpose() / n0;
      s_orig += (c.p[j] - phat[i]) * k * r;
      s_diff += (c.p[j] - c.p[i]) * k * r;
      if (form == PressureGradientForm::Antisymmetric) s_form += ((c.p[i] + c.p[j]) - (phat[i] + phat[j])) * k * r;
      if (form == PressureGradientForm::SymmetricSum) s_form += (c.p[i] + c.p[j]) * k * r;
      if (form == PressureGradientForm::Original) s_form += (c.p[j] - phat[i]) * k * r;
    }
    if (form == PressureGradientForm::Corrected) {
      const auto [lmin, lmax] = golden::eig2(M);
      if (lmax > 0 && lmin >= min_rcond * lmax) {
        a[i] = -(golden::inverse2(M) * s_diff) / (n0 * kRho);
        if (corrected_count) ++*corrected_count;
      } else {
        a[i] = -2 * s_orig / (n0 * kRho);
      }
    } else {
      a[i] = -2 * s_form / (n0 * kRho);
    }
  }
  return a;
}

std::vector<Vec<2>> code_gradient(const Config& c, PressureGradientForm form, Real n0, Real min_rcond, Index nfluid) {
  PressureGradientTerms t;
  t.weight = Weight{WeightFunction::KoshizukaOka, kRe};
  t.n0 = n0;
  t.form = form;
  t.density_kg_m3 = kRho;
  t.gc_min_rcond = min_rcond;
  std::vector<Real> phat(c.x.size());
  std::vector<Vec<2>> a(c.x.size(), Vec<2>::Zero());
  pressure_gradient_acceleration<2>(c.x, c.nl, c.p, Range{0, nfluid}, t, phat, a);
  return a;
}

TEST(GoldenFluid, PressureGradientEveryFormMatchesItsFormula) {
  const Config c = make_config();
  const Real n0 = lattice_n0();
  for (const auto form : {PressureGradientForm::Antisymmetric, PressureGradientForm::SymmetricSum,
                          PressureGradientForm::Original}) {
    const auto got = code_gradient(c, form, n0, 0.2, Config::kFluid);
    const auto want = expected_gradient(c, form, n0, 0.2, Config::kFluid);
    expect_all_near<2>(got, want, 0, Config::kFluid, "gradient form " + std::to_string(static_cast<int>(form)));
    EXPECT_EQ(got[5], Vec<2>::Zero()) << "the wall particle is outside the fluid range: untouched";
  }
  // Literal, by hand for particle 0 with the symmetric sum: sum_j (p_0 + p_j) r_0j w / r^2 over
  // j = 1..4 gives a_0 = (-76.49839, -131.04952) m/s^2 (python, the formula above).
  const auto sym = code_gradient(c, PressureGradientForm::SymmetricSum, n0, 0.2, Config::kFluid);
  EXPECT_NEAR(sym[0].x(), -76.49839, 1e-5);
  EXPECT_NEAR(sym[0].y(), -131.04952, 1e-5);
}

TEST(GoldenFluid, GradientCorrectedFormAndItsFallbackMatchTheirFormulas) {
  const Config c = make_config();
  const Real n0 = lattice_n0();
  // min_rcond 0: every particle corrected; 1.01: none (lambda_min < 1.01 lambda_max always), so
  // the Koshizuka form everywhere; 0.2 (the default): whatever the hand eigenvalues decide.
  for (const Real rc : {0.0, 0.2, 1.01}) {
    int corrected = 0;
    const auto want = expected_gradient(c, PressureGradientForm::Corrected, n0, rc, Config::kFluid, &corrected);
    const auto got = code_gradient(c, PressureGradientForm::Corrected, n0, rc, Config::kFluid);
    expect_all_near<2>(got, want, 0, Config::kFluid, "GC, min_rcond " + std::to_string(rc));
    std::printf("[golden GC] min_rcond %.2f: %d of 5 fluid particles corrected\n", rc, corrected);
    if (rc == 0.0) {
      EXPECT_EQ(corrected, 5);
    }
    if (rc > 1) {
      EXPECT_EQ(corrected, 0);
      const auto orig = expected_gradient(c, PressureGradientForm::Original, n0, rc, Config::kFluid);
      expect_all_near<2>(got, orig, 0, Config::kFluid, "GC fallback = Koshizuka form");
    }
  }
}

TEST(GoldenFluid, SymmetricPressureFormsAreEqualAndOppositeInTheFluid) {
  // All six particles fluid: for the two antisymmetric pair forms the pair forces cancel, sum_i m a_i
  // = 0 to round-off (equal masses), against sum_i m |a_i|.
  const Config c = make_config();
  for (const auto form : {PressureGradientForm::Antisymmetric, PressureGradientForm::SymmetricSum}) {
    const auto a = code_gradient(c, form, lattice_n0(), 0.2, 6);
    Vec<2> sum = Vec<2>::Zero();
    Real mag = 0;
    for (const auto& e : a) sum += e, mag += e.norm();
    ASSERT_GT(mag, 0);
    EXPECT_LE(sum.norm(), 1e-14 * mag) << "form " << static_cast<int>(form);
  }
}

// ---- viscous Laplacian (predictor.hpp, laplacian_pair_coefficient) ---------------------------------

// u*_i = u_i + dt (nu sum_j a_ij (u_j - u_i) + g), a_ij = 2d w/(lambda0 n0) (standard) or
// (w'' + (d - 3) w'/r)/n0 (HL; = 3 re / (n0 r^3) for the Koshizuka kernel in 2D).
TEST(GoldenFluid, ViscousLaplacianStandardAndHigherOrderMatchTheirFormulas) {
  const Config c = make_config();
  // nu dt is chosen large (1e-5 m^2) so that the viscous change dt nu <lap u> ~ 0.1 m/s is not
  // hidden behind the round-off of u + dt(...) (1e-16 of u ~ 1 m/s): 1e-12 of it is resolvable.
  const Real n0 = 6.1, lambda0 = 1.07 * kL0 * kL0, nu = 1e-2, dt = 1e-3;
  const Vec<2> g(0.0, -9.81);
  struct Case {
    WeightFunction wf;
    LaplacianForm form;
  };
  for (const Case k : {Case{WeightFunction::KoshizukaOka, LaplacianForm::Standard},
                       Case{WeightFunction::KoshizukaOka, LaplacianForm::HigherOrder},
                       Case{WeightFunction::Lee, LaplacianForm::Standard},
                       Case{WeightFunction::Lee, LaplacianForm::HigherOrder}}) {
    const bool ko = k.wf == WeightFunction::KoshizukaOka;
    auto a_ij = [&](Real r) -> Real {
      if (r >= kRe) return 0;
      if (k.form == LaplacianForm::Standard) return 4 * (ko ? w_ko(r, kRe) : golden::w_lee(r, kRe)) / (lambda0 * n0);
      if (ko) return 3 * kRe / (n0 * r * r * r);
      return (golden::d2w_lee(r, kRe) - golden::dw_lee(r, kRe) / r) / n0;
    };
    std::vector<Vec<2>> want(6, Vec<2>::Zero());  // u*_i - u_i
    for (Index i = 0; i < Config::kFluid; ++i) {
      Vec<2> s = Vec<2>::Zero();
      for (Index j = 0; j < 6; ++j)
        if (j != i) s += a_ij((c.x[j] - c.x[i]).norm()) * (c.u[j] - c.u[i]);
      want[i] = dt * (nu * s + g);
    }
    const ViscousLaplacian<2> lap{Weight{k.wf, kRe}, n0, lambda0, k.form};
    std::vector<Vec<2>> got(6, Vec<2>::Zero());
    predict_velocity<2>(c.x, c.u, c.nl, lap, nu, g, dt, Range{0, Config::kFluid}, got);
    for (Index i = 0; i < Config::kFluid; ++i) got[i] -= c.u[i];
    expect_all_near<2>(got, want, 0, Config::kFluid,
                       std::string(ko ? "KO" : "Lee") + (k.form == LaplacianForm::Standard ? " standard" : " HL"));
  }
  // Literal: the KO HL coefficient at r = l0, re = 2.1 l0 in 2D is 3 (2.1) / (n0 l0^2) = 6.3/(n0 l0^2).
  EXPECT_NEAR(laplacian_pair_coefficient<2>(LaplacianForm::HigherOrder, Weight{WeightFunction::KoshizukaOka, kRe},
                                            kL0, 1.0, 1.0) * kL0 * kL0,
              6.3, 6.3 * kRel);
  // ... and the standard one 2d w / (lambda0 n0) = 4 (1.1) = 4.4 at lambda0 = n0 = 1.
  EXPECT_NEAR(laplacian_pair_coefficient<2>(LaplacianForm::Standard, Weight{WeightFunction::KoshizukaOka, kRe}, kL0,
                                            1.0, 1.0),
              4.4, 4.4 * kRel);
}

TEST(GoldenFluid, ViscousPairCoefficientsAreExactAndCancelInTheFluid) {
  // The laplacian_pair_coefficient itself against the formula, at every pair of the configuration
  // (the predictor test above goes through u + dt(...), which hides the last digits).
  const Config c = make_config();
  const Real n0 = 6.1, lambda0 = 1.07 * kL0 * kL0;
  for (Index i = 0; i < 6; ++i)
    for (Index j = 0; j < 6; ++j) {
      if (i == j) continue;
      const Real r = (c.x[j] - c.x[i]).norm();
      const Real std_ko = laplacian_pair_coefficient<2>(LaplacianForm::Standard, Weight{WeightFunction::KoshizukaOka, kRe},
                                                        r, n0, lambda0);
      const Real hl_ko = laplacian_pair_coefficient<2>(LaplacianForm::HigherOrder,
                                                       Weight{WeightFunction::KoshizukaOka, kRe}, r, n0, lambda0);
      const Real hl_lee = laplacian_pair_coefficient<2>(LaplacianForm::HigherOrder, Weight{WeightFunction::Lee, kRe}, r,
                                                        n0, lambda0);
      const Real e_std = 4 * w_ko(r, kRe) / (lambda0 * n0);
      const Real e_hl = r < kRe ? 3 * kRe / (n0 * r * r * r) : 0.0;
      const Real e_lee = r < kRe ? (golden::d2w_lee(r, kRe) - golden::dw_lee(r, kRe) / r) / n0 : 0.0;
      EXPECT_NEAR(std_ko, e_std, kRel * std::abs(e_std)) << i << "," << j;
      EXPECT_NEAR(hl_ko, e_hl, kRel * std::abs(e_hl)) << i << "," << j;
      EXPECT_NEAR(hl_lee, e_lee, kRel * std::abs(e_lee)) << i << "," << j;
    }
  // All six fluid, no gravity: sum_i (u*_i - u_i) = dt nu sum_ij a_ij (u_j - u_i) = 0 (a_ij = a_ji).
  const ViscousLaplacian<2> lap{Weight{WeightFunction::KoshizukaOka, kRe}, n0, lambda0, LaplacianForm::Standard};
  std::vector<Vec<2>> us(6, Vec<2>::Zero());
  const Real dt = 1.0, nu = 1.0;  // unit factors: u* - u is the Laplacian itself
  predict_velocity<2>(c.x, c.u, c.nl, lap, nu, Vec<2>::Zero(), dt, Range{0, 6}, us);
  Vec<2> sum = Vec<2>::Zero();
  Real mag = 0;
  for (Index i = 0; i < 6; ++i) sum += us[i] - c.u[i], mag += (us[i] - c.u[i]).norm();
  ASSERT_GT(mag, 0);
  EXPECT_LE(sum.norm(), 1e-13 * mag);
}

// ---- artificial viscosity (artificial_viscosity.hpp) -----------------------------------------------

// a_i = nu (d + 2)(2d/(lambda0 n0)) sum_{j fluid, u_ij.r_ij < 0} (u_ij.e_ij) e_ij w_ij.
TEST(GoldenFluid, ArtificialViscosityMatchesItsFormulaAndIsEqualAndOpposite) {
  const Config c = make_config();
  const Real n0 = 6.2, lambda0 = 1.09 * kL0 * kL0, nu = 2.5e-4;
  std::vector<Vec<2>> want(6, Vec<2>::Zero());
  int approaching = 0, receding = 0;
  for (Index i = 0; i < Config::kFluid; ++i)
    for (Index j = 0; j < Config::kFluid; ++j) {  // fluid partners only: the wall 5 never counts
      if (j == i) continue;
      const Vec<2> r = c.x[j] - c.x[i];
      const Real d = r.norm();
      if (d >= kRe) continue;
      const Vec<2> e = r / d;
      const Real un = (c.u[j] - c.u[i]).dot(e);
      if (un >= 0) {
        ++receding;
        continue;
      }
      ++approaching;
      want[i] += nu * 4 * 4 / (lambda0 * n0) * un * w_ko(d, kRe) * e;
    }
  ASSERT_GT(approaching, 0);
  ASSERT_GT(receding, 0) << "the configuration must exercise both branches";
  std::vector<Vec<2>> got(6, Vec<2>::Zero());
  artificial_viscosity_acceleration<2>(c.x, c.u, c.nl, Weight{WeightFunction::KoshizukaOka, kRe}, n0, lambda0, nu,
                                       Range{0, Config::kFluid}, got);
  expect_all_near<2>(got, want, 0, Config::kFluid, "artificial viscosity");
  Vec<2> sum = Vec<2>::Zero();
  Real mag = 0;
  for (Index i = 0; i < Config::kFluid; ++i) sum += got[i], mag += got[i].norm();
  EXPECT_LE(sum.norm(), 1e-14 * mag);
}

// ---- collision and dynamic stabilisation: a tighter cluster -----------------------------------------

// Particles 0-2 fluid, 3 a wall; distances 0.69-0.83 l0 (below alpha l0 = 0.85 l0 and d = 0.95 l0),
// 2-3 beyond both.
struct Cluster {
  std::vector<Vec<2>> x, u, du;
  NeighborList nl;
};
Cluster make_cluster() {
  Cluster c;
  const Real pos[4][2] = {{0, 0}, {0.62, 0.31}, {0.05, 0.78}, {0.7, -0.45}};
  const Real vel[4][2] = {{0.8, 0.1}, {-0.3, 0.2}, {0.1, -0.9}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    c.x.emplace_back(pos[i][0] * kL0, pos[i][1] * kL0);
    c.u.emplace_back(vel[i][0], vel[i][1]);
  }
  c.du.assign(4, Vec<2>::Zero());
  BruteForceSearch<2> s;
  s.build(c.x, 2 * kL0, c.nl);
  return c;
}

// du_i = -k m_j/(m_i + m_j) v_n r_ij / r^2 for r < alpha l0 and v_n = (u_i - u_j).r_ij > 0;
// factor 1/2 for a fluid partner, 1 for a boundary one; u += du, x += dt du.
TEST(GoldenFluid, CollisionMatchesItsFormulaWithFluidAndWallPartners) {
  const Real dist = 0.85 * kL0, k = 0.2, dt = 1e-4;
  for (const bool with_boundaries : {true, false}) {
    Cluster c = make_cluster();
    const std::vector<Vec<2>> x0 = c.x, u0 = c.u;
    std::vector<Vec<2>> du(4, Vec<2>::Zero());
    int pairs = 0;
    for (Index i = 0; i < 3; ++i)
      for (Index j = 0; j < 4; ++j) {
        if (j == i) continue;
        const bool fluid_j = j < 3;
        if (!fluid_j && !with_boundaries) continue;
        const Vec<2> r = x0[j] - x0[i];
        if (r.norm() >= dist) continue;
        const Real vn = (u0[i] - u0[j]).dot(r);
        if (vn <= 0) continue;
        ++pairs;
        du[i] -= k * (fluid_j ? 0.5 : 1.0) * vn / r.squaredNorm() * r;
      }
    ASSERT_GE(pairs, 2);
    Index changed_want = 0;
    for (Index i = 0; i < 3; ++i) changed_want += du[i].squaredNorm() > 0 ? 1 : 0;
    const Index changed = apply_particle_collision<2>(c.x, c.u, c.nl, Range{0, 3}, CollisionParams{dist, k, with_boundaries},
                                                      dt, c.du);
    EXPECT_EQ(changed, changed_want);
    std::vector<Vec<2>> got_du(4), got_dx(4), want_dx(4);
    for (Index i = 0; i < 4; ++i) {
      got_du[i] = c.u[i] - u0[i];
      got_dx[i] = c.x[i] - x0[i];
      want_dx[i] = dt * du[i];
    }
    expect_all_near<2>(got_du, du, 0, 3, "collision du");
    // x + dt du is O(l0): its change carries the round-off of x itself (1e-16 l0).
    for (Index i = 0; i < 3; ++i) EXPECT_LE((got_dx[i] - want_dx[i]).norm(), 4e-16 * kL0) << i;
    EXPECT_EQ(c.u[3], u0[3]);
    EXPECT_EQ(c.x[3], x0[3]);
    if (!with_boundaries) {  // fluid pairs only: momentum exact
      const Vec<2> dp = got_du[0] + got_du[1] + got_du[2];
      EXPECT_LE(dp.norm(), 1e-15 * (got_du[0].norm() + got_du[1].norm() + got_du[2].norm()));
    }
  }
}

// du_i = -(1/(2 n0 dt)) sum_{r_ij < d} (d - r_ij) r_ij / r_ij, x += dt du, all partners.
TEST(GoldenFluid, DynamicStabilisationMatchesItsFormula) {
  Cluster c = make_cluster();
  const Real d = 0.95 * kL0, n0 = 6.54, dt = 2e-4;
  const std::vector<Vec<2>> x0 = c.x, u0 = c.u;
  std::vector<Vec<2>> du(4, Vec<2>::Zero());
  for (Index i = 0; i < 3; ++i)
    for (Index j = 0; j < 4; ++j) {
      if (j == i) continue;
      const Vec<2> r = x0[j] - x0[i];
      const Real rr = r.norm();
      if (rr >= d) continue;
      du[i] -= (d - rr) / rr * r / (2 * n0 * dt);
    }
  const Index moved = apply_dynamic_stabilisation<2>(c.x, c.u, c.nl, Range{0, 3}, DynamicStabilisationParams{d, n0}, dt,
                                                     c.du);
  EXPECT_EQ(moved, 3u);
  std::vector<Vec<2>> got(4);
  for (Index i = 0; i < 4; ++i) got[i] = c.u[i] - u0[i];
  expect_all_near<2>(got, du, 0, 3, "DS du");
  for (Index i = 0; i < 3; ++i) EXPECT_LE((c.x[i] - x0[i] - dt * du[i]).norm(), 4e-16 * kL0) << i;
  EXPECT_EQ(c.x[3], x0[3]);
  // Literal: particle 1 alone with the wall (r = sqrt(0.08^2 + 0.76^2) l0 = 0.764199 l0) is pushed
  // away from it by (0.95 - 0.764199) l0 / (2 n0 dt) = 0.7102488 m/s (python).
  std::vector<Vec<2>> px = {x0[1], x0[3]}, pu = {Vec<2>::Zero(), Vec<2>::Zero()}, pdu(2);
  NeighborList pnl;
  BruteForceSearch<2>().build(px, 2 * kL0, pnl);
  apply_dynamic_stabilisation<2>(px, pu, pnl, Range{0, 1}, DynamicStabilisationParams{d, n0}, dt, pdu);
  EXPECT_NEAR(pu[0].norm(), 0.7102488, 1e-7);
  EXPECT_LT(pu[0].dot(x0[3] - x0[1]), 0);
}

// ---- PPE matrix (ppe_assembly.hpp) ------------------------------------------------------------------

// A_ii = sum_{j not Excluded} a_ij + s, A_ij = -a_ij (j unknown),
// b_i = -RHS_i + sum_{j Dirichlet} a_ij p_D,j + sum_{j Excluded} a_ij rho g.(x_j - x_i).
TEST(GoldenFluid, PpeMatrixAndRightHandSideMatchTheirFormulas) {
  const Config c = make_config();
  // roles: 0 Inner, 1 Inner, 2 Surface (Dirichlet), 3 Inner, 4 Boundary (wall row), 5 Excluded
  const std::vector<PpeRole> roles = {PpeRole::Inner, PpeRole::Inner, PpeRole::Surface,
                                      PpeRole::Inner, PpeRole::Boundary, PpeRole::Excluded};
  const std::vector<Real> source = {-3.1e5, 1.7e5, 0.0, 2.2e5, -0.9e5, 0.0};
  const std::vector<Real> pd = {0, 0, 321.0, 0, 0, 0};
  const Real n0 = 6.3, lambda0 = 1.05 * kL0 * kL0, shift = 2.5e3;
  const Vec<2> g(0, -9.81);
  for (const auto form : {LaplacianForm::Standard, LaplacianForm::HigherOrder}) {
    const PpeMatrixTerms<2> terms{Weight{WeightFunction::KoshizukaOka, kRe}, n0, lambda0, form, shift, kRho, g};
    PpeSystem sys;
    assemble_ppe<2>(c.x, c.nl, roles, source, pd, terms, sys);
    const std::vector<Index> unknowns = {0, 1, 3, 4};
    ASSERT_EQ(sys.particle_of_row, unknowns);
    auto a_ij = [&](Index i, Index j) -> Real {
      const Real r = (c.x[j] - c.x[i]).norm();
      if (r >= kRe) return 0;
      return form == LaplacianForm::Standard ? 4 * w_ko(r, kRe) / (lambda0 * n0) : 3 * kRe / (n0 * r * r * r);
    };
    Eigen::MatrixXd A_want = Eigen::MatrixXd::Zero(4, 4);
    Eigen::VectorXd b_want = Eigen::VectorXd::Zero(4);
    for (Index k = 0; k < 4; ++k) {
      const Index i = unknowns[k];
      A_want(k, k) = shift;
      b_want(k) = -source[i];
      for (Index j = 0; j < 6; ++j) {
        if (j == i) continue;
        const Real a = a_ij(i, j);
        if (roles[j] == PpeRole::Excluded) {
          b_want(k) += a * kRho * g.dot(c.x[j] - c.x[i]);
          continue;
        }
        A_want(k, k) += a;
        const auto col = std::find(unknowns.begin(), unknowns.end(), j);
        if (col != unknowns.end()) A_want(k, col - unknowns.begin()) = -a;
        else b_want(k) += a * pd[j];
      }
    }
    const Eigen::MatrixXd A = Eigen::MatrixXd(sys.matrix);
    const Real scale = A_want.cwiseAbs().maxCoeff();
    EXPECT_LE((A - A_want).cwiseAbs().maxCoeff(), kRel * scale) << "A, form " << static_cast<int>(form);
    EXPECT_LE((sys.rhs - b_want).cwiseAbs().maxCoeff(), kRel * b_want.cwiseAbs().maxCoeff()) << "b";
    EXPECT_EQ((A - A.transpose()).cwiseAbs().maxCoeff(), 0.0) << "A symmetric bit for bit";
    // Particle 4 (Boundary) has the Excluded 5 inside re: b carries its hydrostatic term.
    EXPECT_GT(a_ij(4, 5), 0);
  }
}

// ---- PPE source (ppe_source.hpp) and the pressure of Excluded particles (boundary_pressure.hpp) ------

// <div u>_i = (d/n0) sum_j (u_j - u_i).r_ij w_ij / r^2 at every PPE unknown (0 elsewhere); at a row
// outside the fluid range only fluid partners count.
TEST(GoldenFluid, VelocityDivergenceOfThePpeSourceMatchesItsFormula) {
  const Config c = make_config();
  const std::vector<PpeRole> roles = {PpeRole::Inner, PpeRole::Inner, PpeRole::Surface,
                                      PpeRole::Inner, PpeRole::Boundary, PpeRole::Boundary};
  const Real n0 = 6.4;
  // Particle 4 is treated as a wall row here (fluid range 0-3), so its pair with 5 must drop out.
  const Range fluid{0, 4};
  std::vector<Real> want(6, 0.0);
  for (Index i = 0; i < 6; ++i) {
    if (!is_ppe_unknown(roles[i])) continue;
    for (Index j = 0; j < 6; ++j) {
      if (j == i || (!fluid.contains(i) && !fluid.contains(j))) continue;
      const Vec<2> r = c.x[j] - c.x[i];
      const Real d = r.norm();
      if (d >= kRe) continue;
      want[i] += 2 / n0 * (c.u[j] - c.u[i]).dot(r) * w_ko(d, kRe) / (d * d);
    }
  }
  std::vector<Real> got(6, -1.0);
  velocity_divergence<2>(c.x, c.u, c.nl, Weight{WeightFunction::KoshizukaOka, kRe}, n0, roles, got, fluid);
  Real scale = 0;
  for (const Real v : want) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0);
  for (Index i = 0; i < 6; ++i) EXPECT_NEAR(got[i], want[i], kRel * scale) << i;
  EXPECT_EQ(got[2], 0.0) << "a Surface row has no source";
}

// RHS_i = (1 - gamma)(rho/dt) div_i - gamma (rho/dt^2)(n*_i - n0)/n0 (mixed) and
// RHS_i = -(rho/(n0 dt)) [Dn*_i + (|n_i - n0|/n0) Dn_i + (|Dn_i| dt/n0)(n_i - n0)/dt] (HS + ECS) at
// the unknowns, 0 elsewhere.
TEST(GoldenFluid, PpeSourcesMatchTheirFormulas) {
  const std::vector<PpeRole> roles = {PpeRole::Inner, PpeRole::Surface, PpeRole::Boundary, PpeRole::Excluded};
  const std::vector<Real> div = {-31.0, 12.0, 7.5, 3.0}, n_star = {6.61, 6.40, 6.52, 6.3};
  const std::vector<Real> dn_star = {4.1, -2.0, -0.7, 1.0}, n_k = {6.58, 6.45, 6.49, 6.3}, dn_k = {-3.3, 1.2, 2.9, 0.5};
  const Real n0 = 6.54, rho = 998.0, dt = 4e-4, gamma = 0.01;
  std::vector<Real> mixed(4, -1.0), hs(4, -1.0);
  mixed_source(roles, div, n_star, n0, rho, dt, gamma, mixed);
  hs_ecs_source(roles, dn_star, n_k, dn_k, n0, rho, dt, hs);
  for (Index i = 0; i < 4; ++i) {
    const bool unknown = roles[i] == PpeRole::Inner || roles[i] == PpeRole::Boundary;
    const Real m = unknown ? (1 - gamma) * rho / dt * div[i] - gamma * rho / (dt * dt) * (n_star[i] - n0) / n0 : 0.0;
    const Real h = unknown ? -(rho / (n0 * dt)) * (dn_star[i] + std::abs(n_k[i] - n0) / n0 * dn_k[i] +
                                                   std::abs(dn_k[i]) * dt / n0 * (n_k[i] - n0) / dt)
                           : 0.0;
    EXPECT_NEAR(mixed[i], m, kRel * std::abs(m)) << i;
    EXPECT_NEAR(hs[i], h, kRel * std::abs(h)) << i;
  }
}

// With the equation-of-state offset eps_i (the incremental compressibility's n = n0 (1 + eps_i)),
// the density terms measure n from n0 (1 + eps_i): mixed RHS_i = ... - gamma (rho/dt^2)((n*_i - n0)/n0
// - eps_i), HS + ECS with n_i - n0 (1 + eps_i). A fluid already at its equation-of-state density and at
// rest (div = Dn = 0) has no source: the pressure it holds is not pushed further.
TEST(GoldenFluid, PpeSourcesMeasureTheDensityFromTheEquationOfState) {
  const std::vector<PpeRole> roles = {PpeRole::Inner, PpeRole::Surface, PpeRole::Boundary, PpeRole::Excluded};
  const std::vector<Real> div = {-31.0, 12.0, 7.5, 3.0}, n_star = {6.61, 6.40, 6.52, 6.3};
  const std::vector<Real> dn_star = {4.1, -2.0, -0.7, 1.0}, n_k = {6.58, 6.45, 6.49, 6.3}, dn_k = {-3.3, 1.2, 2.9, 0.5};
  // eps_i = k p_i: the pressures and the coefficient K alpha_c (here 2e-9 1/Pa).
  const Real k_eos = 2e-9;
  const std::vector<Real> p = {1e6, -5e5, 2e6, 5e6};
  std::vector<Real> eps;
  for (const Real pi : p) eps.push_back(k_eos * pi);
  const Real n0 = 6.54, rho = 998.0, dt = 4e-4, gamma = 0.01;
  std::vector<Real> mixed(4, -1.0), hs(4, -1.0);
  mixed_source(roles, div, n_star, n0, rho, dt, gamma, mixed, p, k_eos);
  hs_ecs_source(roles, dn_star, n_k, dn_k, n0, rho, dt, hs, p, k_eos);
  for (Index i = 0; i < 4; ++i) {
    const bool unknown = roles[i] == PpeRole::Inner || roles[i] == PpeRole::Boundary;
    const Real m = unknown ? (1 - gamma) * rho / dt * div[i] - gamma * rho / (dt * dt) * ((n_star[i] - n0) / n0 - eps[i]) : 0.0;
    const Real dev = n_k[i] - n0 * (1 + eps[i]);
    const Real h = unknown ? -(rho / (n0 * dt)) * (dn_star[i] + std::abs(dev) / n0 * dn_k[i] + std::abs(dn_k[i]) * dt / n0 * dev / dt)
                           : 0.0;
    EXPECT_NEAR(mixed[i], m, kRel * std::abs(m)) << i;
    EXPECT_NEAR(hs[i], h, kRel * std::abs(h)) << i;
  }
  const std::vector<Real> zero(4, 0.0), at_eos = {n0 * (1 + eps[0]), n0, n0 * (1 + eps[2]), n0};
  mixed_source(roles, zero, at_eos, n0, rho, dt, gamma, mixed, p, k_eos);
  hs_ecs_source(roles, zero, at_eos, zero, n0, rho, dt, hs, p, k_eos);
  for (Index i = 0; i < 4; ++i) {
    EXPECT_NEAR(mixed[i], 0.0, 1e-9 * rho / (dt * dt)) << i;
    EXPECT_EQ(hs[i], 0.0) << i;
  }
}

// p_e = sum_j w_ej (p_j + rho g.(x_e - x_j)) / sum_j w_ej over j with a PPE pressure (Inner,
// Surface, Boundary), clamped at 0 when asked; Isolated -> 0; every other particle untouched.
TEST(GoldenFluid, ExcludedPressureExtrapolationMatchesItsFormula) {
  const Config c = make_config();
  // 5 (the wall) and 3 Excluded; 2 Isolated (not a pressure source, set to 0).
  const std::vector<PpeRole> roles = {PpeRole::Inner, PpeRole::Surface, PpeRole::Isolated,
                                      PpeRole::Excluded, PpeRole::Boundary, PpeRole::Excluded};
  const Vec<2> g(0.0, -9.81);
  for (const bool clamp : {false, true}) {
    std::vector<Real> p = c.p;
    p[0] = -500.0;  // a negative source pressure: the extrapolated value of 3 may come out negative
    const std::vector<Real> before = p;
    extrapolate_excluded_pressure<2>(c.x, c.nl, roles, Weight{WeightFunction::KoshizukaOka, kRe}, kRho, g, clamp, p);
    for (const Index e : {Index{3}, Index{5}}) {
      Real sw = 0, sp = 0;
      for (Index j = 0; j < 6; ++j) {
        if (j == e || !has_ppe_pressure(roles[j])) continue;
        const Real d = (c.x[e] - c.x[j]).norm();
        if (d >= kRe) continue;
        sw += w_ko(d, kRe);
        sp += w_ko(d, kRe) * (before[j] + kRho * g.dot(c.x[e] - c.x[j]));
      }
      ASSERT_GT(sw, 0);
      Real want = sp / sw;
      if (clamp) want = std::max(want, 0.0);
      EXPECT_NEAR(p[e], want, kRel * std::abs(sp / sw)) << "particle " << e << (clamp ? " clamped" : "");
    }
    if (clamp) {
      EXPECT_EQ(p[3], 0.0);
    } else {
      EXPECT_LT(p[3], 0.0) << "the configuration must exercise the clamp";
    }
    EXPECT_EQ(p[2], 0.0);
    for (const Index i : {Index{0}, Index{1}, Index{4}}) EXPECT_EQ(p[i], before[i]);
  }
}

// ---- weakly compressible model (weakly_compressible.hpp; the rate of ppe_source.hpp) ----------------

// out_i = coef (2d/(lambda0 n0_lap)) sum_{j fluid, not Isolated} (n_j - n_i - n0 g.r_ij / c0^2) w_ij for
// fluid i not Isolated, else 0; the pair term is antisymmetric, so sum_i out_i = 0.
TEST(GoldenFluid, NumberDensityDiffusionMatchesItsFormulaAndConservesSumN) {
  const Config c = make_config();
  const std::vector<Real> n = {6.61, 6.47, 6.55, 6.40, 6.72, 6.50};
  std::vector<PpeRole> roles(6, PpeRole::Inner);
  roles[3] = PpeRole::Isolated;
  roles[5] = PpeRole::Excluded;
  const Real n0 = 6.54, n0_lap = 6.3, lambda0 = 1.05 * kL0 * kL0, coef = 0.1 * 30.0 * kL0, c0 = 30.0;
  const Vec<2> g(0.3, -9.81);
  std::vector<Real> want(6, 0.0);
  for (Index i = 0; i < Config::kFluid; ++i) {
    if (roles[i] == PpeRole::Isolated) continue;
    for (Index j = 0; j < Config::kFluid; ++j) {
      if (j == i || roles[j] == PpeRole::Isolated) continue;
      const Vec<2> r = c.x[j] - c.x[i];
      want[i] += coef * 4 / (lambda0 * n0_lap) * (n[j] - n[i] - n0 * g.dot(r) / (c0 * c0)) * w_ko(r.norm(), kRe);
    }
  }
  std::vector<Real> got(6, -1.0);
  number_density_diffusion<2>(c.x, c.nl, n, roles, Range{0, Config::kFluid}, Weight{WeightFunction::KoshizukaOka, kRe},
                              n0, n0_lap, lambda0, coef, g, c0, got);
  Real scale = 0, sum = 0, mag = 0;
  for (const Real v : want) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0);
  for (Index i = 0; i < 6; ++i) {
    EXPECT_NEAR(got[i], want[i], kRel * scale) << i;
    sum += got[i];
    mag += std::abs(got[i]);
  }
  EXPECT_EQ(got[3], 0.0);
  EXPECT_EQ(got[5], 0.0);
  EXPECT_LE(std::abs(sum), 1e-14 * mag);
}

// (Dn/Dt)_i = sum_j w'(r) r_ij.(u_j - u_i)/r = -re sum_j r_ij.u_ij / r^3 (Koshizuka kernel); at a
// particle outside the fluid range only fluid partners count.
TEST(GoldenFluid, NumberDensityRateMatchesItsFormula) {
  const Config c = make_config();
  std::vector<Real> want(6, 0.0);
  for (Index i = 0; i < 6; ++i)
    for (Index j = 0; j < 6; ++j) {
      if (j == i || (i >= Config::kFluid && j >= Config::kFluid)) continue;
      const Vec<2> r = c.x[j] - c.x[i];
      const Real d = r.norm();
      if (d >= kRe) continue;
      want[i] += -kRe * r.dot(c.u[j] - c.u[i]) / (d * d * d);
    }
  std::vector<Real> got(6, 0.0);
  number_density_rate<2>(c.x, c.u, c.nl, Weight{WeightFunction::KoshizukaOka, kRe}, 6, got, Range{0, Config::kFluid});
  Real scale = 0;
  for (const Real v : want) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0);
  for (Index i = 0; i < 6; ++i) EXPECT_NEAR(got[i], want[i], kRel * scale) << i;
}

// p = (rho0 c0^2 / gamma) [(n/n0)^gamma - 1], and its inverse.
TEST(GoldenFluid, TaitEquationOfStateMatchesItsFormula) {
  const EquationOfState tait{1000.0, 20.0, 7.0, 6.5};
  const EquationOfState linear{1000.0, 20.0, 1.0, 6.5};
  const Real n = 6.6;
  const Real want = 1000.0 * 400.0 / 7.0 * (std::pow(6.6 / 6.5, 7.0) - 1);
  EXPECT_NEAR(tait.pressure(n), want, kRel * want);
  // Literal (python): 400000/7 * ((6.6/6.5)^7 - 1) = 6445.26556 Pa; linear: 400000 * 0.1/6.5 = 6153.8462 Pa.
  EXPECT_NEAR(tait.pressure(n), 6445.26556, 1e-5);
  EXPECT_NEAR(linear.pressure(n), 6153.8462, 1e-4);
  EXPECT_NEAR(tait.number_density(tait.pressure(n)), n, kRel * n);
  EXPECT_NEAR(linear.number_density(linear.pressure(n)), n, kRel * n);
}

// ---- 3D: the factors d of the 3D instantiations -------------------------------------------------------

// Five particles in 3D (positions in l0, every pair inside re = 2.1 l0): the symmetric-sum and
// Koshizuka gradients (factor d = 3), the standard (2d = 6) and HL (w'' + (d - 3) w'/r = 2 re/r^3 for
// the Koshizuka kernel) viscous Laplacians and the coupling pair term, against their formulas.
TEST(GoldenFluid, ThreeDimensionalPairTermsUseTheirDimensionFactors) {
  const Real pos[5][3] = {{0, 0, 0}, {0.92, 0.21, -0.13}, {0.17, 1.04, 0.3}, {-0.4, 0.35, 0.88}, {0.6, 0.55, 1.02}};
  const Real vel[5][3] = {{0.1, -0.2, 0.3}, {-0.4, 0.1, 0.0}, {0.25, 0.3, -0.15}, {0.0, -0.5, 0.2}, {0.3, 0.1, -0.4}};
  const std::vector<Real> p = {1200.0, 950.0, 1480.0, 610.0, 1730.0};
  std::vector<Vec<3>> x, u;
  for (int i = 0; i < 5; ++i) {
    x.emplace_back(pos[i][0] * kL0, pos[i][1] * kL0, pos[i][2] * kL0);
    u.emplace_back(vel[i][0], vel[i][1], vel[i][2]);
  }
  NeighborList nl;
  BruteForceSearch<3>().build(x, 1.5 * kRe, nl);
  const Real n0 = 30.0, lambda0 = 1.5 * kL0 * kL0;
  Real phat[5];
  for (Index i = 0; i < 5; ++i) {
    phat[i] = p[i];
    for (Index j = 0; j < 5; ++j)
      if (j != i && (x[j] - x[i]).norm() < kRe) phat[i] = std::min(phat[i], p[j]);
  }
  for (const auto form : {PressureGradientForm::SymmetricSum, PressureGradientForm::Original}) {
    PressureGradientTerms t;
    t.weight = Weight{WeightFunction::KoshizukaOka, kRe};
    t.n0 = n0;
    t.form = form;
    t.density_kg_m3 = kRho;
    std::vector<Real> ph(5);
    std::vector<Vec<3>> got(5, Vec<3>::Zero()), want(5, Vec<3>::Zero());
    pressure_gradient_acceleration<3>(x, nl, p, Range{0, 5}, t, ph, got);
    for (Index i = 0; i < 5; ++i)
      for (Index j = 0; j < 5; ++j) {
        if (j == i) continue;
        const Vec<3> r = x[j] - x[i];
        const Real d = r.norm();
        ASSERT_LT(d, kRe);
        const Real sij = form == PressureGradientForm::SymmetricSum ? p[i] + p[j] : p[j] - phat[i];
        want[i] += -3 / (n0 * kRho) * sij * w_ko(d, kRe) / (d * d) * r;
      }
    expect_all_near<3>(got, want, 0, 5, "3D gradient");
  }
  for (const auto form : {LaplacianForm::Standard, LaplacianForm::HigherOrder}) {
    const Real nu = 1e-2, dt = 1e-3;
    std::vector<Vec<3>> got(5, Vec<3>::Zero()), want(5, Vec<3>::Zero());
    predict_velocity<3>(x, u, nl, ViscousLaplacian<3>{Weight{WeightFunction::KoshizukaOka, kRe}, n0, lambda0, form}, nu,
                        Vec<3>::Zero(), dt, Range{0, 5}, got);
    for (Index i = 0; i < 5; ++i) {
      got[i] -= u[i];
      for (Index j = 0; j < 5; ++j) {
        if (j == i) continue;
        const Real d = (x[j] - x[i]).norm();
        const Real a = form == LaplacianForm::Standard ? 6 * w_ko(d, kRe) / (lambda0 * n0) : 2 * kRe / (n0 * d * d * d);
        want[i] += dt * nu * a * (u[j] - u[i]);
      }
    }
    expect_all_near<3>(got, want, 0, 5, form == LaplacianForm::Standard ? "3D standard Laplacian" : "3D HL");
  }
  const CouplingForceTerms ct{Weight{WeightFunction::KoshizukaOka, kRe}, n0, kRho, kRho * kL0 * kL0 * kL0};
  const Vec<3> a = fluid_solid_pair_acceleration<3>(Vec<3>(x[4] - x[0]), p[0], p[4], ct);
  const Vec<3> r = x[4] - x[0];
  const Vec<3> want = -3 / (n0 * kRho) * (p[0] + p[4]) * w_ko(r.norm(), kRe) / r.squaredNorm() * r;
  EXPECT_LE((a - want).norm(), kRel * want.norm());
}

}  // namespace
}  // namespace mpsfsi
