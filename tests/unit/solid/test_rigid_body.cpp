// SPDX-License-Identifier: MIT
// A solid whose every particle is moved kinematically is a rigid body with prescribed motion (the
// rigid wedge of examples/wedge/rigid.toml): no elastic wave limits its step, no internal force is
// computed, it translates exactly with the imposed velocity and stays undeformed (F = I).
#include "solid_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace mpsfsi {
namespace {

TEST(RigidBody, FullyPrescribedSolidMovesExactlyAndHasNoStepLimit) {
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.04), l0);
  auto solid = test::make_solid<2>(ps, l0);
  const Real dt_elastic = solid->stable_dt();
  EXPECT_TRUE(std::isfinite(dt_elastic));
  const Vec<2> V(0.0, -30.0);
  const Index n = solid->prescribe_velocity([](const Vec<2>&, std::int32_t) { return true; }, [V](Real) { return V; });
  EXPECT_EQ(n, ps.count(Kind::Solid));
  EXPECT_EQ(solid->stable_dt(), std::numeric_limits<Real>::infinity());
  const Real dt = 1e-4;  // 100x the elastic limit of this aluminium-like block would be unstable if elastic
  const SolidStepStats st = solid->advance(dt);
  EXPECT_EQ(st.substeps, 1);
  const auto x = ps[ps.position];
  const auto X = ps[solid->reference_position_field()];
  const Range s = ps.range(Kind::Solid);
  for (Index i = s.begin; i < s.end; ++i) EXPECT_NEAR((x[i] - X[i] - V * dt).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(st.min_jacobian, 1.0);
  for (const auto& F : solid->deformation_gradients()) EXPECT_EQ(F, Mat<2>::Identity());
}

// A partly prescribed body (the elastic wedge: keel and chines driven) stays elastic: its step
// limit is the elastic one.
TEST(RigidBody, PartlyPrescribedSolidKeepsTheElasticStepLimit) {
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.04), l0);
  auto solid = test::make_solid<2>(ps, l0);
  const Real dt_elastic = solid->stable_dt();
  solid->prescribe_velocity([](const Vec<2>& X, std::int32_t) { return X.x() < 0.02; },
                            [](Real) { return Vec<2>(0.0, 0.0); });  // at rest: |v|max unchanged
  EXPECT_DOUBLE_EQ(solid->stable_dt(), dt_elastic);
}

// The work of a velocity constraint (SolidTotals::constraint_work_j, the energy that prescribed
// motion puts in, which the energy check of the run budgets for): a rigid body held at V against an
// external force f per particle and gravity does W = -N (f + m g) . V t exactly.
TEST(RigidBody, ConstraintWorkOfAPrescribedBodyIsMinusForceTimesVelocity) {
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.04), l0);
  SolidParams params;
  params.gravity_m_s2 = {0.0, -9.81, 0.0};
  auto solid = test::make_solid<2>(ps, l0, params);
  const Vec<2> V(0.5, -30.0), f(2.0, 7.0);
  solid->prescribe_velocity([](const Vec<2>&, std::int32_t) { return true; }, [V](Real) { return V; });
  auto fe = ps[solid->external_force_field()];
  const Range s = ps.range(Kind::Solid);
  for (Index i = s.begin; i < s.end; ++i) fe[i] = f;
  const Real dt = 1e-4;
  const Real e0_gravity = solid->totals().gravity_energy_j;
  for (int k = 0; k < 10; ++k) (void)solid->advance(dt);
  const Real m = 1000.0 * l0 * l0;
  const Vec<2> g(0.0, -9.81);
  const Real expected = -static_cast<Real>(s.size()) * (f + m * g).dot(V) * 10 * dt;
  EXPECT_NEAR(solid->totals().constraint_work_j, expected, 1e-10 * std::abs(expected));  // m |V|^2 terms cancel
  EXPECT_EQ(solid->totals().load_work_j, 0.0);
  // The external force does work on the moving body too, W_ext = N f . V t, and the energy balance
  // E(t) - E(0) = W_ext + W_constraint closes (E: here only the gravity potential changes). Before
  // W_ext counted the free particles only, a driven wedge showed the fluid's work on its keel as a
  // balance error.
  const Real w_ext = static_cast<Real>(s.size()) * f.dot(V) * 10 * dt;
  const auto t = solid->totals();
  EXPECT_NEAR(t.external_work_j, w_ext, 1e-10 * std::abs(w_ext));
  const Real de = t.gravity_energy_j - e0_gravity;
  EXPECT_NEAR(de, t.external_work_j + t.constraint_work_j, 1e-9 * std::abs(expected));
}

// An elastic bar whose left end is pulled at constant speed: everything the bar gains (kinetic +
// strain + hourglass energy) came through the constraint, E(t) - E(0) = W_constraint, to the
// integrator's error.
TEST(RigidBody, ConstraintWorkEqualsTheEnergyAnElasticBarGains) {
  const Real l0 = 0.005;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.02), l0);
  auto solid = test::make_solid<2>(ps, l0);
  const auto e0 = solid->totals();
  solid->prescribe_velocity([](const Vec<2>& X, std::int32_t) { return X.x() < 0.01; },
                            [](Real) { return Vec<2>(-0.2, 0.0); });
  const Real ke_prescribed = solid->totals().kinetic_energy_j - e0.kinetic_energy_j;  // set at once, not work
  for (int k = 0; k < 400; ++k) (void)solid->advance(solid->stable_dt());
  const auto e = solid->totals();
  const Real gained = e.mechanical_energy_j() - e0.mechanical_energy_j() - ke_prescribed;
  EXPECT_GT(e.constraint_work_j, 0);
  EXPECT_GT(e.strain_energy_j, 0.1 * e.constraint_work_j) << "the pull has stretched the bar";
  std::printf("[constraint work] W %.6e J/m, gained %.6e J/m, strain %.3e J/m\n", e.constraint_work_j, gained, e.strain_energy_j);
  EXPECT_NEAR(gained, e.constraint_work_j, 0.005 * e.constraint_work_j);  // measured 3e-4
}

}  // namespace
}  // namespace mpsfsi
