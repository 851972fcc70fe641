// SPDX-License-Identifier: MIT
// Free body, no gravity, random initial velocity field: total linear and angular momentum are
// conserved to round-off over 10^4 velocity-Verlet steps (method.md §4.1: antisymmetric pair forces
// from a rotation-invariant potential; the kick and the drift each conserve both exactly).
#include "solid_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mpsfsi {
namespace {

using test::add_solid_box;
using test::make_solid;

template <int Dim>
void free_body_conserves_momentum(Vec<Dim> hi, int steps) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<Dim> ps;
  add_solid_box<Dim>(ps, Vec<Dim>::Zero(), hi, l0, 0.1, 17);
  SolidParams params;  // hourglass control on (default), no gravity, no damping
  auto solid = make_solid<Dim>(ps, l0, params);
  // Random velocities of 1 % of c_p (strains of a few per cent build up: a strongly non-linear,
  // chaotic motion), plus a spin of the whole body.
  const Real cp = solid->max_wave_speed_m_s();
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(-1, 1);
  auto v = ps[ps.velocity];
  const auto x = ps[ps.position];
  const Range s = ps.range(Kind::Solid);
  Vec<3> omega(0, 0, 0.2 * cp / hi[0]);
  if constexpr (Dim == 3) omega = Vec<3>(0.1, -0.05, 0.2) * cp / hi[0];
  Real random_kinetic = 0;  // kinetic energy of the random part
  for (Index i = s.begin; i < s.end; ++i) {
    Vec<3> r = Vec<3>::Zero();
    r.template head<Dim>() = x[i] - hi / 2;
    v[i] = omega.cross(r).template head<Dim>();
    Vec<Dim> dv;
    for (int d = 0; d < Dim; ++d) dv[d] = 0.01 * cp * u(rng);
    v[i] += dv;
    random_kinetic += 0.5 * solid->particle_mass(i) * dv.squaredNorm();
  }
  const SolidTotals<Dim> t0 = solid->totals();
  // Scales of the round-off: sum of |m v| and of |x| |m v|.
  Real p_scale = 0, l_scale = 0;
  for (Index i = s.begin; i < s.end; ++i) {
    p_scale += solid->particle_mass(i) * v[i].norm();
    l_scale += solid->particle_mass(i) * v[i].norm() * x[i].norm();
  }
  const Real dt = solid->stable_dt();
  solid->advance_substeps(steps, dt);
  const SolidTotals<Dim> t1 = solid->totals();
  // The body really deformed: the random motion has turned into strain energy of its own order.
  EXPECT_GT(t1.strain_energy_j, 0.2 * random_kinetic);
  const Real dp = (t1.linear_momentum_kg_m_s - t0.linear_momentum_kg_m_s).norm() / p_scale;
  const Real dl = (t1.angular_momentum_kg_m2_s - t0.angular_momentum_kg_m2_s).norm() / l_scale;
  // Round-off: ~1e-16 per operation, accumulated over 1e4 steps (random walk ~ 1e2 x) and over the
  // ~30 pair terms per particle: 1e-12 is three orders above it and ten below any real violation
  // (a missing factor in one pair term gives O(dt |f| steps / p) ~ 1).
  EXPECT_LT(dp, 1e-12) << "relative change of linear momentum";
  EXPECT_LT(dl, 1e-12) << "relative change of angular momentum";
  std::printf("%dD: |dP|/sum|mv| = %.2e, |dL|/sum|x||mv| = %.2e, strain / random kinetic = %.3f\n", Dim, dp, dl,
              t1.strain_energy_j / random_kinetic);
}

TEST(SolidConservation, FreeBodyMomentumOver10000Steps2D) {
  free_body_conserves_momentum<2>(Vec<2>(0.08, 0.05), 10000);
}
TEST(SolidConservation, FreeBodyMomentumOver10000Steps3D) {
  free_body_conserves_momentum<3>(Vec<3>(0.05, 0.04, 0.03), 10000);
}

// A clamped particle set stays at its reference position with zero velocity; a prescribed-velocity
// set moves by exactly the integral of v(t) (midpoint rule, exact for v linear in t).
TEST(SolidConservation, ClampedAndPrescribedSets) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  add_solid_box<2>(ps, Vec<2>::Zero(), Vec<2>(0.1, 0.03), l0);
  SolidParams params;
  params.gravity_m_s2 = {0, -9.81, 0};
  auto solid = make_solid<2>(ps, l0, params);
  const Index clamped = solid->clamp([](const Vec<2>& X, std::int32_t) { return X.x() < 0.02; });
  const Index moved = solid->prescribe_velocity([](const Vec<2>& X, std::int32_t) { return X.x() > 0.08; },
                                                [](Real t) { return Vec<2>(0.0, 0.5 * t); });
  EXPECT_EQ(clamped, 6u);
  EXPECT_EQ(moved, 6u);
  const Real dt = 0.25 * solid->stable_dt();
  const int n = 2000;
  solid->advance_substeps(n, dt);
  const Real T = n * dt;
  const auto x = ps[ps.position];
  const auto v = ps[ps.velocity];
  const auto X = ps[solid->reference_position_field()];
  const Range s = ps.range(Kind::Solid);
  for (Index i = s.begin; i < s.end; ++i) {
    if (X[i].x() < 0.02) {
      EXPECT_EQ(x[i], X[i]);
      EXPECT_EQ(v[i], Vec<2>::Zero());
    } else if (X[i].x() > 0.08) {
      EXPECT_NEAR(x[i].y() - X[i].y(), 0.25 * T * T, 1e-12);
      EXPECT_NEAR(v[i].y(), 0.5 * T, 1e-12);
      EXPECT_NEAR(x[i].x(), X[i].x(), 1e-15);
    }
  }
  EXPECT_NEAR(solid->time(), T, 1e-13 * T);  // n additions of dt
  // Overlapping constraint regions and a load on constrained particles are input errors, not
  // silent overrides: the second set would steal particles, the load would be partly lost.
  EXPECT_THROW(solid->clamp([](const Vec<2>& R, std::int32_t) { return R.x() > 0.07; }), std::invalid_argument);
  EXPECT_THROW(solid->add_load([](const Vec<2>& R, std::int32_t) { return R.x() < 0.03; }, Vec<2>(0, -1.0)),
               std::invalid_argument);
}

// A load is shared equally by the particles chosen and ramped linearly in time.
TEST(SolidConservation, LoadIsSharedAndRamped) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  add_solid_box<2>(ps, Vec<2>::Zero(), Vec<2>(0.1, 0.03), l0);
  auto solid = make_solid<2>(ps, l0);
  const Real ramp = 1e-3;
  EXPECT_EQ(solid->add_load([](const Vec<2>&, std::int32_t) { return true; }, Vec<2>(0, -3.0), ramp), 30u);
  EXPECT_THROW(solid->add_load([](const Vec<2>&, std::int32_t) { return true; }, Vec<2>(0, 1.0), 2 * ramp),
               std::invalid_argument);
  // Free body under a uniform load: the momentum is the impulse of the ramped force, F T^2 / (2 ramp).
  const Real dt = solid->stable_dt();
  const int n = static_cast<int>(std::floor(0.5 * ramp / dt));
  solid->advance_substeps(n, dt);
  const Real T = n * dt;
  EXPECT_NEAR(solid->totals().linear_momentum_kg_m_s.y(), -3.0 * T * T / (2 * ramp), 1e-10 * 3.0 * T);
  // The load's work (budgeted by the run's energy check) is all the external work here, and what the
  // body gained: kinetic energy P^2 / (2 M) of the rigid translation.
  const SolidTotals<2> t = solid->totals();
  EXPECT_GT(t.load_work_j, 0);
  EXPECT_NEAR(t.load_work_j, t.external_work_j, 1e-12 * t.external_work_j);
  const Real M = 30 * 1000.0 * l0 * l0;
  // (measured 1.2 % apart over these few sub-steps: the work sums F . dx with the ramp at mid-step)
  EXPECT_NEAR(t.load_work_j, t.linear_momentum_kg_m_s.squaredNorm() / (2 * M), 0.03 * t.load_work_j);
}

// Particles may be reordered between calls (kinds stay contiguous): the solid notices (ids) and
// rebuilds its reference from the field solid_reference_position, and the motion goes on as if
// nothing happened (to round-off: the neighbour sums run in another order).
TEST(SolidConservation, ReorderingBetweenCallsRebuildsTheReference) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> a, b;
  add_solid_box<2>(a, Vec<2>::Zero(), Vec<2>(0.08, 0.04), l0, 0.1, 3);
  add_solid_box<2>(b, Vec<2>::Zero(), Vec<2>(0.08, 0.04), l0, 0.1, 3);
  auto sa = make_solid<2>(a, l0);
  auto sb = make_solid<2>(b, l0);
  for (auto* ps : {&a, &b}) {
    auto v = (*ps)[ps->velocity];
    for (Index i = 0; i < ps->size(); ++i) v[i] = Vec<2>(0.3 * std::sin(37.0 * i), 0.2 * std::cos(11.0 * i));
  }
  const Real dt = sa->stable_dt();
  sa->advance_substeps(100, dt);
  sb->advance_substeps(100, dt);
  std::vector<Index> reverse(b.size());
  for (Index i = 0; i < b.size(); ++i) reverse[i] = b.size() - 1 - i;
  b.reorder(reverse);
  sa->advance_substeps(100, dt);
  sb->advance_substeps(100, dt);
  const auto xa = a[a.position];
  const auto xb = b[b.position];
  const auto ida = a[a.id];
  const auto idb = b[b.id];
  Real worst = 0, moved = 0;
  for (Index i = 0; i < a.size(); ++i) {
    const Index j = a.size() - 1 - i;
    ASSERT_EQ(ida[i], idb[j]);
    worst = std::max(worst, (xa[i] - xb[j]).norm());
    moved = std::max(moved, (xa[i] - a[sa->reference_position_field()][i]).norm());
  }
  EXPECT_GT(moved, 0.1 * l0);
  EXPECT_LT(worst, 1e-12 * l0);
}

}  // namespace
}  // namespace mpsfsi

namespace mpsfsi {
namespace {

// A solid step far above the stability limit inverts particles: the step reports det F <= 0 and
// names a particle of the solid whose det F is that minimum (the failure message uses it).
TEST(SolidStability, StepAboveTheLimitNamesAnInvertedParticle) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>::Zero(), Vec<2>(0.1, 0.05), l0, 0.1, 5);
  auto solid = test::make_solid<2>(ps, l0, SolidParams{});
  const Real dt = solid->stable_dt();
  const SolidStepStats ok = solid->advance_substeps(10, dt);
  EXPECT_GT(ok.min_jacobian, 0);
  EXPECT_EQ(ok.min_jacobian_particle, -1);
  const SolidStepStats bad = solid->advance_substeps(40, 25 * dt);  // 25 x the limit: blows up
  ASSERT_FALSE(bad.min_jacobian > 0);
  const Range s = ps.range(Kind::Solid);
  EXPECT_GE(bad.min_jacobian_particle, s.begin);
  EXPECT_LT(bad.min_jacobian_particle, s.end);
}

}  // namespace
}  // namespace mpsfsi
