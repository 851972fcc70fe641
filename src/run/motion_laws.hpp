// SPDX-License-Identifier: MIT
// Prescribed translation laws of rigid bodies: moving walls and piston wavemakers (issue 18;
// scene key body.motion_law, MotionLawSpec in scene/scene.hpp). A law gives the displacement s(t)
// [m] along the body's unit axis and its rate ds/dt [m/s]; the body moves with
// velocity_m_s + axis ds/dt (run/model_setup.cpp hands that to ElasticSolid::prescribe_velocity).
//
//   solitary_piston  Goring (1978), "Tsunamis - the propagation of long waves onto a shelf", Caltech
//                    report KH-R-38, ch. 3: the piston moves with the depth-mean velocity of the
//                    target wave, ds/dt = c eta / (h + eta), eta = H sech^2(theta),
//                    theta = k (c t' - s) - chi,  k = sqrt(3 H / (4 h^3)),  c = sqrt(g (h + H)),
//                    t' = t - start; chi = acosh(sqrt(1/0.002)) = 3.80, so the motion starts and
//                    ends where eta = 0.2 % of H. Integrated once (RK4, about 3 300 steps per motion),
//                    s linear and ds/dt from the formula in between. Stroke ~ sqrt(16 H h / 3).
//   regular_piston   first-order (Biesel 1951) piston: s = r(t') (S/2) sin(omega t'), omega = 2 pi/T,
//                    k from omega^2 = g k tanh(k h), H/S = 4 sinh^2(kh) / (2 kh + sinh 2kh);
//                    r a half-cosine ramp over ramp_periods T (Dean & Dalrymple 1991, §6.3).
//   table            s(t') linear between the rows of a CSV file, constant before the first and after
//                    the last; ds/dt the slope of the segment.
// The body starts at its scene position: it moves by s(t) - s(0) (only ds/dt is imposed).
#pragma once

#include "core/types.hpp"
#include "scene/scene.hpp"

#include <array>
#include <vector>

namespace mpsfsi {

class TranslationLaw {
 public:
  /// The law of `spec` (gravity_m_s2: |g| of the scene, for the wavemakers). Throws
  /// std::invalid_argument for a law it does not know.
  TranslationLaw(const MotionLawSpec& spec, Real gravity_m_s2);

  [[nodiscard]] Real displacement_m(Real time_s) const;
  [[nodiscard]] Real velocity_m_s(Real time_s) const;

  // The wavemakers' derived quantities (0 for other laws), for reports and tests.
  [[nodiscard]] Real wavenumber_1_m() const { return k_; }  ///< k
  [[nodiscard]] Real celerity_m_s() const { return c_; }    ///< c (solitary) or omega / k (regular)
  [[nodiscard]] Real stroke_m() const { return stroke_; }   ///< total (solitary) or peak-to-peak (regular) stroke
  [[nodiscard]] Real end_time_s() const { return t_end_; }  ///< solitary: when the piston stops (law time)

 private:
  [[nodiscard]] Real solitary_rate(Real t, Real s) const;  ///< c eta / (h + eta) at law time t, piston at s
  [[nodiscard]] std::array<Real, 2> ramp(Real t) const;     ///< regular: the ramp r(t) and dr/dt (1, 0 after it)

  enum class Kind { Constant, Solitary, Regular, Table } kind_ = Kind::Constant;
  Real start_ = 0, height_ = 0, depth_ = 0, k_ = 0, c_ = 0, omega_ = 0, stroke_ = 0, ramp_ = 0, chi_ = 0;
  Real t_end_ = 0;
  std::vector<Real> t_, s_;  ///< solitary: the integrated s(t) (law time); table: the rows
};

/// omega^2 = g k tanh(k h): the wavenumber [1/m] of linear waves of angular frequency omega on depth h
/// (Newton from the deep- or shallow-water value, to round-off).
[[nodiscard]] Real linear_wavenumber(Real omega_1_s, Real depth_m, Real gravity_m_s2);

/// Biesel's first-order piston transfer function H/S = 4 sinh^2(kh) / (2 kh + sinh 2kh).
[[nodiscard]] Real piston_height_to_stroke(Real kh);

}  // namespace mpsfsi
