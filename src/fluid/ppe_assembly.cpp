// SPDX-License-Identifier: MIT
#include "fluid/ppe_assembly.hpp"

#include "core/parallel.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpsfsi {

template <int Dim>
void assemble_ppe(std::span<const Vec<Dim>> x, const NeighborList& nl, std::span<const PpeRole> roles,
                  std::span<const Real> source, std::span<const Real> dirichlet_pressure,
                  const PpeMatrixTerms<Dim>& terms, PpeSystem& out) {
  const Index n = static_cast<Index>(x.size());
  if (nl.size() != n || roles.size() != n || source.size() != n ||
      (!dirichlet_pressure.empty() && dirichlet_pressure.size() != n))
    throw std::invalid_argument("assemble_ppe: neighbour list, roles, source and Dirichlet values must have one entry per particle (" +
                                std::to_string(n) + ")");
  if (nl.radius < terms.weight.re)
    throw std::invalid_argument("assemble_ppe: neighbour list radius is smaller than the Laplacian radius");

  // Unknown numbering in particle order (so columns come out ascending with the sorted lists).
  out.row_of_particle.assign(n, PpeSystem::kNoRow);
  out.particle_of_row.clear();
  for (Index i = 0; i < n; ++i)
    if (is_ppe_unknown(roles[i])) {
      out.row_of_particle[i] = static_cast<Index>(out.particle_of_row.size());
      out.particle_of_row.push_back(i);
    }
  const Index rows = static_cast<Index>(out.particle_of_row.size());
  const Real re2 = terms.weight.re * terms.weight.re;

  // Count pass: 1 (diagonal) + unknown neighbours inside re.
  std::vector<int> row_start(static_cast<std::size_t>(rows) + 1, 0);
  for_each_index(0, rows, [&](Index k) {
    const Index i = out.particle_of_row[k];
    int c = 1;
    for (const Index j : nl[i])
      if (is_ppe_unknown(roles[j]) && nl.separation<Dim>(x[i], x[j]).squaredNorm() < re2) ++c;
    row_start[k + 1] = c;
  });
  for (Index k = 0; k < rows; ++k) row_start[k + 1] += row_start[k];
  const int nnz = row_start[rows];

  auto& A = out.matrix;
  A.resize(rows, rows);
  A.resizeNonZeros(nnz);
  std::copy(row_start.begin(), row_start.end(), A.outerIndexPtr());
  int* col = A.innerIndexPtr();
  Real* val = A.valuePtr();
  out.rhs.resize(rows);

  // Fill pass: row k writes entries [row_start[k], row_start[k+1]) and rhs[k] only.
  for_each_index(0, rows, [&](Index k) {
    const Index i = out.particle_of_row[k];
    int pos = row_start[k];
    int diag_pos = -1;
    Real diag = terms.diagonal_shift;
    Real b = -source[i];
    for (const Index j : nl[i]) {
      if (diag_pos < 0 && j > i) {
        diag_pos = pos++;
        col[diag_pos] = static_cast<int>(k);
      }
      const Vec<Dim> rij = nl.separation<Dim>(x[i], x[j]);
      const Real r2 = rij.squaredNorm();
      if (r2 >= re2) continue;
      const Real a = laplacian_pair_coefficient<Dim>(terms.form, terms.weight, std::sqrt(r2), terms.n0, terms.lambda0);
      const PpeRole rj = roles[j];
      if (is_ppe_unknown(rj)) {
        diag += a;
        col[pos] = static_cast<int>(out.row_of_particle[j]);
        val[pos] = -a;
        ++pos;
      } else if (rj == PpeRole::Excluded) {
        b += a * terms.density_kg_m3 * terms.gravity.dot(rij);  // a_ij (p_j - p_i), p_j - p_i hydrostatic
      } else {
        diag += a;
        if (!dirichlet_pressure.empty()) b += a * dirichlet_pressure[j];
      }
    }
    if (diag_pos < 0) {
      diag_pos = pos++;
      col[diag_pos] = static_cast<int>(k);
    }
    val[diag_pos] = diag;
    out.rhs[k] = b;
  });
}

template void assemble_ppe<2>(std::span<const Vec<2>>, const NeighborList&, std::span<const PpeRole>,
                              std::span<const Real>, std::span<const Real>, const PpeMatrixTerms<2>&, PpeSystem&);
template void assemble_ppe<3>(std::span<const Vec<3>>, const NeighborList&, std::span<const PpeRole>,
                              std::span<const Real>, std::span<const Real>, const PpeMatrixTerms<3>&, PpeSystem&);

}  // namespace mpsfsi
