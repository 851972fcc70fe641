// SPDX-License-Identifier: MIT
// Internal and hourglass forces: the sign (a stretched bar pulls its ends back), the forces are the
// exact negative gradient of the discrete energy (strain + hourglass; central differences), and they
// exert no net force or torque (linear and angular momentum, method.md §4.1).
#include "solid_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mpsfsi {
namespace {

using test::add_solid_box;
using test::make_solid;

// Internal (+ hourglass) force on every particle, read from the velocity after one tiny sub-step
// from rest.
template <int Dim>
std::vector<Vec<Dim>> forces(ParticleSystem<Dim>& ps, ElasticSolid<Dim>& solid) {
  // From rest, one sub-step gives v = dt/2 (a^n + a^{n+1}) with a^{n+1} - a^n = O(dt^2): f = m v / dt.
  const Range s = ps.range(Kind::Solid);
  auto x = ps[ps.position];
  auto v = ps[ps.velocity];
  std::vector<Vec<Dim>> x0(x.begin() + s.begin, x.begin() + s.end);
  for (Index i = s.begin; i < s.end; ++i) v[i].setZero();
  const Real dt = 1e-12;
  solid.advance_substeps(1, dt);
  std::vector<Vec<Dim>> f(s.size());
  for (Index k = 0; k < s.size(); ++k) {
    f[k] = solid.particle_mass(s.begin + k) * v[s.begin + k] / dt;
    x[s.begin + k] = x0[k];
    v[s.begin + k].setZero();
  }
  return f;
}

TEST(SolidForces, TensionPullsBack) {
  const Real l0 = 0.01;
  ParticleSystem<2> ps;
  add_solid_box<2>(ps, Vec<2>::Zero(), Vec<2>(0.2, 0.12), l0);
  SolidParams params;
  auto solid = make_solid<2>(ps, l0, params);
  auto x = ps[ps.position];
  const auto X = ps[solid->reference_position_field()];
  const Range s = ps.range(Kind::Solid);
  for (Index i = s.begin; i < s.end; ++i) x[i].x() = 1.01 * X[i].x();  // 1 % stretch along x
  const auto f = forces<2>(ps, *solid);
  Real left = 0, right = 0, interior = 0, scale = 0;
  for (Index k = 0; k < s.size(); ++k) {
    const Real Xx = X[s.begin + k].x();
    scale = std::max(scale, f[k].norm());
    if (Xx < l0) left += f[k].x();
    else if (Xx > 0.2 - l0) right += f[k].x();
    const Real Xy = X[s.begin + k].y();
    if (Xx > 4.5 * l0 && Xx < 0.2 - 4.5 * l0 && Xy > 4.5 * l0 && Xy < 0.12 - 4.5 * l0)
      interior = std::max(interior, f[k].norm());
  }
  // The end rows are pulled into the bar: +x on the left, -x on the right.
  EXPECT_GT(left, 0.0);
  EXPECT_LT(right, 0.0);
  EXPECT_NEAR(left, -right, 1e-6 * scale);
  // Uniform stress: no force on particles more than 2 re from every edge, where all neighbours have
  // full neighbourhoods (near the lateral edges the plane-strain sigma_yy = lambda E_xx is an
  // unbalanced traction, and those particles feel it).
  EXPECT_LT(interior, 1e-6 * scale);
}

// Total energy (strain + hourglass) as a function of the positions, for central differences.
template <int Dim>
Real potential(ElasticSolid<Dim>& solid) {
  solid.advance_substeps(0, 1.0);
  const auto t = solid.totals();
  return t.strain_energy_j + t.hourglass_energy_j;
}

template <int Dim>
void forces_are_energy_gradient(Real alpha) {
  const Real l0 = 0.01;
  ParticleSystem<Dim> ps;
  Vec<Dim> hi = Vec<Dim>::Constant(4 * l0);
  hi[0] = 6 * l0;
  add_solid_box<Dim>(ps, Vec<Dim>::Zero(), hi, l0, 0.15, 21);
  SolidParams params;
  params.hourglass_coefficient = alpha;
  auto solid = make_solid<Dim>(ps, l0, params);
  // A random, finite deformation: affine part plus particle-level noise (hourglass modes included).
  std::mt19937 rng(9);
  std::uniform_real_distribution<Real> u(-1, 1);
  Mat<Dim> G;
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) G(r, c) = (r == c ? 1.0 : 0.0) + 0.05 * u(rng);
  auto x = ps[ps.position];
  const auto X = ps[solid->reference_position_field()];
  const Range s = ps.range(Kind::Solid);
  for (Index i = s.begin; i < s.end; ++i) {
    x[i] = G * X[i];
    for (int d = 0; d < Dim; ++d) x[i][d] += 0.03 * l0 * u(rng);
  }
  const auto f = forces<Dim>(ps, *solid);
  Real fmax = 0;
  for (const auto& fk : f) fmax = std::max(fmax, fk.norm());
  ASSERT_GT(fmax, 0.0);
  // Central differences, error O(h^2): h = 1e-6 l0 gives ~1e-8 relative accuracy on this energy scale.
  const Real h = 1e-6 * l0;
  Real worst = 0;
  for (Index k = 0; k < s.size(); k += 3) {
    for (int d = 0; d < Dim; ++d) {
      const Index i = s.begin + k;
      const Real keep = x[i][d];
      x[i][d] = keep + h;
      const Real ep = potential(*solid);
      x[i][d] = keep - h;
      const Real em = potential(*solid);
      x[i][d] = keep;
      const Real numeric = -(ep - em) / (2 * h);
      worst = std::max(worst, std::abs(numeric - f[k][d]) / fmax);
    }
  }
  EXPECT_LT(worst, 1e-5) << "max |f + dPhi/dx| / max |f| (alpha = " << alpha << ")";
}

TEST(SolidForces, ElasticForceIsMinusEnergyGradient2D) { forces_are_energy_gradient<2>(0.0); }
TEST(SolidForces, ElasticPlusHourglassForceIsMinusEnergyGradient2D) { forces_are_energy_gradient<2>(0.5); }
TEST(SolidForces, ElasticPlusHourglassForceIsMinusEnergyGradient3D) { forces_are_energy_gradient<3>(0.5); }

template <int Dim>
void no_net_force_or_torque() {
  const Real l0 = 0.01;
  ParticleSystem<Dim> ps;
  add_solid_box<Dim>(ps, Vec<Dim>::Zero(), Vec<Dim>::Constant(5 * l0), l0, 0.2, 4);
  SolidParams params;
  params.hourglass_coefficient = 0.3;
  auto solid = make_solid<Dim>(ps, l0, params);
  std::mt19937 rng(2);
  std::uniform_real_distribution<Real> u(-1, 1);
  auto x = ps[ps.position];
  const Range s = ps.range(Kind::Solid);
  for (Index i = s.begin; i < s.end; ++i)
    for (int d = 0; d < Dim; ++d) x[i][d] += 0.1 * l0 * u(rng) + 0.3;  // large strains, shifted body
  const auto f = forces<Dim>(ps, *solid);
  Vec<Dim> net = Vec<Dim>::Zero();
  Vec<3> torque = Vec<3>::Zero();
  Real scale = 0, tscale = 0;
  for (Index k = 0; k < s.size(); ++k) {
    net += f[k];
    Vec<3> r = Vec<3>::Zero(), fk = Vec<3>::Zero();
    r.template head<Dim>() = x[s.begin + k];
    fk.template head<Dim>() = f[k];
    torque += r.cross(fk);
    scale += f[k].norm();
    tscale += r.norm() * f[k].norm();
  }
  EXPECT_LT(net.norm(), 1e-13 * scale);
  EXPECT_LT(torque.norm(), 1e-13 * tscale);
}

TEST(SolidForces, NoNetForceOrTorque2D) { no_net_force_or_torque<2>(); }
TEST(SolidForces, NoNetForceOrTorque3D) { no_net_force_or_torque<3>(); }

}  // namespace
}  // namespace mpsfsi
