// SPDX-License-Identifier: MIT
// Test-only solid scenes: boxes of solid particles on the l0 lattice (optionally with randomly
// perturbed reference positions), kinds sorted, and an ElasticSolid on them.
#pragma once

#include "core/geometry.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/types.hpp"
#include "solid/elastic_solid.hpp"

#include <memory>
#include <optional>
#include <random>
#include <vector>

namespace mpsfsi::test {

/// Sets the OpenMP thread count for the lifetime of the guard (small scenes run on one thread:
/// parallel regions cost more than the work on a shared machine).
class SolidThreads {
 public:
  explicit SolidThreads(int n) : previous_(thread_count()) { set_thread_count(n); }
  ~SolidThreads() { set_thread_count(previous_); }
  SolidThreads(const SolidThreads&) = delete;
  SolidThreads& operator=(const SolidThreads&) = delete;

 private:
  int previous_;
};

inline SolidMaterial test_material() { return {StVenantKirchhoff{1.0e6, 0.3}, 1000.0}; }  // E, nu, rho

/// Solid particles filling [lo, hi) on the l0 lattice, each moved by a uniform random shift of up
/// to `jitter_l0` l0 per component (0: the regular lattice). Body 0. Kinds sorted.
template <int Dim>
void add_solid_box(ParticleSystem<Dim>& ps, const Vec<Dim>& lo, const Vec<Dim>& hi, Real l0, Real jitter_l0 = 0,
                   unsigned seed = 1, std::int32_t body = 0) {
  auto pts = fill_box<Dim>(lo, hi, l0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (auto& p : pts)
    for (int d = 0; d < Dim; ++d) p[d] += jitter_l0 * l0 * u(rng);
  ps.add_particles(Kind::Solid, pts, body);
  ps.sort_by_kind();
}

template <int Dim>
std::unique_ptr<ElasticSolid<Dim>> make_solid(ParticleSystem<Dim>& ps, Real l0, SolidParams params = {},
                                              SolidMaterial m = test_material(), int bodies = 1) {
  std::vector<std::optional<SolidMaterial>> mats(static_cast<std::size_t>(bodies), m);
  auto s = std::make_unique<ElasticSolid<Dim>>(ps, params, mats, l0);
  s->initialize();
  return s;
}

/// Times of the upward zero crossings of x(t) (linear between samples).
inline std::vector<Real> upward_crossings(const std::vector<Real>& t, const std::vector<Real>& x) {
  std::vector<Real> ups;
  for (std::size_t n = 1; n < x.size(); ++n)
    if (x[n - 1] < 0 && x[n] >= 0) ups.push_back(t[n - 1] + (0 - x[n - 1]) / (x[n] - x[n - 1]) * (t[n] - t[n - 1]));
  return ups;
}

/// Random rotation matrix (2D: angle; 3D: axis-angle).
template <int Dim>
Mat<Dim> random_rotation(std::mt19937& rng, Real max_angle = 3.0) {
  std::uniform_real_distribution<Real> u(-1, 1);
  if constexpr (Dim == 2) {
    return Eigen::Rotation2D<Real>(max_angle * u(rng)).toRotationMatrix();
  } else {
    Vec<3> axis(u(rng), u(rng), u(rng));
    axis.normalize();
    return Eigen::AngleAxis<Real>(max_angle * u(rng), axis).toRotationMatrix();
  }
}

}  // namespace mpsfsi::test
