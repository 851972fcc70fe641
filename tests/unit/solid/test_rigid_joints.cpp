// SPDX-License-Identifier: MIT
// Joints of a free rigid body to the ground (solid/rigid_body.hpp RigidBody::Joint; issue 19), in
// reduced coordinates. Facts checked against closed forms that are not this code:
//  - a box on a hinge swings as a compound pendulum: period 2 pi sqrt(I_P / (M g d)) (1 + theta0^2/16),
//    I_P = M (a^2 + b^2)/12 + M d^2 (2D, and 3D about a horizontal axis); every particle keeps its
//    distance to the pivot (the joint's drift) to round-off, the 3D body turns about the axis only;
//  - on a hinge with a rotational spring and no gravity it oscillates at sqrt(k / I_P);
//  - on a slider along a slanted axis it falls along the axis at g . a, without turning or leaving it.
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

/// Max over the solid particles of | |x_i - P| - |X_i - P| |: 0 while the body turns about P.
template <int Dim>
Real pivot_drift(const ParticleSystem<Dim>& ps, const ElasticSolid<Dim>& solid, const Vec<Dim>& P) {
  const auto x = ps[ps.position];
  const auto X = ps[solid.reference_position_field()];
  Real e = 0;
  for (Index i = ps.range(Kind::Solid).begin; i < ps.range(Kind::Solid).end; ++i)
    e = std::max(e, std::abs((x[i] - P).norm() - (X[i] - P).norm()));
  return e;
}

/// A box [0, a] x [0, b] (3D: x [0, c] in z) hanging from a hinge at the middle of its top edge,
/// pushed into a swing of amplitude theta0; returns the measured period over the reference's.
template <int Dim>
Real compound_pendulum(Real theta0) {
  test::SolidThreads one(1);
  const Real l0 = 0.01, a = 0.04, b = 0.10, g = 9.81;
  ParticleSystem<Dim> ps;
  Vec<Dim> hi = Vec<Dim>::Constant(0.03);
  hi[0] = a;
  hi[1] = b;
  test::add_solid_box<Dim>(ps, Vec<Dim>::Zero(), hi, l0);
  SolidParams sp;
  sp.gravity_m_s2 = {0.0, -g, 0.0};
  auto solid = test::make_solid<Dim>(ps, l0, sp);
  // the pivot: the middle of the top edge; the block's centre d = b/2 below it
  Vec<Dim> P = Vec<Dim>::Zero();
  P[0] = a / 2;
  P[1] = b;
  if constexpr (Dim == 3) P[2] = 0.015;
  const Real d = b / 2;
  const Real M = ps.count(Kind::Solid) * 1000.0 * std::pow(l0, Dim);  // test_material(): 1000 kg/m^3
  const Real I_P = M * (a * a + b * b) / 12 + M * d * d;
  const Real w0 = theta0 * std::sqrt(M * g * d / I_P);  // the swing's amplitude theta0 (small-angle energy)
  // The exact amplitude for w0: 1 - cos(theta_max) = I_P w0^2 / (2 M g d).
  const Real theta_max = std::acos(1 - I_P * w0 * w0 / (2 * M * g * d));
  {  // the initial swing: every particle at w0 about the pivot (omega along z)
    auto v = ps[ps.velocity];
    const auto x = ps[ps.position];
    for (Index i = 0; i < ps.size(); ++i) {
      const Vec<Dim> r = x[i] - P;
      v[i] = Vec<Dim>::Zero();
      v[i][0] = -w0 * r[1];
      v[i][1] = w0 * r[0];
    }
  }
  solid->make_rigid(kAll);
  EXPECT_NEAR(solid->rigid_bodies()[0].mass_properties().mass_kg / M, 1, 1e-14);
  typename RigidBody<Dim>::Joint j;
  j.type = RigidBody<Dim>::Joint::Type::Hinge;
  j.point_m = P;
  j.axis = Vec<3>(0, 0, 1);
  solid->set_rigid_joint(0, j);
  EXPECT_NEAR(solid->rigid_bodies()[0].hinge_rate(), w0, 1e-12 * w0);
  const SolidTotals<Dim> e0 = solid->totals();
  const Real T_ref = 2 * std::numbers::pi * std::sqrt(I_P / (M * g * d)) * (1 + theta_max * theta_max / 16);
  const Real h = T_ref / 2000;
  std::vector<Real> t, phi;
  Real drift = 0, off_axis = 0;
  for (int s = 0; s < 6000; ++s) {
    solid->advance_substeps(1, h);
    t.push_back((s + 1) * h);
    phi.push_back(-solid->rigid_bodies()[0].state().joint_angle_rad);  // starts rising through 0 below
    drift = std::max(drift, pivot_drift(ps, *solid, P));
    if constexpr (Dim == 3) {
      const Vec<3> w = solid->rigid_bodies()[0].angular_velocity();
      off_axis = std::max(off_axis, Vec<3>(w.x(), w.y(), 0).norm());
    }
  }
  EXPECT_LT(drift, 1e-14) << "the particles' distance to the pivot changed";
  EXPECT_LT(off_axis, 1e-12);
  const SolidTotals<Dim> e1 = solid->totals();
  const Real swing = M * g * d * (1 - std::cos(theta_max));
  EXPECT_NEAR(e1.mechanical_energy_j(), e0.mechanical_energy_j(), 1e-4 * swing);
  const auto ups = upward_crossings(t, phi);
  EXPECT_GE(ups.size(), 2u);
  const Real T = (ups.back() - ups.front()) / static_cast<Real>(ups.size() - 1);
  std::printf("[hinge %dD] period %+.2e of the compound pendulum's, pivot drift %.1e m, off-axis rate %.1e rad/s, "
              "energy %.1e of the swing's\n", Dim, T / T_ref - 1, drift, off_axis,
              std::abs(e1.mechanical_energy_j() - e0.mechanical_energy_j()) / swing);
  return T / T_ref;
}

TEST(RigidJoints, HingedBoxSwingsAsACompoundPendulum2D) {
  EXPECT_NEAR(compound_pendulum<2>(0.1), 1, 2e-4);
}

TEST(RigidJoints, HingedBoxSwingsAsACompoundPendulum3D) {
  EXPECT_NEAR(compound_pendulum<3>(0.1), 1, 2e-4);
}

TEST(RigidJoints, HingeSpringOscillatesAtSqrtKOverIp) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.1, 0.02), l0);
  auto solid = test::make_solid<2>(ps, l0);
  auto v = ps[ps.velocity];
  const auto x = ps[ps.position];
  const Vec<2> P(0, 0.01);  // the box's left end
  for (Index i = 0; i < ps.size(); ++i) v[i] = 0.5 * Vec<2>(-(x[i] - P).y(), (x[i] - P).x());  // 0.5 rad/s about P
  solid->make_rigid(kAll);
  const Real M = solid->rigid_bodies()[0].mass_properties().mass_kg;
  const Real I_P = M * (0.1 * 0.1 + 0.02 * 0.02) / 12 + M * 0.05 * 0.05;
  typename RigidBody<2>::Joint j;
  j.type = RigidBody<2>::Joint::Type::Hinge;
  j.point_m = P;
  j.stiffness_n_m_rad = 50.0;
  solid->set_rigid_joint(0, j);
  const Real T_ref = 2 * std::numbers::pi * std::sqrt(I_P / j.stiffness_n_m_rad);
  const Real h = solid->stable_dt();
  EXPECT_LE(h, 0.2 / std::sqrt(j.stiffness_n_m_rad / I_P) * (1 + 1e-12));  // the spring's step limit
  std::vector<Real> t, phi;
  for (int s = 0; s < static_cast<int>(3 * T_ref / h); ++s) {
    solid->advance_substeps(1, h);
    t.push_back((s + 1) * h);
    phi.push_back(solid->rigid_bodies()[0].state().joint_angle_rad);
  }
  const auto ups = upward_crossings(t, phi);
  ASSERT_GE(ups.size(), 2u);
  const Real T = (ups.back() - ups.front()) / static_cast<Real>(ups.size() - 1);
  EXPECT_NEAR(T / T_ref, 1, 0.003);  // velocity Verlet at omega h = 0.2: (omega h)^2 / 24 = 0.17 %
}

TEST(RigidJoints, SliderFallsAlongItsAxis) {
  test::SolidThreads one(1);
  const Real l0 = 0.01, g = 9.81;
  ParticleSystem<2> ps;
  test::add_solid_box<2>(ps, Vec<2>(0, 0), Vec<2>(0.04, 0.02), l0);
  SolidParams sp;
  sp.gravity_m_s2 = {0.0, -g, 0.0};
  auto solid = test::make_solid<2>(ps, l0, sp);
  auto v = ps[ps.velocity];
  for (Index i = 0; i < ps.size(); ++i) v[i] = Vec<2>(0.3, 0.1);  // projected onto the axis
  solid->make_rigid(kAll);
  const Vec<2> c0 = solid->rigid_bodies()[0].state().centre_m;
  typename RigidBody<2>::Joint j;
  j.type = RigidBody<2>::Joint::Type::Slider;
  j.axis = Vec<3>(1, 1, 0);
  solid->set_rigid_joint(0, j);
  const Vec<2> a = Vec<2>(1, 1).normalized();
  const Real v0 = Vec<2>(0.3, 0.1).dot(a);
  const Real h = 1e-3;
  for (int s = 0; s < 300; ++s) solid->advance_substeps(1, h);
  const Real T = 0.3;
  const Vec<2> dc = solid->rigid_bodies()[0].state().centre_m - c0;
  const Real along = v0 * T + 0.5 * (-g * a.y()) * T * T;
  EXPECT_NEAR(dc.dot(a), along, 1e-12);
  EXPECT_NEAR(dc.dot(Vec<2>(-a.y(), a.x())), 0, 1e-14);
  EXPECT_EQ(solid->rigid_bodies()[0].state().orientation, 0);
}

}  // namespace
}  // namespace mpsfsi
