// SPDX-License-Identifier: MIT
// Flow probe kinds: the mean fluid velocity at a point and the surge front.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "run/probe_kinds/probe_kind.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mpsfsi::probe_kinds {

/// The height axis of a scene: the one gravity points along (its largest component among y, z),
/// the last axis when there is no gravity (front_x, water_height).
template <int Dim>
int height_axis(const Scene& scene) {
  int up = Dim - 1;
  for (int a = 0; a < Dim; ++a)
    if (std::abs(scene.gravity_m_s2[static_cast<std::size_t>(a)]) > std::abs(scene.gravity_m_s2[static_cast<std::size_t>(up)]))
      up = a;
  return up;
}

/// velocity: mean velocity of the fluid particles within radius_m of the probe point, one column per
/// component (NAME_x, NAME_y[, NAME_z]); 0 with no fluid particle in range [m/s].
template <int Dim>
class VelocityProbe final : public ProbeKind<Dim> {
 public:
  explicit VelocityProbe(const ProbeSetup<Dim>& s) : ProbeKind<Dim>(s, "m/s", true) {}
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const auto x = ps[ps.position];
    const auto u = ps[ps.velocity];
    const Range fluid = ps.range(Kind::Fluid);
    // (sum of u, count) in one reduction.
    using Sum = Eigen::Matrix<Real, Dim + 1, 1>;
    const Sum acc = reduce_sum<Sum>(fluid.begin, fluid.end, Sum::Zero(), [&](Index i) -> Sum {
      Sum v = Sum::Zero();
      if (this->near(x[i])) {
        v.template head<Dim>() = u[i];
        v[Dim] = 1;
      }
      return v;
    });
    for (int d = 0; d < Dim; ++d) out.push_back(acc[Dim] > 0 ? acc[d] / acc[Dim] : 0.0);
  }
};

/// front_x: largest x of the fluid particles whose height (the coordinate along gravity: y or z,
/// the last axis when there is none) is within radius_m of the probe's: a surge front; 0 with no
/// fluid in the band [m].
template <int Dim>
class FrontXProbe final : public ProbeKind<Dim> {
 public:
  explicit FrontXProbe(const ProbeSetup<Dim>& s) : ProbeKind<Dim>(s, "m"), up_(height_axis<Dim>(s.scene)) {}
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const auto x = ps[ps.position];
    const Range fluid = ps.range(Kind::Fluid);
    const int up = up_;
    const Real lowest = -std::numeric_limits<Real>::infinity();
    const Real front = reduce_max(fluid.begin, fluid.end, [&](Index i) {
      return std::abs(x[i][up] - this->position_[up]) < this->radius_ ? x[i][0] : lowest;
    });
    out.push_back(std::isfinite(front) ? front : 0.0);
  }

 private:
  int up_;  ///< the height axis
};

/// water_height: a wave gauge. Over the probe point (horizontally within radius_m; the height is
/// along -gravity, the last axis without gravity) the fluid particles are taken from the probe's
/// own height upwards as long as each is within 2 l0 above the one below it (the first within 2 l0
/// of the probe's height): the top of the continuous water column, plus l0/2 (the particle's top,
/// the free surface above the top row of centres). Spray and droplets above a gap do not count, as
/// they do not for a wire or capacitance gauge. 0 with no water at the gauge [m]. With the probe at
/// the floor (height 0) it is the water depth there.
template <int Dim>
class WaterHeightProbe final : public ProbeKind<Dim> {
 public:
  explicit WaterHeightProbe(const ProbeSetup<Dim>& s)
      : ProbeKind<Dim>(s, "m"), up_(height_axis<Dim>(s.scene)), l0_(s.scene.particle_spacing_m) {}
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const auto x = ps[ps.position];
    const Range fluid = ps.range(Kind::Fluid);
    const Real r2 = this->radius2();
    std::vector<Real> heights;  // serial gather: the column holds few particles
    for (Index i = fluid.begin; i < fluid.end; ++i) {
      Vec<Dim> d = this->separation(this->position_, x[i]);
      d[up_] = 0;  // horizontal distance only
      if (d.squaredNorm() < r2) heights.push_back(x[i][up_]);
    }
    std::sort(heights.begin(), heights.end());
    const Real gap = 2 * l0_;
    Real top = this->position_[up_];
    bool wet = false;
    for (const Real h : heights) {
      if (h < top) continue;   // below the gauge's base
      if (h - top > gap) break;  // a gap: what lies above is spray
      top = h;
      wet = true;
    }
    out.push_back(wet ? top + 0.5 * l0_ : 0.0);
  }

 private:
  int up_;  ///< the height axis
  Real l0_ = 0;
};

/// wave_gauge: the height of the water surface over the probe point, from the particles' volume, smooth
/// in time and exact on the lattice (issue 18): the probe's height plus
///   h = sum_i V_i W(d_i),  V_i = l0^d,  W = prod over the horizontal axes of w1(d_a),
///   w1(d) = cos^2(pi d / (2 a)) / a  for |d| < a  (a Hann window of half-width a, integral 1),
/// over the fluid particles of the continuous water column above the probe's height (the column of
/// water_height: from the probe's height up while each particle is within 2 l0 of the one below, over
/// the window; spray above a gap does not count), d_i the horizontal offsets. a = m l0 with
/// m = max(2, round(radius_m / l0)): shifted Hann windows at spacing a/m sum to m exactly (constant
/// overlap-add), so on a lattice of N full rows h = N l0 wherever the gauge sits (at least a window's
/// half-width from a wall), and the reading does not jump by l0 when a particle crosses the surface (as
/// the top-particle gauge does). [m], as water_height; 0 when dry.
template <int Dim>
class WaveGaugeProbe final : public ProbeKind<Dim> {
 public:
  explicit WaveGaugeProbe(const ProbeSetup<Dim>& s)
      : ProbeKind<Dim>(s, "m"), up_(height_axis<Dim>(s.scene)), l0_(s.scene.particle_spacing_m) {
    half_width_ = std::max(2.0, std::round(s.radius / l0_)) * l0_;
  }
  void sample(const ParticleSystem<Dim>& ps, Real, std::vector<Real>& out) const override {
    const auto x = ps[ps.position];
    const Range fluid = ps.range(Kind::Fluid);
    const Real a = half_width_, base = this->position_[up_];
    std::vector<std::pair<Real, Real>> column;  // (height, V W) of the particles in the window; serial: few
    for (Index i = fluid.begin; i < fluid.end; ++i) {
      const Vec<Dim> d = this->separation(this->position_, x[i]);
      Real w = 1;
      for (int ax = 0; ax < Dim && w > 0; ++ax) {
        if (ax == up_) continue;
        if (std::abs(d[ax]) >= a) w = 0;
        else {
          const Real c = std::cos(std::numbers::pi * d[ax] / (2 * a));
          w *= c * c / a;
        }
      }
      if (w > 0 && x[i][up_] >= base) column.emplace_back(x[i][up_], w);
    }
    std::sort(column.begin(), column.end());
    const Real gap = 2 * l0_;
    Real top = base, h = 0, volume = 1;
    for (int ax = 0; ax < Dim; ++ax) volume *= l0_;
    for (const auto& [y, w] : column) {
      if (y - top > gap) break;  // spray above a gap
      top = std::max(top, y);
      h += volume * w;
    }
    out.push_back(h > 0 ? base + h : 0.0);  // the surface's height, as water_height gives it
  }

 private:
  int up_;
  Real l0_ = 0;
  Real half_width_ = 0;
};

}  // namespace mpsfsi::probe_kinds
