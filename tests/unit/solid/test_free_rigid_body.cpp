// SPDX-License-Identifier: MIT
// Free rigid bodies (solid/rigid_body.hpp, ElasticSolid::make_rigid; issue 19): Newton-Euler motion
// of a body of solid particles. Facts checked: a body in free flight under gravity follows the
// parabola and spins at constant rate exactly (velocity Verlet is exact for constant force and
// torque-free spin in 2D); a couple spins a box up at T / I with I the continuous box's inertia
// M (a^2 + b^2) / 12 (the particles' own inertia counted); the particles stay a rigid copy of the
// reference; in 3D a torque-free asymmetric box keeps its angular momentum to round-off and its
// energy to O(h^2) (the error falls 4x when h halves).
#include "solid_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace mpsfsi {
namespace {

const auto kAll = [](const auto&, std::int32_t) { return true; };
using test::upward_crossings;

// Max over particle pairs (i, 0), (i, i+1) of | |x_i - x_j| - |X_i - X_j| |: 0 for a rigid motion.
template <int Dim>
Real rigidity_error(const ParticleSystem<Dim>& ps, const ElasticSolid<Dim>& solid) {
  const auto x = ps[ps.position];
  const auto X = ps[solid.reference_position_field()];
  const Range s = ps.range(Kind::Solid);
  Real e = 0;
  for (Index i = s.begin + 1; i < s.end; ++i) {
    e = std::max(e, std::abs((x[i] - x[s.begin]).norm() - (X[i] - X[s.begin]).norm()));
    e = std::max(e, std::abs((x[i] - x[i - 1]).norm() - (X[i] - X[i - 1]).norm()));
  }
  return e;
}

TEST(FreeRigidBody, FreeFlightIsTheParabolaAndSpinIsUniform) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.04), l0);  // centre (0.05, 0.02)
  SolidParams params;
  params.gravity_m_s2 = {0.0, -9.81, 0.0};
  auto solid = test::make_solid<2>(ps, l0, params);
  // initial rigid velocity field V + omega x r
  const Vec<2> V(1.5, 2.0), c0(0.05, 0.02);
  const Real omega = 3.0;
  auto v = ps[ps.velocity];
  const auto x0 = ps[ps.position];
  for (Index i = 0; i < ps.size(); ++i) v[i] = V + omega * Vec<2>(-(x0[i] - c0).y(), (x0[i] - c0).x());
  ASSERT_EQ(solid->make_rigid(kAll), ps.count(Kind::Solid));
  EXPECT_EQ(solid->stable_dt(), std::numeric_limits<Real>::infinity());  // no elastic particle left
  const auto& body = solid->rigid_bodies().at(0);
  EXPECT_NEAR((body.state().centre_m - c0).norm(), 0, 1e-15);
  EXPECT_NEAR(body.angular_velocity(), omega, 1e-12);
  const Real dt = 1e-3;
  for (int k = 0; k < 200; ++k) solid->advance(dt);
  const Real t = 0.2;
  const Vec<2> g(0, -9.81);
  const Vec<2> c = c0 + V * t + 0.5 * g * t * t;
  EXPECT_NEAR((solid->rigid_bodies()[0].state().centre_m - c).norm(), 0, 1e-12);
  EXPECT_NEAR((solid->rigid_bodies()[0].state().velocity_m_s - (V + g * t)).norm(), 0, 1e-12);
  EXPECT_NEAR(solid->rigid_bodies()[0].state().orientation, omega * t, 1e-12);
  EXPECT_LT(rigidity_error(ps, *solid), 1e-14);
  // Every particle moves with the rigid field V + omega x r, r = x - c (2D: omega (-r_y, r_x)).
  {
    const auto x = ps[ps.position];
    const auto vv = ps[ps.velocity];
    Real worst = 0;
    for (Index i = 0; i < ps.size(); ++i) {
      const Vec<2> r = x[i] - c;
      worst = std::max(worst, (vv[i] - (V + g * t + omega * Vec<2>(-r.y(), r.x()))).norm());
    }
    EXPECT_LT(worst, 1e-11);
  }
  // The particles' mean is the centre; their momentum is M V (every pair term equal and opposite).
  const SolidTotals<2> tot = solid->totals();
  const Real M = solid->rigid_bodies()[0].mass_properties().mass_kg;
  EXPECT_NEAR((tot.linear_momentum_kg_m_s - M * (V + g * t)).norm(), 0, 1e-12 * M);
}

TEST(FreeRigidBody, ACoupleSpinsABoxUpAtTorqueOverTheContinuousInertia) {
  test::SolidThreads one(1);
  const Real l0 = 0.01, a = 0.1, b = 0.04;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(a, b), l0);
  auto solid = test::make_solid<2>(ps, l0);  // no gravity
  ASSERT_GT(solid->make_rigid(kAll), 0);
  const auto& mp = solid->rigid_bodies()[0].mass_properties();
  const Real M = 1000.0 * a * b;  // rho = 1000 (test_material)
  EXPECT_NEAR(mp.mass_kg, M, 1e-12 * M);
  EXPECT_NEAR(mp.inertia_kg_m2, M * (a * a + b * b) / 12, 1e-12 * M * a * a);  // the continuous box
  // A couple: +f y at the particle nearest (a, b/2), -f y at the one nearest (0, b/2): T = f (a - l0).
  auto fe = ps[solid->external_force_field()];
  const auto x = ps[ps.position];
  Index right = 0, left = 0;
  for (Index i = 0; i < ps.size(); ++i) {
    if ((x[i] - Vec<2>(a, b / 2)).norm() < (x[right] - Vec<2>(a, b / 2)).norm()) right = i;
    if ((x[i] - Vec<2>(0, b / 2)).norm() < (x[left] - Vec<2>(0, b / 2)).norm()) left = i;
  }
  const Real f = 0.01;
  fe[right] = Vec<2>(0, f);
  fe[left] = Vec<2>(0, -f);
  const Real arm = x[right].x() - x[left].x();
  // A short time (the angle stays small: the torque of the held forces barely changes).
  const Real dt = 1e-4;
  for (int k = 0; k < 10; ++k) solid->advance(dt);
  const Real I = M * (a * a + b * b) / 12;
  const Real w = solid->rigid_bodies()[0].angular_velocity();
  EXPECT_NEAR(w, f * arm / I * 1e-3, 1e-6 * f * arm / I * 1e-3);
  EXPECT_NEAR(solid->rigid_bodies()[0].state().velocity_m_s.norm(), 0, 1e-15);  // a pure couple
  EXPECT_LT(rigidity_error(ps, *solid), 1e-14);
}

// 3D: a couple about z on a box (principal axes along x, y, z) spins it at T / I_zz, I_zz the
// continuous box's M (a^2 + b^2) / 12, about z only.
TEST(FreeRigidBody, ACoupleSpinsA3DBoxAboutItsAxis) {
  test::SolidThreads one(1);
  const Real l0 = 0.01, a = 0.06, b = 0.04, h = 0.02;
  ParticleSystem<3> ps;
  test::add_solid_box<3>(ps, Vec<3>::Zero(), Vec<3>(a, b, h), l0);
  auto solid = test::make_solid<3>(ps, l0);
  ASSERT_GT(solid->make_rigid(kAll), 0);
  const Real M = 1000.0 * a * b * h;
  EXPECT_NEAR(solid->rigid_bodies()[0].mass_properties().inertia_kg_m2(2, 2), M * (a * a + b * b) / 12, 1e-12 * M * a * a);
  auto fe = ps[solid->external_force_field()];
  const auto x = ps[ps.position];
  const Vec<3> c(a / 2, b / 2, h / 2);
  Real T = 0;  // +f y on the particles with x > c_x, -f y on the others: a couple about z
  const Real f = 1e-3;
  for (Index i = 0; i < ps.size(); ++i) {
    fe[i] = Vec<3>(0, x[i].x() > c.x() ? f : -f, 0);
    T += (x[i].x() - c.x()) * fe[i].y();
  }
  const Real dt = 1e-4;
  for (int k = 0; k < 10; ++k) solid->advance(dt);
  const Vec<3> w = solid->rigid_bodies()[0].angular_velocity();
  const Real Izz = M * (a * a + b * b) / 12;
  EXPECT_NEAR(w.z(), T / Izz * 1e-3, 1e-5 * T / Izz * 1e-3);
  EXPECT_LT(std::hypot(w.x(), w.y()), 1e-9 * std::abs(w.z()));
  EXPECT_LT(solid->rigid_bodies()[0].state().velocity_m_s.norm(), 1e-15);
}

// Torque-free 3D box with sides 3:2:1, spun about the axis of the largest inertia plus a small
// component about the others: L stays constant, the energy L . omega / 2 to O(h^2).
Real torque_free_energy_error(Real dt, Real& L_drift) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<3> ps;
  test::add_solid_box<3>(ps, Vec<3>(0, 0, 0), Vec<3>(0.06, 0.04, 0.02), l0);
  auto solid = test::make_solid<3>(ps, l0);
  const Vec<3> c0(0.03, 0.02, 0.01), w0(0.3, 0.5, 6.0);
  auto v = ps[ps.velocity];
  const auto x = ps[ps.position];
  for (Index i = 0; i < ps.size(); ++i) v[i] = w0.cross(x[i] - c0);
  solid->make_rigid(kAll);
  const RigidBody<3>& body = solid->rigid_bodies()[0];
  const Vec<3> L0 = body.state().angular_momentum_kg_m2_s;
  const Real E0 = body.kinetic_energy_j();
  const int n = static_cast<int>(std::lround(1.0 / dt));
  Real e = 0;
  L_drift = 0;
  for (int k = 0; k < n; ++k) {
    solid->advance(dt);
    e = std::max(e, std::abs(body.kinetic_energy_j() - E0) / E0);
    L_drift = std::max(L_drift, (body.state().angular_momentum_kg_m2_s - L0).norm() / L0.norm());
  }
  EXPECT_LT(rigidity_error(ps, *solid), 1e-12);
  // The particles' energy (their own spin added, ElasticSolid::totals) is the body's.
  EXPECT_NEAR(solid->totals().kinetic_energy_j, body.kinetic_energy_j(), 1e-9 * E0);
  return e;
}

TEST(FreeRigidBody, TorqueFreeBoxKeepsAngularMomentumAndEnergyToSecondOrder) {
  Real dL1 = 0, dL2 = 0;
  const Real e1 = torque_free_energy_error(2e-3, dL1);
  const Real e2 = torque_free_energy_error(1e-3, dL2);
  EXPECT_LT(dL1, 1e-13);
  EXPECT_LT(dL2, 1e-13);
  EXPECT_LT(e1, 1e-3);  // one second: about one turn per second about z
  const Real order = std::log2(e1 / e2);
  EXPECT_GT(order, 1.8) << "energy errors " << e1 << " and " << e2;
  EXPECT_LT(order, 2.2) << "energy errors " << e1 << " and " << e2;
}

// Held degrees of freedom (body.rigid_locked): with x and the rotation held, a sideways force and a
// couple move nothing; gravity still drops the body, exactly as in free fall.
TEST(FreeRigidBody, HeldDegreesOfFreedomStayPut) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.04), l0);
  SolidParams params;
  params.gravity_m_s2 = {0.0, -9.81, 0.0};
  auto solid = test::make_solid<2>(ps, l0, params);
  auto v = ps[ps.velocity];
  for (Index i = 0; i < ps.size(); ++i) v[i] = Vec<2>(1.0, 0.0);  // a sideways start: held at 0
  ASSERT_GT(solid->make_rigid(kAll, {true, false}, true), 0);
  auto fe = ps[solid->external_force_field()];
  fe[0] = Vec<2>(0.5, 0.2);  // a sideways push off the centre: force and torque
  const Vec<2> c0 = solid->rigid_bodies()[0].state().centre_m;
  for (int k = 0; k < 100; ++k) solid->advance(1e-3);
  const auto& st = solid->rigid_bodies()[0].state();
  const Real M = solid->rigid_bodies()[0].mass_properties().mass_kg;
  const Real t = 0.1, ay = -9.81 + 0.2 / M;
  EXPECT_EQ(st.centre_m.x(), c0.x());
  EXPECT_EQ(st.velocity_m_s.x(), 0.0);
  EXPECT_EQ(st.orientation, 0.0);
  EXPECT_NEAR(st.centre_m.y(), c0.y() + 0.5 * ay * t * t, 1e-12);
  EXPECT_LT(rigidity_error(ps, *solid), 1e-14);
}

// A spring-damper on a body (RigidBody::Spring): started at the anchor with v0 along the axis, it
// oscillates at omega_d = omega_n sqrt(1 - zeta^2), omega_n = sqrt(k/M), zeta = c / (2 sqrt(k M)), its
// amplitude falling as exp(-zeta omega_n t); the spring's energy plus the damper's work keep the
// energy to O(h^2); the solid's step follows the spring (h <= 0.2 / omega_n).
struct OscillatorResult {
  Real period_s = 0, zeta = 0, balance_j = 0, damper_work_j = 0, energy_j = 0, expected_period_s = 0;
};

OscillatorResult spring_oscillator(Real zeta, Real dt) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.1), l0);
  auto solid = test::make_solid<2>(ps, l0);  // no gravity
  auto v = ps[ps.velocity];
  const Real v0 = 0.2;
  for (Index i = 0; i < ps.size(); ++i) v[i] = Vec<2>(v0, 0.0);
  EXPECT_GT(solid->make_rigid(kAll, {false, true}, true), 0);
  const Real M = solid->rigid_bodies()[0].mass_properties().mass_kg;  // 10 kg/m
  const Real wn = 2 * std::numbers::pi * 20.0, k = M * wn * wn, c = 2 * zeta * std::sqrt(k * M);
  typename RigidBody<2>::Spring sp;
  sp.axis = Vec<2>(1, 0);
  sp.stiffness_n_m = k;
  sp.damping_n_s_m = c;
  solid->set_rigid_spring(0, sp);
  EXPECT_NEAR(solid->stable_dt(), 0.2 / wn, 1e-12);
  const SolidTotals<2> t0 = solid->totals();
  const Real x0 = solid->rigid_bodies()[0].state().centre_m.x();
  std::vector<Real> t, x;
  OscillatorResult r;
  r.energy_j = 0.5 * M * v0 * v0;
  const int steps = static_cast<int>(std::lround(0.25 / dt));  // 5 periods
  for (int n = 0; n < steps; ++n) {
    solid->advance(dt);
    t.push_back((n + 1) * dt);
    x.push_back(solid->rigid_bodies()[0].state().centre_m.x() - x0);
    const SolidTotals<2> tt = solid->totals();
    r.balance_j = std::max(r.balance_j, std::abs(tt.mechanical_energy_j() - t0.mechanical_energy_j() - tt.joint_work_j));
  }
  r.damper_work_j = solid->totals().joint_work_j;
  const std::vector<Real> ups = upward_crossings(t, x);  // the damped period
  EXPECT_GE(ups.size(), 3u);
  if (ups.size() < 3) return r;
  r.period_s = (ups.back() - ups.front()) / static_cast<Real>(ups.size() - 1);
  r.expected_period_s = 2 * std::numbers::pi / (wn * std::sqrt(1 - zeta * zeta));
  Real a1 = 0, a2 = 0;  // the amplitude ratio over one period: exp(-zeta wn Td)
  for (std::size_t n = 0; n < x.size(); ++n) {
    if (t[n] < ups[1] && t[n] > ups[0]) a1 = std::max(a1, x[n]);
    if (t[n] < ups[2] && t[n] > ups[1]) a2 = std::max(a2, x[n]);
  }
  r.zeta = std::log(a1 / a2) / (wn * r.period_s);
  return r;
}

TEST(FreeRigidBody, SpringDamperOscillatesAtItsNaturalFrequency) {
  // Undamped at the spring's own step limit (omega h = 0.2): velocity Verlet's period error is
  // -(omega h)^2 / 24 = -0.17 %, its energy error O((omega h)^2).
  const Real wn = 2 * std::numbers::pi * 20.0;
  const OscillatorResult free = spring_oscillator(0.0, 0.2 / wn);
  EXPECT_NEAR(free.period_s / free.expected_period_s - 1, -0.04 / 24, 2e-4);
  EXPECT_LT(free.balance_j, 0.015 * free.energy_j);  // (omega h)^2 / 4 = 1 % at the step ends
  EXPECT_EQ(free.damper_work_j, 0.0);
  // Damped (zeta = 0.05): the damping ratio from the log decrement, the energy less the damper's work.
  Real balance[2] = {0, 0};
  int k = 0;
  for (const Real dt : {0.2 / wn, 0.1 / wn}) {
    const OscillatorResult d = spring_oscillator(0.05, dt);
    EXPECT_NEAR(d.period_s / d.expected_period_s - 1, 0.0, 5e-3) << "dt " << dt;  // the band: 1 %
    EXPECT_NEAR(d.zeta, 0.05, 0.002) << "dt " << dt;
    EXPECT_LT(d.balance_j, 0.015 * d.energy_j) << "dt " << dt;
    balance[k++] = d.balance_j;
    EXPECT_LT(d.damper_work_j, -0.5 * d.energy_j) << "dt " << dt;  // most of it damped in 5 periods
    std::printf("[spring] dt %.3g s: period %+.4f %% of omega_d, zeta %.5f, energy balance %.2e of E0\n", dt,
                100 * (d.period_s / d.expected_period_s - 1), d.zeta, d.balance_j / d.energy_j);
  }
  EXPECT_GT(std::log2(balance[0] / balance[1]), 1.8);  // the energy balance closes to O(h^2)
}

// A tether (RigidBody::Tether): the force -k (L - L0) n at the attachment, its torque (x_p - c) x F,
// none when slack; and a body hanging from a stiff tether at its centre of mass swings as a simple
// pendulum: T = 2 pi sqrt(L / g) (1 + theta0^2 / 16), L the stretched length; the energy balance (the
// tether's energy in the mechanical energy) closes to O(h^2).
TEST(FreeRigidBody, TetherPullsAtItsAttachmentAndOnlyWhenStretched) {
  RigidBody<2>::MassProperties mp;
  mp.mass_kg = 2.0;
  mp.inertia_kg_m2 = 0.5;
  RigidBody<2>::State st;
  RigidBody<2> body(mp, st);  // centre at the origin, C_0 = 0
  RigidBody<2>::Tether t;
  t.point_m = Vec<2>(0.3, 0.1);
  t.anchor_m = Vec<2>(0.3, 1.1);  // 1 m straight above the attachment
  t.stiffness_n_m = 100.0;
  t.length_m = 0.9;  // stretched by 0.1 m: tension 10 N upwards
  body.add_tether(t);
  Vec<2> F = Vec<2>::Zero();
  Real T = 0, E = 0;
  body.tether_loads(F, T, &E);
  EXPECT_NEAR((F - Vec<2>(0, 10.0)).norm(), 0, 1e-12);
  EXPECT_NEAR(T, 0.3 * 10.0, 1e-12);  // r x F = (0.3, 0.1) x (0, 10)
  EXPECT_NEAR(E, 0.5 * 100.0 * 0.01, 1e-12);
  RigidBody<2> slack(mp, st);
  t.length_m = 1.2;  // longer than the distance: slack
  slack.add_tether(t);
  F = Vec<2>::Zero();
  T = 0;
  slack.tether_loads(F, T);
  EXPECT_EQ(F, Vec<2>::Zero());
  EXPECT_EQ(T, 0.0);
}

TEST(FreeRigidBody, BodyOnAStiffTetherSwingsAsASimplePendulum) {
  test::SolidThreads one(1);
  const Real l0 = 0.01, g = 9.81, L0 = 1.0;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.04, 0.04), l0);  // centre (0.02, 0.02)
  SolidParams params;
  params.gravity_m_s2 = {0.0, -g, 0.0};
  auto solid = test::make_solid<2>(ps, l0, params);
  const Real theta0 = 0.1, v0 = theta0 * std::sqrt(g * L0);  // small swing: theta0 = v0 / sqrt(g L)
  auto v = ps[ps.velocity];
  for (Index i = 0; i < ps.size(); ++i) v[i] = Vec<2>(v0, 0.0);
  ASSERT_GT(solid->make_rigid(kAll), 0);
  const Real M = solid->rigid_bodies()[0].mass_properties().mass_kg;
  const Real k = M * 1e4 * g / L0;  // axial omega 100 x the pendulum's: stretch M g / k = 1e-4 L0
  typename RigidBody<2>::Tether t;
  const Vec<2> c0(0.02, 0.02);
  t.point_m = c0;
  t.anchor_m = c0 + Vec<2>(0, L0 + M * g / k);  // hanging at rest at its static stretch
  t.stiffness_n_m = k;
  t.length_m = L0;
  solid->add_rigid_tether(0, t);
  const SolidTotals<2> e0 = solid->totals();
  const Real dt = 2e-3;
  std::vector<Real> ts, xs;
  Real balance = 0;
  for (int n = 0; n < 3000; ++n) {  // 6 s, about 3 periods
    solid->advance(dt);
    ts.push_back((n + 1) * dt);
    xs.push_back(solid->rigid_bodies()[0].state().centre_m.x() - c0.x());
    balance = std::max(balance, std::abs(solid->totals().mechanical_energy_j() - e0.mechanical_energy_j()));
  }
  const std::vector<Real> ups = upward_crossings(ts, xs);
  ASSERT_GE(ups.size(), 2u);
  const Real period = (ups.back() - ups.front()) / static_cast<Real>(ups.size() - 1);
  const Real L = L0 + M * g / k;
  const Real expected = 2 * std::numbers::pi * std::sqrt(L / g) * (1 + theta0 * theta0 / 16);
  std::printf("[tether] pendulum period %.5f s against %.5f s (%+.3f %%), energy balance %.2e of M g L theta0^2 / 2\n",
              period, expected, 100 * (period / expected - 1), balance / (0.5 * M * g * L * theta0 * theta0));
  EXPECT_NEAR(period / expected - 1, 0.0, 2e-3);
  EXPECT_LT(balance, 0.01 * 0.5 * M * g * L * theta0 * theta0);
  EXPECT_NEAR(solid->rigid_bodies()[0].state().orientation, 0.0, 1e-12);  // attached at the centre: no torque
}

// An off-centre damped tether under gravity: the body swings and spins (the tether's torque), the
// damper takes energy, and E(t) - E(0) - W_damper stays at the integrator's O(h^2).
Real tethered_balance(Real dt, Real& damper_work, Real& max_angle) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.06, 0.02), l0);
  SolidParams params;
  params.gravity_m_s2 = {0.0, -9.81, 0.0};
  auto solid = test::make_solid<2>(ps, l0, params);
  auto v = ps[ps.velocity];
  for (Index i = 0; i < ps.size(); ++i) v[i] = Vec<2>(0.5, 0.0);
  solid->make_rigid(kAll);
  typename RigidBody<2>::Tether t;
  t.point_m = Vec<2>(0.055, 0.015);  // near a corner
  t.anchor_m = Vec<2>(0.055, 0.6);
  t.stiffness_n_m = 2000.0;
  t.damping_n_s_m = 2.0;
  solid->add_rigid_tether(0, t);  // length: the distance now (slack until the body falls)
  const SolidTotals<2> e0 = solid->totals();
  Real balance = 0;
  max_angle = 0;
  const int n = static_cast<int>(std::lround(0.5 / dt));
  for (int k = 0; k < n; ++k) {
    solid->advance(dt);
    const SolidTotals<2> e = solid->totals();
    balance = std::max(balance, std::abs(e.mechanical_energy_j() - e0.mechanical_energy_j() - e.joint_work_j));
    max_angle = std::max(max_angle, std::abs(solid->rigid_bodies()[0].state().orientation));
  }
  damper_work = solid->totals().joint_work_j;
  return balance;
}

TEST(FreeRigidBody, OffCentreDampedTetherKeepsTheEnergyBalance) {
  Real w1 = 0, w2 = 0, a1 = 0, a2 = 0;
  const Real b1 = tethered_balance(1e-3, w1, a1), b2 = tethered_balance(5e-4, w2, a2);
  EXPECT_LT(w1, 0.0);                    // the damper took energy
  EXPECT_GT(a1, 0.05);                   // the off-centre pull turned the body
  EXPECT_LT(b1, 0.02 * std::abs(w1));    // the balance closes far below what the damper took
  EXPECT_GT(std::log2(b1 / b2), 1.5) << "balances " << b1 << " and " << b2;
  std::printf("[tether] damped off-centre: damper work %.4g J/m, largest angle %.3f rad, balance %.2e / %.2e J/m\n", w1,
              a1, b1, b2);
}

// Sub-iterations redo a step from the saved integrator state: the rigid body comes back too (its
// centre, angle, angular momentum and its damper's work).
TEST(FreeRigidBody, IntegratorStateRestoresTheBody) {
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.04, 0.04), l0);
  SolidParams params;
  params.gravity_m_s2 = {0.0, -9.81, 0.0};
  auto solid = test::make_solid<2>(ps, l0, params);
  auto v0 = ps[ps.velocity];
  const Vec<2> c0(0.02, 0.02);
  for (Index i = 0; i < ps.size(); ++i) v0[i] = Vec<2>(0.3, 0.0) + 2.0 * Vec<2>(-(ps[ps.position][i] - c0).y(), (ps[ps.position][i] - c0).x());
  solid->make_rigid(kAll);
  typename RigidBody<2>::Tether t;  // off the centre, damped: a torque and damper work
  t.point_m = Vec<2>(0.035, 0.035);
  t.anchor_m = Vec<2>(0.035, 0.5);
  t.stiffness_n_m = 200.0;
  t.damping_n_s_m = 0.5;
  t.length_m = 0.4;
  solid->add_rigid_tether(0, t);
  const auto saved = solid->integrator_state();
  const auto x_saved = std::vector<Vec<2>>(ps[ps.position].begin(), ps[ps.position].end());
  const auto v_saved = std::vector<Vec<2>>(ps[ps.velocity].begin(), ps[ps.velocity].end());
  solid->advance(1e-3);
  const Vec<2> c1 = solid->rigid_bodies()[0].state().centre_m;
  const auto s1 = solid->rigid_bodies()[0].state();
  std::copy(x_saved.begin(), x_saved.end(), ps[ps.position].begin());
  std::copy(v_saved.begin(), v_saved.end(), ps[ps.velocity].begin());
  solid->restore_integrator_state(saved);
  solid->advance(1e-3);
  EXPECT_EQ(solid->rigid_bodies()[0].state().centre_m, c1);  // bit for bit
  EXPECT_EQ(solid->rigid_bodies()[0].state().orientation, s1.orientation);
  EXPECT_EQ(solid->rigid_bodies()[0].state().angular_momentum_kg_m2_s, s1.angular_momentum_kg_m2_s);
  EXPECT_EQ(solid->rigid_bodies()[0].state().damper_work_j, s1.damper_work_j);
  EXPECT_NE(s1.damper_work_j, 0.0);
  EXPECT_NE(s1.orientation, 0.0);
}

}  // namespace
}  // namespace mpsfsi
