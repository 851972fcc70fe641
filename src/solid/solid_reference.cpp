// SPDX-License-Identifier: MIT
#include "solid/solid_reference.hpp"

#include "core/cell_list_search.hpp"
#include "core/lattice.hpp"
#include "core/parallel.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mpsfsi {

template <int Dim>
SolidReference<Dim> build_solid_reference(std::span<const Vec<Dim>> X, std::span<const std::int32_t> body,
                                          std::span<const std::int32_t> ids, Range solid, Real l0,
                                          const Weight& weight, Real min_rcond, const PeriodicAxes& periodic) {
  SolidReference<Dim> ref;
  ref.periodic = periodic;
  ref.wraps = periodic.any();
  ref.solid = solid;
  ref.volume_m3 = particle_volume<Dim>(l0);
  const Index n = solid.size();
  ref.ids.assign(ids.begin() + solid.begin, ids.begin() + solid.end);
  ref.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  ref.A_inv.assign(n, Mat<Dim>::Identity());
  ref.weight_sum.assign(n, 0.0);
  if (n == 0) return ref;

  // Neighbours within re among the solid particles only (local indices).
  const std::span<const Vec<Dim>> Xs = X.subspan(solid.begin, n);
  NeighborList nl;
  CellListSearch<Dim> search;
  search.set_periodic(periodic);
  search.build(Xs, weight.re, nl);
  for (Index k = 0; k < n; ++k) {
    std::size_t c = 0;
    for (const Index m : nl[k])
      if (body[solid.begin + m] == body[solid.begin + k]) ++c;
    ref.offsets[k + 1] = ref.offsets[k] + c;
  }
  ref.neighbors.resize(ref.offsets[n]);
  ref.X_ij.resize(ref.offsets[n]);
  ref.omega.resize(ref.offsets[n]);
  for_each_index(0, n, [&](Index k) {
    std::size_t p = ref.offsets[k];
    Mat<Dim> A = Mat<Dim>::Zero();
    Real wsum = 0;
    for (const Index m : nl[k]) {
      if (body[solid.begin + m] != body[solid.begin + k]) continue;
      const Vec<Dim> Xij = nl.separation<Dim>(Xs[k], Xs[m]);
      const Real r2 = Xij.squaredNorm();
      const Real w = weight.value(std::sqrt(r2));
      const Real om = r2 > 0 ? w / r2 : 0.0;
      ref.neighbors[p] = m;
      ref.X_ij[p] = Xij;
      ref.omega[p] = om;
      A += om * Xij * Xij.transpose();
      wsum += w;
      ++p;
    }
    ref.weight_sum[k] = wsum;
    // A is symmetric positive semi-definite: its condition number is the eigenvalue ratio.
    const Eigen::SelfAdjointEigenSolver<Mat<Dim>> eig(A, Eigen::EigenvaluesOnly);
    const Real lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[Dim - 1];
    if (hi > 0 && lo >= min_rcond * hi) ref.A_inv[k] = A.inverse();
    else ref.A_inv[k] = Mat<Dim>::Constant(std::numeric_limits<Real>::quiet_NaN());
  });
  for (Index k = 0; k < n; ++k) {
    if (ref.A_inv[k].allFinite()) continue;
    std::ostringstream m;
    m << "solid particle " << (solid.begin + k) << " (id " << ref.ids[k] << ", body " << body[solid.begin + k]
      << ", at (";
    for (int d = 0; d < Dim; ++d) m << (d ? ", " : "") << Xs[k][d];
    m << ") m) has " << ref.count(k) << " reference neighbours spanning fewer than " << Dim
      << " directions (shape matrix singular): every solid body must be at least two particles thick";
    throw std::invalid_argument(m.str());
  }
  return ref;
}

template SolidReference<2> build_solid_reference<2>(std::span<const Vec<2>>, std::span<const std::int32_t>,
                                                    std::span<const std::int32_t>, Range, Real, const Weight&, Real, const PeriodicAxes&);
template SolidReference<3> build_solid_reference<3>(std::span<const Vec<3>>, std::span<const std::int32_t>,
                                                    std::span<const std::int32_t>, Range, Real, const Weight&, Real, const PeriodicAxes&);

}  // namespace mpsfsi
