// SPDX-License-Identifier: MIT
// Discrete MPS differential operators (../shared/design/method.md §1.2). Every target loop is a
// gather loop through for_each_index: iteration i reads anything and writes only out[i].
//
// Pairs with r >= re get zero weight and are skipped; coincident pairs (r == 0) are skipped by
// every operator that divides by r (they carry no direction).
#include "core/mps_operators.hpp"

#include "core/pair_loop.hpp"
#include "core/parallel.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpsfsi {
namespace {

/// Throws unless the neighbour list and the per-particle arrays cover every particle of x and
/// `targets` lies inside them.
template <int Dim>
void check_sizes(const char* op, std::span<const Vec<Dim>> x, const NeighborList& nl, Range targets,
                 std::size_t out_size) {
  const std::size_t n = x.size();
  if (nl.size() != n)
    throw std::invalid_argument(std::string(op) + ": neighbour list has " + std::to_string(nl.size()) +
                                " particles, positions have " + std::to_string(n));
  if (out_size < n)
    throw std::invalid_argument(std::string(op) + ": output/input array has " + std::to_string(out_size) +
                                " entries, need one per particle (" + std::to_string(n) + ")");
  if (targets.begin > targets.end || targets.end > n)
    throw std::invalid_argument(std::string(op) + ": target range [" + std::to_string(targets.begin) + ", " +
                                std::to_string(targets.end) + ") lies outside the " + std::to_string(n) +
                                " particles");
}

/// phihat_i = min(phi_i, min_{j: 0 < r_ij < re} phi_j) (Koshizuka et al. 1998), for all particles.
template <int Dim>
std::vector<Real> local_minimum(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w,
                                std::span<const Real> phi) {
  std::vector<Real> phihat(x.size());
  const Real re2 = w.re * w.re;
  for_each_index(0, static_cast<Index>(x.size()), [&](Index i) {
    Real m = phi[i];
    for (const Index j : nl[i])
      if (nl.separation<Dim>(x[i], x[j]).squaredNorm() < re2) m = std::min(m, phi[j]);
    phihat[i] = m;
  });
  return phihat;
}

}  // namespace

// ---- reference values ------------------------------------------------------------------------------

template <int Dim>
ReferenceDensity lattice_reference_density(Real l0, const Weight& w) {
  if (!(l0 > 0) || !(w.re > 0))
    throw std::invalid_argument("lattice_reference_density: l0 and re must be positive (l0 = " +
                                std::to_string(l0) + ", re = " + std::to_string(w.re) + ")");
  // Sum over the integer offsets o != 0 of the ideal lattice with |o| l0 < re.
  const int m = static_cast<int>(std::ceil(w.re / l0));
  Real n = 0, r2w = 0, count = 0, wr = 0;
  std::array<int, Dim> o{};
  o.fill(-m);
  while (true) {
    Vec<Dim> r;
    bool zero = true;
    for (int a = 0; a < Dim; ++a) {
      r[a] = o[static_cast<std::size_t>(a)] * l0;
      zero = zero && o[static_cast<std::size_t>(a)] == 0;
    }
    const Real rr = r.norm();
    if (!zero && rr < w.re) {
      const Real wij = w.value(rr);
      n += wij;
      r2w += rr * rr * wij;
      wr -= w.derivative(rr) * rr;
      count += 1;
    }
    int a = 0;
    for (; a < Dim; ++a) {
      auto& oa = o[static_cast<std::size_t>(a)];
      if (++oa <= m) break;
      oa = -m;
    }
    if (a == Dim) break;
  }
  return {n, n > 0 ? r2w / n : 0, count, n > 0 ? wr / (Dim * n) : 0};
}

template <int Dim>
ReferenceDensity particle_reference_density(std::span<const Vec<Dim>> x, const NeighborList& nl, Index i,
                                            const Weight& w) {
  if (i >= x.size() || nl.size() != x.size())
    throw std::invalid_argument("particle_reference_density: particle " + std::to_string(i) +
                                " or neighbour list does not match the " + std::to_string(x.size()) +
                                " positions");
  Real n = 0, r2w = 0, count = 0, wr = 0;
  for (const Index j : nl[i]) {
    const Real rr = nl.separation<Dim>(x[i], x[j]).norm();
    if (rr >= w.re || !(rr > 0)) continue;
    const Real wij = w.value(rr);
    n += wij;
    r2w += rr * rr * wij;
    wr -= w.derivative(rr) * rr;
    count += 1;
  }
  return {n, n > 0 ? r2w / n : 0, count, n > 0 ? wr / (Dim * n) : 0};
}

// ---- number density --------------------------------------------------------------------------------

template <int Dim>
void number_density(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Range targets,
                    std::span<Real> out) {
  check_sizes<Dim>("number_density", x, nl, targets, out.size());
  for_each_index(targets, [&](Index i) {
    Real n = 0;
    for (const Index j : nl[i]) n += w.value(nl.separation<Dim>(x[i], x[j]).norm());
    out[i] = n;
  });
}

template <int Dim>
void neighbor_count(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Range targets,
                    std::span<Real> out) {
  check_sizes<Dim>("neighbor_count", x, nl, targets, out.size());
  const Real re2 = w.re * w.re;
  for_each_index(targets, [&](Index i) {
    Real c = 0;
    for (const Index j : nl[i])
      if (nl.separation<Dim>(x[i], x[j]).squaredNorm() < re2) c += 1;
    out[i] = c;
  });
}

// ---- gradient ----------------------------------------------------------------------------------------

// <grad phi>_i = (d/n0) sum_j s_ij r_ij w_ij / r^2, with the scalar difference s_ij of `form`:
//   Difference     s_ij = phi_j - phi_i
//   Original       s_ij = phi_j - phihat_i                      (Koshizuka & Oka 1996 / Koshizuka 1998)
//   Antisymmetric  s_ij = (phi_i + phi_j) - (phihat_i + phihat_j) (CMPS, Khayyer & Gotoh 2008)
// Note: on a regular lattice with linear phi, phihat_j - phihat_i = phi_j - phi_i (the local
// minimum is a shifted copy of phi), so the CMPS pair term is a constant and the sum vanishes: the
// antisymmetric form returns 0, not a, for a linear field (tested, see docs/operators.md).
template <int Dim>
void gradient(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
              std::span<const Real> phi, GradientForm form, Range targets, std::span<Vec<Dim>> out) {
  check_sizes<Dim>("gradient", x, nl, targets, std::min(out.size(), phi.size()));
  std::vector<Real> phihat;
  if (form != GradientForm::Difference) phihat = local_minimum<Dim>(x, nl, w, phi);
  const Real scale = Dim / n0;
  for_each_index(targets, [&](Index i) {
    Vec<Dim> g = Vec<Dim>::Zero();
    for_each_pair_within<Dim>(x, nl, i, w.re, [&](Index j, const Vec<Dim>& rij, Real r, Real r2) {
      Real s = 0;
      switch (form) {
        case GradientForm::Difference: s = phi[j] - phi[i]; break;
        case GradientForm::Original: s = phi[j] - phihat[i]; break;
        case GradientForm::Antisymmetric: s = (phi[i] + phi[j]) - (phihat[i] + phihat[j]); break;
      }
      g += (s * w.value(r) / r2) * rij;
    });
    out[i] = scale * g;
  });
}

// ---- gradient correction (Khayyer & Gotoh 2011, JCP 230) --------------------------------------------

// M_i = (1/n0) sum_j w_ij r_ij (x) r_ij / r^2 (symmetric, positive semi-definite); C_i = M_i^-1.
// rcond = lambda_min(M_i) / lambda_max(M_i); rcond < min_rcond (or M_i = 0) -> C_i = d I, ok = 0.
template <int Dim>
void corrective_matrix(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                       Real min_rcond, Range targets, std::span<Mat<Dim>> C, std::span<std::uint8_t> ok) {
  check_sizes<Dim>("corrective_matrix", x, nl, targets, std::min(C.size(), ok.size()));
  for_each_index(targets, [&](Index i) {
    Mat<Dim> M = Mat<Dim>::Zero();
    for_each_pair_within<Dim>(x, nl, i, w.re, [&](Index /*j*/, const Vec<Dim>& rij, Real r, Real r2) {
      M += (w.value(r) / r2) * (rij * rij.transpose());
    });
    M /= n0;
    const Eigen::SelfAdjointEigenSolver<Mat<Dim>> eig(M, Eigen::EigenvaluesOnly);
    const Real lmax = eig.eigenvalues()(Dim - 1);
    const Real lmin = eig.eigenvalues()(0);
    if (eig.info() != Eigen::Success || !(lmax > 0) || lmin < min_rcond * lmax) {
      C[i] = Real(Dim) * Mat<Dim>::Identity();
      ok[i] = 0;
    } else {
      C[i] = M.inverse();
      ok[i] = 1;
    }
  });
}

template <int Dim>
void corrected_gradient(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                        std::span<const Mat<Dim>> C, std::span<const Real> phi, Range targets,
                        std::span<Vec<Dim>> out) {
  check_sizes<Dim>("corrected_gradient", x, nl, targets, std::min({C.size(), phi.size(), out.size()}));
  for_each_index(targets, [&](Index i) {
    Vec<Dim> g = Vec<Dim>::Zero();
    for_each_pair_within<Dim>(x, nl, i, w.re, [&](Index j, const Vec<Dim>& rij, Real r, Real r2) {
      g += ((phi[j] - phi[i]) * w.value(r) / r2) * rij;
    });
    out[i] = (C[i] * g) / n0;
  });
}

// ---- divergence -------------------------------------------------------------------------------------

template <int Dim>
void divergence(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                std::span<const Vec<Dim>> u, Range targets, std::span<Real> out) {
  check_sizes<Dim>("divergence", x, nl, targets, std::min(u.size(), out.size()));
  const Real scale = Dim / n0;
  for_each_index(targets, [&](Index i) {
    Real s = 0;
    for_each_pair_within<Dim>(x, nl, i, w.re, [&](Index j, const Vec<Dim>& rij, Real r, Real r2) {
      s += (u[j] - u[i]).dot(rij) * w.value(r) / r2;
    });
    out[i] = scale * s;
  });
}

template <int Dim>
void corrected_divergence(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0,
                          std::span<const Mat<Dim>> C, std::span<const Vec<Dim>> u, Range targets,
                          std::span<Real> out) {
  check_sizes<Dim>("corrected_divergence", x, nl, targets, std::min({C.size(), u.size(), out.size()}));
  for_each_index(targets, [&](Index i) {
    // sum_j (u_j - u_i) . (C r_ij) w / r^2 = tr(C T) with T = sum_j r_ij (x) (u_j - u_i) w / r^2.
    Mat<Dim> T = Mat<Dim>::Zero();
    for_each_pair_within<Dim>(x, nl, i, w.re, [&](Index j, const Vec<Dim>& rij, Real r, Real r2) {
      T += (w.value(r) / r2) * (rij * (u[j] - u[i]).transpose());
    });
    out[i] = (C[i] * T).trace() / n0;
  });
}

// ---- Laplacian --------------------------------------------------------------------------------------

// Standard (Koshizuka & Oka 1996): a_ij = 2d w_ij / (lambda0 n0).
//
// Higher order, HL (Khayyer & Gotoh 2010, Appl. Ocean Res. 32): a_ij = k(r) / n0 with
//   k(r) = w''(r) + (d - 3) w'(r) / r.
// Derivation: HL is the divergence of the kernel-gradient form of the pair term,
//   <lap phi>_i = (1/n0) sum_j div grad(phi_ij w_ij)
//               = (1/n0) sum_j [ phi_ij lap w + 2 grad phi_ij . grad w + w lap phi_ij ],
// with the radial Laplacian lap w = w'' + (d - 1) w'/r, lap phi_ij dropped, and the pair closure
// grad phi_ij . grad w = -phi_ij w'/r (phi_ij varies along the pair at the rate phi_ij / r; the
// sign of this cross term is the one that reproduces the published 2D coefficient). The sum is
//   phi_ij [w'' + (d - 1) w'/r - 2 w'/r] = phi_ij [w'' + (d - 3) w'/r].
// For Koshizuka-Oka (w' = -re/r^2, w'' = 2 re/r^3) this is (5 - d) re / r^3: 3 re/r^3 in 2D
// (Khayyer & Gotoh 2010) and then, with no further choice, 2 re/r^3 in 3D, the coefficient of
// Khayyer & Gotoh 2012 as implemented in OpenMps and VoxarMPS (method.md §1.2). The same k is used
// for the Lee kernel. (The "w'' + w'/r" of an earlier method.md draft is lap w alone, 3x too small.)
// HL is not normalised: on the ideal lattice it returns kappa * lap phi for quadratic phi, with the
// truncation constant kappa of lattice_laplacian_constant (2.126 for 2D Koshizuka-Oka at
// re = 2.1 l0; continuum limit 2 + S_d re^(d+1) w'(re)/(2d n0) = 1.5 in 2D, 1 in 3D for
// Koshizuka-Oka). It is reported, not rescaled (docs/operators.md).
template <int Dim>
Real laplacian_pair_coefficient(LaplacianForm form, const Weight& w, Real r, Real n0, Real lambda0) {
  if (r >= w.re || !(r > 0)) return 0;
  if (form == LaplacianForm::Standard) return 2 * Dim * w.value(r) / (lambda0 * n0);
  return (w.second_derivative(r) + (Dim - 3) * w.derivative(r) / r) / n0;
}

template <int Dim>
Real lattice_laplacian_constant(LaplacianForm form, Real l0, const Weight& w) {
  const ReferenceDensity ref = lattice_reference_density<Dim>(l0, w);
  const int m = static_cast<int>(std::ceil(w.re / l0));
  Real sum = 0;
  std::array<int, Dim> o{};
  o.fill(-m);
  while (true) {
    Real r2 = 0;
    for (int a = 0; a < Dim; ++a) r2 += Real(o[static_cast<std::size_t>(a)]) * o[static_cast<std::size_t>(a)];
    r2 *= l0 * l0;
    sum += r2 * laplacian_pair_coefficient<Dim>(form, w, std::sqrt(r2), ref.n0, ref.lambda0);
    int a = 0;
    for (; a < Dim; ++a) {
      auto& oa = o[static_cast<std::size_t>(a)];
      if (++oa <= m) break;
      oa = -m;
    }
    if (a == Dim) break;
  }
  return sum / (2 * Dim);
}

template <int Dim>
void laplacian(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0, Real lambda0,
               LaplacianForm form, std::span<const Real> phi, Range targets, std::span<Real> out) {
  check_sizes<Dim>("laplacian", x, nl, targets, std::min(phi.size(), out.size()));
  for_each_index(targets, [&](Index i) {
    Real s = 0;
    for (const Index j : nl[i]) {
      const Real r = nl.separation<Dim>(x[i], x[j]).norm();
      s += laplacian_pair_coefficient<Dim>(form, w, r, n0, lambda0) * (phi[j] - phi[i]);
    }
    out[i] = s;
  });
}

template <int Dim>
void laplacian(std::span<const Vec<Dim>> x, const NeighborList& nl, const Weight& w, Real n0, Real lambda0,
               LaplacianForm form, std::span<const Vec<Dim>> u, Range targets, std::span<Vec<Dim>> out) {
  check_sizes<Dim>("laplacian", x, nl, targets, std::min(u.size(), out.size()));
  for_each_index(targets, [&](Index i) {
    Vec<Dim> s = Vec<Dim>::Zero();
    for (const Index j : nl[i]) {
      const Real r = nl.separation<Dim>(x[i], x[j]).norm();
      s += laplacian_pair_coefficient<Dim>(form, w, r, n0, lambda0) * (u[j] - u[i]);
    }
    out[i] = s;
  });
}

// ---- explicit instantiations ------------------------------------------------------------------------

#define MPSFSI_INSTANTIATE_OPERATORS(D)                                                                       \
  template ReferenceDensity lattice_reference_density<D>(Real, const Weight&);                                \
  template ReferenceDensity particle_reference_density<D>(std::span<const Vec<D>>, const NeighborList&, Index, \
                                                          const Weight&);                                     \
  template void number_density<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Range,         \
                                  std::span<Real>);                                                           \
  template void neighbor_count<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Range,         \
                                  std::span<Real>);                                                           \
  template void gradient<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Real,                \
                            std::span<const Real>, GradientForm, Range, std::span<Vec<D>>);                   \
  template void corrective_matrix<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Real, Real, \
                                     Range, std::span<Mat<D>>, std::span<std::uint8_t>);                      \
  template void corrected_gradient<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Real,      \
                                      std::span<const Mat<D>>, std::span<const Real>, Range,                  \
                                      std::span<Vec<D>>);                                                     \
  template void divergence<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Real,              \
                              std::span<const Vec<D>>, Range, std::span<Real>);                               \
  template void corrected_divergence<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Real,    \
                                        std::span<const Mat<D>>, std::span<const Vec<D>>, Range,              \
                                        std::span<Real>);                                                     \
  template Real laplacian_pair_coefficient<D>(LaplacianForm, const Weight&, Real, Real, Real);                \
  template Real lattice_laplacian_constant<D>(LaplacianForm, Real, const Weight&);                            \
  template void laplacian<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Real, Real,         \
                             LaplacianForm, std::span<const Real>, Range, std::span<Real>);                   \
  template void laplacian<D>(std::span<const Vec<D>>, const NeighborList&, const Weight&, Real, Real,         \
                             LaplacianForm, std::span<const Vec<D>>, Range, std::span<Vec<D>>);

MPSFSI_INSTANTIATE_OPERATORS(2)
MPSFSI_INSTANTIATE_OPERATORS(3)

#undef MPSFSI_INSTANTIATE_OPERATORS

}  // namespace mpsfsi
