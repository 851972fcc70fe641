// SPDX-License-Identifier: MIT
// Elastic constants of an isotropic material from Young's modulus E and Poisson's ratio nu
// (method.md §2.2; any elasticity text, e.g. Timoshenko & Goodier, Theory of Elasticity, §§4-5):
//   mu     = E / (2 (1 + nu))                     shear modulus
//   lambda = E nu / ((1 + nu)(1 - 2 nu))           Lame's first parameter (3D and 2D plane strain)
//   lambda* = 2 lambda mu / (lambda + 2 mu)        2D plane stress (sigma_zz = 0 eliminated)
//   c_p    = sqrt((lambda + 2 mu) / rho)           dilatational (P-) wave speed; the solid's time
//                                                  step uses it (stable_time_step.hpp)
//   K      = E / (3 (1 - 2 nu))                    bulk modulus; c0 = sqrt(K / rho) is the "sound
//                                                  speed" of Gray, Monaghan & Swift (2001)
#pragma once

#include "core/types.hpp"
#include "solid/solid_params.hpp"

#include <cmath>
#include <stdexcept>

namespace mpsfsi {

struct LameConstants {
  Real lambda_pa = 0;
  Real mu_pa = 0;
};

/// Lame constants of the model actually integrated: 3D, 2D plane strain, or 2D plane stress.
/// Throws std::invalid_argument for E <= 0 or nu outside (-1, 0.5).
inline LameConstants lame_constants(const SolidMaterial& m, int dimension, PlaneModel plane) {
  const Real E = m.youngs_modulus_pa, nu = m.poisson_ratio;
  if (!(E > 0)) throw std::invalid_argument("Young's modulus must be > 0");
  if (!(nu > -1 && nu < 0.5)) throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5)");
  LameConstants c;
  c.mu_pa = E / (2 * (1 + nu));
  c.lambda_pa = E * nu / ((1 + nu) * (1 - 2 * nu));
  if (dimension == 2 && plane == PlaneModel::PlaneStress)
    c.lambda_pa = 2 * c.lambda_pa * c.mu_pa / (c.lambda_pa + 2 * c.mu_pa);
  return c;
}

/// c_p = sqrt((lambda + 2 mu) / rho) [m/s] with the Lame constants of the integrated model.
inline Real dilatational_wave_speed(const SolidMaterial& m, int dimension, PlaneModel plane) {
  if (!(m.density_kg_m3 > 0)) throw std::invalid_argument("solid density must be > 0");
  const LameConstants c = lame_constants(m, dimension, plane);
  return std::sqrt((c.lambda_pa + 2 * c.mu_pa) / m.density_kg_m3);
}

/// K = E / (3 (1 - 2 nu)) [Pa].
inline Real bulk_modulus(const SolidMaterial& m) { return m.youngs_modulus_pa / (3 * (1 - 2 * m.poisson_ratio)); }

}  // namespace mpsfsi
