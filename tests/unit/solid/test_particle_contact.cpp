// SPDX-License-Identifier: MIT
// Contact between bodies (solid/contact_law.hpp, solid/particle_contact.hpp; issue 19). Facts
// checked against references that are not this code:
//  - a sphere (one particle, diameter l0) hitting a flat wall lasts Hertz's contact time
//    2.868 (m^2 / (R E*^2 V))^{1/5} and peaks at Hertz's force (4/3) E* sqrt(R) delta_max^{3/2},
//    delta_max = (15 m V^2 / (16 E* sqrt R))^{2/5} (Johnson 1985, Contact Mechanics §11.4), wherever
//    it lands between the wall's particles;
//  - it bounces with the set restitution at two impact speeds (Tsuji's damping: e independent of V),
//    and so does a flat box landing on its face (the damping shares the body's mass among its
//    contacts);
//  - a box on a slope flatter than atan(mu) stays; on a steeper one it slides with
//    g (sin(theta) - mu cos(theta)) (Coulomb);
//  - two rigid bodies in an oblique impact keep linear and angular momentum to round-off (every pair
//    force acts on both particles, equal and opposite); without damping and friction the energy too;
//  - the restitution-damping map solves its own ODE (alpha(e) -> e), e = 1 without damping.
#include "solid_scenes.hpp"

#include "core/geometry.hpp"
#include "solid/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace mpsfsi {
namespace {

constexpr Real kSteelE = 210e9, kSteelNu = 0.3, kSteelRho = 7850;

SolidMaterial steel() { return {StVenantKirchhoff{kSteelE, kSteelNu}, kSteelRho}; }
ContactMaterial steel_contact() { return {kSteelE, kSteelNu}; }

/// A flat wall: one layer of wall particles with the top at y = 0 (centres at -l0/2) over x (and z)
/// in [-half, half], two dummy layers below (the wall's normals point up, +y). Body 1.
template <int Dim>
void add_floor(ParticleSystem<Dim>& ps, Real l0, Real half) {
  Vec<Dim> lo = Vec<Dim>::Constant(-half), hi = Vec<Dim>::Constant(half);
  lo[1] = -l0;
  hi[1] = 0;
  ps.add_particles(Kind::Wall, fill_box<Dim>(lo, hi, l0), 1);
  lo[1] = -3 * l0;
  hi[1] = -l0;
  ps.add_particles(Kind::Dummy, fill_box<Dim>(lo, hi, l0), 1);
}

/// Moves the solid particles of `body` by d (before the solid is made: the reference follows).
template <int Dim>
void shift_body(ParticleSystem<Dim>& ps, std::int32_t body, const Vec<Dim>& d) {
  auto x = ps[ps.position];
  const auto b = ps[ps.body];
  for (Index i = ps.range(Kind::Solid).begin; i < ps.range(Kind::Solid).end; ++i)
    if (b[i] == body) x[i] += d;
}

struct Impact {
  Real contact_time_s = 0;
  Real peak_force_n = 0;
  Real exit_speed_m_s = 0;
};

/// Drives a solid whose only moving body is rigid body 0 until it leaves the wall, sub-step h;
/// the force on the body is the sum of its particles' contact forces.
template <int Dim>
Impact run_impact(ElasticSolid<Dim>& solid, Real h, int max_steps) {
  Impact r;
  bool touched = false;
  Real t_first = 0, t_last = 0, t = 0;
  for (int s = 0; s < max_steps; ++s) {
    solid.advance_substeps(1, h);
    t += h;
    Vec<Dim> F = Vec<Dim>::Zero();
    for (const auto& f : solid.contact_forces()) F += f;
    if (F.norm() > 0) {
      if (!touched) t_first = t;
      touched = true;
      t_last = t;
      r.peak_force_n = std::max(r.peak_force_n, F.norm());
    } else if (touched) {
      break;
    }
  }
  // first and last force evaluations inside the contact: the contact lasts about their span + h
  r.contact_time_s = t_last - t_first + h;
  r.exit_speed_m_s = solid.rigid_bodies()[0].state().velocity_m_s[1];
  return r;
}

/// One steel particle (a sphere of diameter l0) moving down at V onto a steel floor, landing at
/// lateral offset `dx` (in l0) from a wall particle.
template <int Dim>
Impact sphere_on_floor(Real V, Real restitution, Real dx_l0, Real steps_per_contact = 400) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  ParticleSystem<Dim> ps;
  add_floor<Dim>(ps, l0, 4 * l0);
  // The sphere: the tip of a rigid plus-shaped body (a solid needs neighbours in every direction),
  // its other particles a spacing higher, the centre of mass above the tip: the impact is the
  // tip's alone, with the body's mass M.
  Vec<Dim> tip = Vec<Dim>::Zero();
  tip[0] = dx_l0 * l0;
  tip[1] = 0.5 * l0 + 0.05 * l0;  // the tip's surface 0.05 l0 above the wall's
  std::vector<Vec<Dim>> pts{tip};
  for (int d = 0; d < Dim; ++d)
    for (Real sgn : {-1.0, 1.0}) {
      Vec<Dim> q = tip;
      q[1] += l0;
      if (d != 1) q[d] += sgn * l0;  // the arms
      else if (sgn > 0) q[1] += l0;  // the top (sgn < 0: the centre)
      pts.push_back(q);
    }
  ps.add_particles(Kind::Solid, pts, 0);
  ps.sort_by_kind();
  auto solid = test::make_solid<Dim>(ps, l0, {}, steel(), 2);
  auto v = ps[ps.velocity];
  for (Index i = ps.range(Kind::Solid).begin; i < ps.range(Kind::Solid).end; ++i) v[i][1] = -V;
  solid->make_rigid([](const Vec<Dim>&, std::int32_t b) { return b == 0; });
  ContactParams cp;
  cp.restitution = restitution;
  solid->enable_contact(cp, {steel_contact(), steel_contact()}, {true, true});
  const Real m = kSteelRho * std::pow(l0, Dim) * (2 * Dim + 1);  // the body's mass
  const Real Estar = kSteelE / (2 * (1 - kSteelNu * kSteelNu)), R = 0.5 * l0;
  const Real span = Dim == 2 ? 1 / l0 : 1;  // 2D: per metre of span, mass and force alike
  const Real tc = 2.868 * std::pow(m * m / (R * Estar * Estar * V * span * span), 0.2);
  const Real h = tc / steps_per_contact;
  Impact r = run_impact(*solid, h, static_cast<int>(0.05 * l0 / V / h) + 4 * static_cast<int>(steps_per_contact));
  return r;
}

template <int Dim>
void check_hertz_sphere(Real dx_l0) {
  const Real l0 = 0.01, V = 0.5;
  const Real m = kSteelRho * std::pow(l0, Dim) * (2 * Dim + 1);  // the plus-shaped body's mass
  const Real span = Dim == 2 ? 1 / l0 : 1;
  const Real Estar = kSteelE / (2 * (1 - kSteelNu * kSteelNu)), R = 0.5 * l0;
  const Real Em = Estar * span;  // 2D: per metre of span
  const Real tc = 2.868 * std::pow(m * m / (R * Em * Em * V), 0.2);
  const Real dmax = std::pow(15 * m * V * V / (16 * Em * std::sqrt(R)), 0.4);
  const Real Fmax = 4.0 / 3.0 * Em * std::sqrt(R) * std::pow(dmax, 1.5);
  const Impact r = sphere_on_floor<Dim>(V, 1.0, dx_l0);
  EXPECT_NEAR(r.contact_time_s / tc, 1, 0.01) << "dx " << dx_l0 << " l0: t_c " << r.contact_time_s << " s, Hertz " << tc << " s";
  EXPECT_NEAR(r.peak_force_n / Fmax, 1, 0.01) << "F_max " << r.peak_force_n << " N, Hertz " << Fmax << " N";
  EXPECT_NEAR(r.exit_speed_m_s / V, 1, 1e-3);  // elastic
}

TEST(ParticleContact, SphereOnWallLastsHertzContactTime3D) {
  check_hertz_sphere<3>(0.0);
  check_hertz_sphere<3>(0.37);  // between two wall particles: the wall is flat, not bumpy
}

TEST(ParticleContact, SphereOnWallLastsHertzContactTime2D) {
  check_hertz_sphere<2>(0.0);
  check_hertz_sphere<2>(0.5);
}

TEST(ParticleContact, SphereBouncesWithTheSetRestitutionAtAnySpeed) {
  for (Real e : {0.3, 0.7}) {
    for (Real V : {0.2, 2.0}) {
      const Impact r = sphere_on_floor<3>(V, e, 0.2);
      EXPECT_NEAR(r.exit_speed_m_s / V, e, 0.01 * e) << "e = " << e << ", V = " << V << " m/s";
    }
  }
}

TEST(ParticleContact, RestitutionDampingSolvesItsOde) {
  EXPECT_NEAR(restitution_of_damping(0.0), 1.0, 1e-6);
  EXPECT_EQ(restitution_damping(1.0), 0.0);
  Real last = 0;
  for (Real e : {0.9, 0.7, 0.5, 0.3, 0.1}) {
    const Real a = restitution_damping(e);
    EXPECT_NEAR(restitution_of_damping(a), e, 1e-6);
    EXPECT_GT(a, last);  // less restitution, more damping
    last = a;
  }
}

/// A rigid 2D box of 6 x 3 particles resting its face on the floor's lattice, dropped at V.
TEST(ParticleContact, FlatBoxBouncesWithTheSetRestitution) {
  test::SolidThreads one(1);
  const Real l0 = 0.01, V = 0.5;
  for (Real e : {0.5, 0.9}) {
    ParticleSystem<2> ps;
    add_floor<2>(ps, l0, 6 * l0);
    test::add_solid_box<2>(ps, Vec<2>(-3 * l0, 0), Vec<2>(3 * l0, 3 * l0), l0);
    shift_body<2>(ps, 0, Vec<2>(0, 0.02 * l0));  // a gap of 0.02 l0 above the wall
    auto solid = test::make_solid<2>(ps, l0, {}, steel(), 2);
    auto v = ps[ps.velocity];
    for (Index i = ps.range(Kind::Solid).begin; i < ps.range(Kind::Solid).end; ++i) v[i] = Vec<2>(0, -V);
    solid->make_rigid([](const Vec<2>&, std::int32_t b) { return b == 0; });
    ContactParams cp;
    cp.restitution = e;
    solid->enable_contact(cp, {steel_contact(), steel_contact()}, {true, true});
    const Real h = solid->stable_dt(V) / 10;  // 400 steps per contact of one particle
    const Impact r = run_impact(*solid, h, 200000);
    EXPECT_NEAR(r.exit_speed_m_s / V, e, 0.01 * e) << "e = " << e;
    EXPECT_NEAR(solid->rigid_bodies()[0].state().orientation, 0, 1e-10);  // a flat landing stays flat (round-off)
  }
}

/// A rigid 2D box of 8 x 4 particles at rest on the floor, gravity tilted by theta (the slope).
Real slide_acceleration(Real theta, Real mu, Real& rest_drift_m) {
  test::SolidThreads one(1);
  const Real l0 = 0.01, g = 9.81;
  ParticleSystem<2> ps;
  add_floor<2>(ps, l0, 40 * l0);
  test::add_solid_box<2>(ps, Vec<2>(-4 * l0, 0), Vec<2>(4 * l0, 4 * l0), l0);
  SolidParams sp;
  sp.gravity_m_s2 = {g * std::sin(theta), -g * std::cos(theta), 0};
  auto solid = test::make_solid<2>(ps, l0, sp, steel(), 2);
  solid->make_rigid([](const Vec<2>&, std::int32_t b) { return b == 0; });
  ContactParams cp;
  cp.restitution = 0.5;
  cp.friction_coefficient = mu;
  solid->enable_contact(cp, {steel_contact(), steel_contact()}, {true, true});
  const Real h = solid->stable_dt(0.0);
  // settle 0.02 s, then measure the displacement along the slope over 0.05 s
  const int settle = static_cast<int>(0.02 / h), run = static_cast<int>(0.05 / h);
  for (int s = 0; s < settle; ++s) solid->advance_substeps(1, h);
  const Real x0 = solid->rigid_bodies()[0].state().centre_m.x(), v0 = solid->rigid_bodies()[0].state().velocity_m_s.x();
  for (int s = 0; s < run; ++s) solid->advance_substeps(1, h);
  const Real T = run * h;
  const Real x1 = solid->rigid_bodies()[0].state().centre_m.x();
  rest_drift_m = std::abs(x1 - x0);
  return 2 * (x1 - x0 - v0 * T) / (T * T);
}

TEST(ParticleContact, BoxOnASlopeSticksBelowAtanMuAndSlidesAbove) {
  const Real mu = 0.4, g = 9.81, l0 = 0.01;
  Real drift = 0;
  slide_acceleration(15 * std::numbers::pi / 180, mu, drift);  // tan 15 deg = 0.27 < mu
  EXPECT_LT(drift, 1e-4 * l0) << "the box crept " << drift << " m in 0.05 s";
  const Real theta = 35 * std::numbers::pi / 180;  // tan 35 deg = 0.70 > mu
  const Real a = slide_acceleration(theta, mu, drift);
  const Real coulomb = g * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(a / coulomb, 1, 0.01) << "a = " << a << " m/s^2, Coulomb " << coulomb << " m/s^2";
}

/// Two rigid 3D boxes, one moving into the other off-centre (an oblique impact with friction).
TEST(ParticleContact, ObliqueImpactOfTwoBodiesKeepsMomentum) {
  test::SolidThreads one(1);
  const Real l0 = 0.01;
  for (bool lossless : {false, true}) {
    ParticleSystem<3> ps;
    test::add_solid_box<3>(ps, Vec<3>(0, 0, 0), Vec<3>(4 * l0, 4 * l0, 4 * l0), l0, 0, 1, 0);
    test::add_solid_box<3>(ps, Vec<3>(4 * l0, 2 * l0, 1 * l0), Vec<3>(7 * l0, 7 * l0, 4 * l0), l0, 0, 1, 1);
    shift_body<3>(ps, 1, Vec<3>(0.1 * l0, -0.3 * l0, 0.2 * l0));  // a gap of 0.1 l0, off the lattice of body 0
    auto solid = test::make_solid<3>(ps, l0, {}, steel(), 2);
    auto v = ps[ps.velocity];
    const auto body = ps[ps.body];
    for (Index i = ps.range(Kind::Solid).begin; i < ps.range(Kind::Solid).end; ++i)
      v[i] = body[i] == 0 ? Vec<3>(1.0, 0.2, 0.1) : Vec<3>(-0.3, 0, 0);
    solid->make_rigid([](const Vec<3>&, std::int32_t b) { return b == 0; });
    solid->make_rigid([](const Vec<3>&, std::int32_t b) { return b == 1; });
    ContactParams cp;
    cp.restitution = lossless ? 1.0 : 0.6;
    cp.friction_coefficient = lossless ? 0.0 : 0.3;
    solid->enable_contact(cp, {steel_contact(), steel_contact()}, {true, true});
    const SolidTotals<3> before = solid->totals();
    const Real h = solid->stable_dt(1.3) / 4;
    Index touched = 0;
    for (int s = 0; s < static_cast<int>(0.3 * l0 / h); ++s) {
      solid->advance_substeps(1, h);
      touched = std::max(touched, solid->contact_totals().touching_pairs);
    }
    const SolidTotals<3> after = solid->totals();
    ASSERT_GT(touched, 0);
    const Real p = before.linear_momentum_kg_m_s.norm();
    EXPECT_LT((after.linear_momentum_kg_m_s - before.linear_momentum_kg_m_s).norm(), 1e-13 * p);
    EXPECT_LT((after.angular_momentum_kg_m2_s - before.angular_momentum_kg_m2_s).norm(), 1e-12 * p * 0.07);  // round-off (0.07 m: the bodies' span)
    const Real E0 = before.mechanical_energy_j(), E1 = after.mechanical_energy_j();
    const Real dissipated = -(after.contact_work_j + after.contact_energy_j - before.contact_energy_j);
    EXPECT_NEAR(E1 - E0, -dissipated, 1e-3 * E0);  // the balance closes (trapezoidal work)
    if (lossless) {
      EXPECT_NEAR(E1 / E0, 1, 1e-3);
    } else {
      EXPECT_GT(dissipated, 0.01 * E0);
    }
    // the bodies have separated again, and moved apart along x
    EXPECT_EQ(solid->contact_totals().touching_pairs, 0);
    EXPECT_GT(solid->rigid_bodies()[1].state().velocity_m_s.x(), solid->rigid_bodies()[0].state().velocity_m_s.x());
  }
}

}  // namespace
}  // namespace mpsfsi
