// SPDX-License-Identifier: MIT
// Spin of a solid particle: the skew part of the velocity gradient in the current configuration,
//   dF/dt = ( sum_j omega_ij v_ij (x) X_ij ) A_i^-1     (the corrected reference gradient of v)
//   l = dF/dt F^-1,    W = (l - l^T) / 2
// 2D: the scalar W_yx = (dv_y/dx - dv_x/dy) / 2 [rad/s]; 3D: the axial vector (W_zy, W_xz, W_yx).
// For a rigid rotation v = omega x r it returns omega exactly (l = Omega). It is an output only: the
// particle's own rotational inertia is not a degree of freedom (method.md §2.2, "angular momentum
// equation"); the conserved angular momentum is sum m x v.
#pragma once

#include "core/types.hpp"

namespace mpsfsi {

inline Real spin_from_velocity_gradient(const Mat<2>& Fdot, const Mat<2>& F) {
  const Mat<2> l = Fdot * F.inverse();
  return 0.5 * (l(1, 0) - l(0, 1));
}

inline Vec<3> spin_from_velocity_gradient(const Mat<3>& Fdot, const Mat<3>& F) {
  const Mat<3> l = Fdot * F.inverse();
  const Mat<3> W = 0.5 * (l - l.transpose());
  return Vec<3>(W(2, 1), W(0, 2), W(1, 0));
}

}  // namespace mpsfsi
