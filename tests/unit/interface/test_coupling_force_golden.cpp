// SPDX-License-Identifier: MIT
// Golden-value test of the fluid-solid coupling force (issue 15, LAMMPS force-style): three fluid and
// two solid particles at irregular positions with given pressures; apply_coupling_force against the
// formula of coupling_force.hpp written out by hand here,
//   a_{f<-s} = -(1/rho_f)(d/n0)(p_f + p_s) r_fs w / |r_fs|^2,  r_fs = x_s - x_f,  F_s = -m_f sum_f a_{f<-s},
// relative 1e-12; and, with the fluid's own pressure gradient on the coupled branch
// (pressure_gradient.hpp: the symmetric sum next to a coupled particle, coupled pairs skipped), the
// total force on fluid + solid is zero and so is its torque (every pair term is central).
#include "core/brute_force_search.hpp"
#include "fluid/pressure_gradient.hpp"
#include "interface/coupling_force.hpp"
#include "unit/golden.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mpsfsi {
namespace {

using golden::kRel;
using golden::w_ko;

constexpr Real kL0 = 0.01, kRe = 2.1 * kL0, kRho = 1000;
constexpr Index kNf = 3, kN = 5;  // 0-2 fluid, 3-4 solid

struct Config {
  std::vector<Vec<2>> x;
  std::vector<Real> p;
  NeighborList nl;
};

// Fluid 0 and 1 see both solid particles; fluid 2 sees none (2-3 at 2.30 l0 > re) and only fluid 0.
Config make_config() {
  Config c;
  const Real pos[kN][2] = {{0, 0}, {0.9, 0.35}, {-1.2, -0.8}, {1.1, -0.95}, {1.9, -0.3}};
  for (const auto& q : pos) c.x.emplace_back(q[0] * kL0, q[1] * kL0);
  c.p = {1500.0, 820.0, 2300.0, 1100.0, 640.0};
  BruteForceSearch<2> s;
  s.build(c.x, 1.5 * kRe, c.nl);
  return c;
}

Real lattice_n0() { return 4 * 1.1 + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * 0.05; }

CouplingForceTerms terms() {
  return CouplingForceTerms{Weight{WeightFunction::KoshizukaOka, kRe}, lattice_n0(), kRho, kRho * kL0 * kL0};
}

Vec<2> hand_pair(const Config& c, Index f, Index s) {
  const Vec<2> r = c.x[s] - c.x[f];
  const Real d = r.norm();
  if (d >= kRe) return Vec<2>::Zero();
  return -(2 / (lattice_n0() * kRho)) * (c.p[f] + c.p[s]) * w_ko(d, kRe) / (d * d) * r;
}

TEST(GoldenCoupling, CouplingForceMatchesItsFormulaPairByPair) {
  const Config c = make_config();
  const Real mf = kRho * kL0 * kL0;
  std::vector<Vec<2>> accel(kN), want_accel(kN), force(2, Vec<2>::Constant(99.0)), want_force(2, Vec<2>::Zero());
  for (Index i = 0; i < kN; ++i) accel[i] = want_accel[i] = Vec<2>(0.1 * i, -0.2 * i);  // added to, not overwritten
  Index pairs = 0;
  for (Index s = kNf; s < kN; ++s)
    for (Index f = 0; f < kNf; ++f) {
      const Vec<2> a = hand_pair(c, f, s);
      if (a.squaredNorm() > 0) ++pairs;
      want_accel[f] += a;
      want_force[s - kNf] -= mf * a;
    }
  ASSERT_EQ(pairs, 4u);
  const CouplingForceResult<2> r = apply_coupling_force<2>(c.x, c.p, c.nl, Range{0, kNf}, Range{kNf, kN}, terms(), accel, force);
  EXPECT_EQ(r.pairs, pairs);
  golden::expect_all_near<2>(accel, want_accel, 0, kNf, "fluid acceleration");
  for (Index i = kNf; i < kN; ++i) EXPECT_EQ(accel[i], want_accel[i]) << "solid entries of fluid_accel untouched";
  golden::expect_all_near<2>(force, want_force, 0, 2, "solid force");
  // Each pair equal and opposite: sum_f m_f (a_f - a_f^before) + sum_s F_s = 0.
  Vec<2> total = force[0] + force[1];
  for (Index f = 0; f < kNf; ++f) total += mf * (accel[f] - Vec<2>(0.1 * f, -0.2 * f));
  EXPECT_LE(total.norm(), 1e-15 * (force[0].norm() + force[1].norm()));
  // The single pair on its own, and a literal: f = 0, s = 3, r = (1.1, -0.95) l0, p_f + p_s = 2600 Pa
  // gives a = (-18.41829, 15.90671) m/s^2 (python, the formula above).
  const Vec<2> a03 = fluid_solid_pair_acceleration<2>(Vec<2>(c.x[3] - c.x[0]), c.p[0], c.p[3], terms());
  EXPECT_LE((a03 - hand_pair(c, 0, 3)).norm(), kRel * a03.norm());
  EXPECT_NEAR(a03.x(), -18.41829, 1e-5);
  EXPECT_NEAR(a03.y(), 15.90671, 1e-5);
  EXPECT_EQ(fluid_solid_pair_acceleration<2>(Vec<2>(c.x[3] - c.x[2]), c.p[2], c.p[3], terms()), Vec<2>::Zero()) << "beyond re";
}

// The fluid's own gradient with terms.coupled = the solid range: fluid 0 and 1 touch the solid and
// sum (p_i + p_j) over their fluid pairs only; fluid 2 touches none and keeps its form (here the
// Koshizuka form p_j - phat_i, phat over all neighbours inside re, solid included).
TEST(GoldenCoupling, PressureGradientNextToTheSolidUsesTheSymmetricSumAndSkipsSolidPairs) {
  const Config c = make_config();
  const Real n0 = lattice_n0();
  for (const auto form : {PressureGradientForm::Original, PressureGradientForm::SymmetricSum}) {
    PressureGradientTerms t;
    t.weight = Weight{WeightFunction::KoshizukaOka, kRe};
    t.n0 = n0;
    t.form = form;
    t.density_kg_m3 = kRho;
    t.coupled = Range{kNf, kN};
    std::vector<Real> phat(kN);
    std::vector<Vec<2>> got(kN, Vec<2>::Zero()), want(kN, Vec<2>::Zero());
    pressure_gradient_acceleration<2>(c.x, c.nl, c.p, Range{0, kNf}, t, phat, got);
    for (Index i = 0; i < kNf; ++i) {
      bool touches = false;
      Real ph = c.p[i];
      for (Index j = 0; j < kN; ++j)
        if (j != i && (c.x[j] - c.x[i]).norm() < kRe) {
          touches = touches || j >= kNf;
          ph = std::min(ph, c.p[j]);
        }
      Vec<2> s = Vec<2>::Zero();
      for (Index j = 0; j < kN; ++j) {
        const Vec<2> r = c.x[j] - c.x[i];
        const Real d = r.norm();
        if (j == i || d >= kRe) continue;
        if (touches && j >= kNf) continue;
        const Real sij = (touches || form == PressureGradientForm::SymmetricSum) ? c.p[i] + c.p[j] : c.p[j] - ph;
        s += sij * w_ko(d, kRe) / (d * d) * r;
      }
      want[i] = -2 * s / (n0 * kRho);
      EXPECT_EQ(touches, i < 2) << i;
    }
    golden::expect_all_near<2>(got, want, 0, kNf, "gradient with coupled range");
  }
}

TEST(GoldenCoupling, FluidPlusSolidPressureForcesHaveZeroSumAndZeroTorque) {
  const Config c = make_config();
  const Real mf = kRho * kL0 * kL0;
  PressureGradientTerms t;
  t.weight = Weight{WeightFunction::KoshizukaOka, kRe};
  t.n0 = lattice_n0();
  t.form = PressureGradientForm::SymmetricSum;  // the fluid-fluid pairs of particle 2 antisymmetric too
  t.density_kg_m3 = kRho;
  t.coupled = Range{kNf, kN};
  std::vector<Real> phat(kN);
  std::vector<Vec<2>> a(kN, Vec<2>::Zero()), F(2, Vec<2>::Zero());
  pressure_gradient_acceleration<2>(c.x, c.nl, c.p, Range{0, kNf}, t, phat, a);
  apply_coupling_force<2>(c.x, c.p, c.nl, Range{0, kNf}, Range{kNf, kN}, terms(), a, F);
  Vec<2> sum = Vec<2>::Zero();
  Real torque = 0, mag = 0, mag_t = 0;
  auto add = [&](const Vec<2>& x, const Vec<2>& f) {
    sum += f;
    mag += f.norm();
    torque += x.x() * f.y() - x.y() * f.x();
    mag_t += x.norm() * f.norm();
  };
  for (Index f = 0; f < kNf; ++f) add(c.x[f], mf * a[f]);
  for (Index s = kNf; s < kN; ++s) add(c.x[s], F[s - kNf]);
  ASSERT_GT(mag, 0);
  EXPECT_LE(sum.norm(), 1e-14 * mag);
  EXPECT_LE(std::abs(torque), 1e-14 * mag_t);
}

}  // namespace
}  // namespace mpsfsi
