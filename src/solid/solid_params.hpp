// SPDX-License-Identifier: MIT
// Parameters of the total-Lagrangian elastic solid (method.md §2, docs/solid.md). Every member
// carries its SI unit in its name or is dimensionless; docs/solid.md gives the formula, paper and
// test behind each default.
#pragma once

#include "core/types.hpp"
#include "core/weight.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mpsfsi {

/// How a 2D section is closed in the third direction (ignored in 3D).
enum class PlaneModel {
  PlaneStrain,  ///< eps_zz = 0: a section of a long body (wedge, gate); the Lame lambda as is
  PlaneStress,  ///< sigma_zz = 0: a thin plate loaded in its plane; lambda* = 2 lambda mu / (lambda + 2 mu)
};

inline PlaneModel parse_plane_model(std::string_view s) {
  if (s == "plane_strain") return PlaneModel::PlaneStrain;
  if (s == "plane_stress") return PlaneModel::PlaneStress;
  throw std::invalid_argument("unknown plane model '" + std::string(s) +
                              "' (expected \"plane_strain\" or \"plane_stress\")");
}

/// A linear-elastic (St Venant-Kirchhoff) material.
struct SolidMaterial {
  Real youngs_modulus_pa = 0;  ///< E
  Real poisson_ratio = 0;      ///< nu, in (-1, 0.5)
  Real density_kg_m3 = 0;      ///< rho

  friend bool operator==(const SolidMaterial&, const SolidMaterial&) = default;
};

struct SolidParams {
  friend bool operator==(const SolidParams&, const SolidParams&) = default;

  PlaneModel plane_model = PlaneModel::PlaneStrain;  ///< 2D closure; ignored in 3D
  /// alpha of the hourglass potential Phi_HG = (alpha E / (2 n0)) sum_i V_i sum_j w_ij |F_i X_ij - x_ij|^2 / |X_ij|^2
  /// (hourglass_control.hpp). 0 switches the control off.
  Real hourglass_coefficient = 0.1;
  /// C_s in dt_s = C_s l0 / (c_p + |v|max) (stable_time_step.hpp).
  Real time_step_safety = 0.2;
  /// Fixed sub-step dt_s [s] instead of the automatic one (0: automatic). Not limited: the health
  /// check on dt_s (c_p + |v|max) / l0 stops a run whose fixed sub-step is unstable.
  Real fixed_substep_dt_s = 0;
  /// Radius of the reference neighbourhood, in l0 (the weight function's re).
  Real influence_radius_l0 = 2.1;
  WeightFunction weight = WeightFunction::KoshizukaOka;
  /// c of the mass-proportional damping force -m c v (0: none; only for static checks by dynamic
  /// relaxation: it breaks the conservation of momentum and energy).
  Real damping_1_s = 0;
  std::array<Real, 3> gravity_m_s2{0, 0, 0};  ///< g; only the first Dim components are used

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const {
    auto bad = [](const std::string& what) { throw std::invalid_argument("solid parameter " + what); };
    if (!(hourglass_coefficient >= 0)) bad("hourglass_coefficient must be >= 0");
    if (!(time_step_safety > 0)) bad("time_step_safety must be > 0");
    if (!(fixed_substep_dt_s >= 0)) bad("fixed_substep_dt_s must be >= 0");
    if (!(influence_radius_l0 > 1)) bad("influence_radius_l0 must be > 1");
    if (!(damping_1_s >= 0)) bad("damping_1_s must be >= 0");
  }
};

}  // namespace mpsfsi
