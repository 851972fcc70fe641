// SPDX-License-Identifier: MIT
#include "run/motion_laws.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mpsfsi {

Real linear_wavenumber(Real omega, Real h, Real g) {
  if (!(omega > 0) || !(h > 0) || !(g > 0))
    throw std::invalid_argument("linear_wavenumber: omega, depth and gravity must be positive");
  // Start from the larger of the deep-water omega^2/g and the shallow-water omega/sqrt(g h) (both at
  // or below the root, as tanh(x) < 1 and tanh(x) < x); f(k) = g k tanh(k h) - omega^2 is increasing, and
  // Newton converges in a few steps from there (capped at 100).
  Real k = std::max(omega * omega / g, omega / std::sqrt(g * h));
  for (int it = 0; it < 100; ++it) {
    const Real th = std::tanh(k * h);
    const Real f = g * k * th - omega * omega;
    const Real df = g * th + g * k * h * (1 - th * th);
    const Real step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

Real piston_height_to_stroke(Real kh) {
  if (kh > 10) {  // the same ratio divided through by e^{2kh}: no overflow (-> 2 in deep water)
    const Real e = std::exp(-2 * kh);
    return 2 * (1 - e) * (1 - e) / (1 - e * e + 4 * kh * e);
  }
  const Real s = std::sinh(kh);
  return 4 * s * s / (2 * kh + std::sinh(2 * kh));
}

TranslationLaw::TranslationLaw(const MotionLawSpec& spec, Real g) : start_(spec.start_time_s) {
  if (spec.law == "constant") return;
  if (spec.law == "table") {
    kind_ = Kind::Table;
    for (const auto& row : spec.table) {
      t_.push_back(row[0]);
      s_.push_back(row[1]);
    }
    if (t_.size() < 2) throw std::invalid_argument("motion table: fewer than two rows");
    return;
  }
  height_ = spec.wave_height_m;
  depth_ = spec.water_depth_m;
  if (!(height_ > 0) || !(depth_ > 0) || !(g > 0))
    throw std::invalid_argument("piston wavemaker: wave height, water depth and gravity must be positive");
  if (spec.law == "regular_piston") {
    kind_ = Kind::Regular;
    omega_ = 2 * std::numbers::pi / spec.wave_period_s;
    k_ = linear_wavenumber(omega_, depth_, g);
    c_ = omega_ / k_;
    stroke_ = height_ / piston_height_to_stroke(k_ * depth_);
    ramp_ = spec.ramp_periods * spec.wave_period_s;
    return;
  }
  if (spec.law != "solitary_piston") throw std::invalid_argument("unknown motion law '" + spec.law + "'");
  kind_ = Kind::Solitary;
  k_ = std::sqrt(3 * height_ / (4 * depth_ * depth_ * depth_));
  c_ = std::sqrt(g * (depth_ + height_));
  chi_ = std::acosh(std::sqrt(1 / 0.002));
  // The motion lasts while theta = k (c t - s) - chi < chi: about 2 chi / (k c) plus the stroke's delay.
  const Real t_est = (2 * chi_ / k_ + 2 * height_ / (k_ * depth_)) / c_;
  const int n = 4000;
  const Real dt = 1.2 * t_est / n;
  t_.push_back(0);
  s_.push_back(0);
  Real t = 0, s = 0;
  while (true) {
    const Real k1 = solitary_rate(t, s), k2 = solitary_rate(t + dt / 2, s + dt / 2 * k1);
    const Real k3 = solitary_rate(t + dt / 2, s + dt / 2 * k2), k4 = solitary_rate(t + dt, s + dt * k3);
    s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += dt;
    t_.push_back(t);
    s_.push_back(s);
    if (k_ * (c_ * t - s) - chi_ >= chi_ || t_.size() > static_cast<std::size_t>(4 * n)) break;
  }
  t_end_ = t;
  stroke_ = s;
}

Real TranslationLaw::solitary_rate(Real t, Real s) const {
  const Real theta = k_ * (c_ * t - s) - chi_;
  if (theta >= chi_) return 0;
  const Real sech = 1 / std::cosh(theta);
  const Real eta = height_ * sech * sech;
  return c_ * eta / (depth_ + eta);
}

namespace {
/// Index of the segment [t[i], t[i+1]] holding time (t inside the range).
std::size_t segment(const std::vector<Real>& t, Real time) {
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - t.begin() - 1, 0, static_cast<std::ptrdiff_t>(t.size()) - 2));
}
}  // namespace

std::array<Real, 2> TranslationLaw::ramp(Real t) const {
  if (!(ramp_ > 0) || t >= ramp_) return {1, 0};
  const Real x = std::numbers::pi * t / ramp_;
  return {0.5 * (1 - std::cos(x)), 0.5 * std::numbers::pi / ramp_ * std::sin(x)};
}

Real TranslationLaw::displacement_m(Real time) const {
  const Real t = time - start_;
  switch (kind_) {
    case Kind::Constant: return 0;
    case Kind::Regular: {
      if (t <= 0) return 0;
      return ramp(t)[0] * 0.5 * stroke_ * std::sin(omega_ * t);
    }
    case Kind::Solitary:
    case Kind::Table: {
      if (kind_ == Kind::Solitary && t <= 0) return 0;
      if (t <= t_.front()) return s_.front();
      if (t >= t_.back()) return s_.back();
      const std::size_t i = segment(t_, t);
      const Real a = (t - t_[i]) / (t_[i + 1] - t_[i]);
      return s_[i] + a * (s_[i + 1] - s_[i]);
    }
  }
  return 0;
}

Real TranslationLaw::velocity_m_s(Real time) const {
  const Real t = time - start_;
  switch (kind_) {
    case Kind::Constant: return 0;
    case Kind::Regular: {
      if (t <= 0) return 0;
      const auto [r, dr] = ramp(t);
      return 0.5 * stroke_ * (dr * std::sin(omega_ * t) + r * omega_ * std::cos(omega_ * t));
    }
    case Kind::Solitary:
      if (t <= 0 || t >= t_end_) return 0;
      return solitary_rate(t, displacement_m(time));
    case Kind::Table: {
      if (t <= t_.front() || t >= t_.back()) return 0;
      const std::size_t i = segment(t_, t);
      return (s_[i + 1] - s_[i]) / (t_[i + 1] - t_[i]);
    }
  }
  return 0;
}

}  // namespace mpsfsi
