// SPDX-License-Identifier: MIT
// Cell-linked-list neighbour search (the uniform grid of Koshizuka & Oka 1996, "bucket" search):
// space is cut into cells of edge h >= radius, particles are counting-sorted by cell, and the
// neighbours of a particle are found among the 3^Dim cells around its own.
#pragma once

#include "core/neighbor_list.hpp"
#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mpsfsi {

/// Fixed-radius search on a uniform grid.
///
/// build() is O(N) (plus the output): bounding box, one counting sort of the particles into cells,
/// then a parallel count pass, a prefix sum and a parallel fill pass over the particles in cell
/// order; each particle writes only its own CSR row, which is then sorted. All buffers are kept
/// between rebuilds, so a time loop with a fixed N does not reallocate.
///
/// The grid is dense (one bucket per cell) while it has at most max(2 N, 4096) cells; otherwise
/// (few points over a huge range) cells are hashed into 2^k >= 2 N buckets, so memory stays O(N).
/// Cells are at least radius (1 + 1e-6) wide so that rounding in the cell index can never put two
/// particles closer than the radius more than one cell apart; the exact test |x_j - x_i|^2 < r^2 is
/// the same expression the brute-force reference evaluates.
template <int Dim>
class CellListSearch final : public NeighborSearch<Dim> {
 public:
  /// all j != i with |x_j - x_i| < radius, rows sorted. Throws std::invalid_argument for a negative
  /// or non-finite radius and std::domain_error for a non-finite position.
  void build(std::span<const Vec<Dim>> points, Real radius, NeighborList& out) override;
  /// all j with |x_j - q| < radius (any radius, any q), sorted ascending.
  void query(const Vec<Dim>& q, Real radius, std::vector<Index>& out) const override;
  /// Periodic axes (core/periodic_axes.hpp): build() then also lists, for each point, the points
  /// whose nearest image lies within the radius. It adds the images of the points within the
  /// radius of a periodic face to the grid, searches as for open axes and maps each image back to
  /// its point. Needs P >= 2 radius along every periodic axis (else std::invalid_argument), so that
  /// no point has two images, or its own, within reach.
  void set_periodic(const PeriodicAxes& axes) override { periodic_ = axes; }
  [[nodiscard]] const char* name() const override { return "cell_list"; }

  /// Edge of one grid cell [m] of the last build (>= radius).
  [[nodiscard]] Real cell_size() const { return cell_size_; }
  /// Number of buckets (cells of the dense grid, or hash buckets) of the last build.
  [[nodiscard]] std::size_t bucket_count() const { return bucket_count_; }
  /// True when the last build used the hashed grid (sparse points over a large range).
  [[nodiscard]] bool hashed() const { return hashed_; }

 private:
  using Cell = std::array<std::int32_t, Dim>;  ///< integer cell coordinates (< 2^26 per direction)
  static constexpr int kMaxRanges = Dim == 2 ? 9 : 27;
  struct CandidateRanges {
    int size = 0;
    std::array<Index, kMaxRanges> begin{};
    std::array<Index, kMaxRanges> end{};
  };

  using Coords = std::array<const Real*, Dim>;  ///< the coordinate arrays of the sorted points
  [[nodiscard]] Coords coords() const;
  [[nodiscard]] static Vec<Dim> point(const Coords& c, Index k);
  /// Unclamped cell coordinate of x along direction d, as a (floored) real number.
  [[nodiscard]] Real cell_coordinate(const Vec<Dim>& x, int d) const;
  /// Cell of a point inside the bounding box of the last build.
  [[nodiscard]] Cell cell_of(const Vec<Dim>& x) const;
  [[nodiscard]] std::uint32_t bucket_of(const Cell& c) const;
  /// Sorted-index ranges that hold every particle of the 3^Dim cells around cell `c`.
  void candidate_ranges(const Cell& c, CandidateRanges& r) const;
  template <bool Fill>
  void scan_chunk(Index chunk, Real r2, NeighborList& out) const;
  /// The search of the open axes over `points` (build() and query() add the periodic images).
  void build_points(std::span<const Vec<Dim>> points, Real radius, NeighborList& out);
  void query_points(const Vec<Dim>& q, Real radius, std::vector<Index>& out) const;

  PeriodicAxes periodic_;
  Index originals_ = 0;                    ///< points of the last build before the periodic images
  std::vector<Vec<Dim>> extended_;         ///< wrapped points, then their images
  std::vector<Index> image_source_;        ///< point of each image
  NeighborList extended_list_;

  // grid of the last build
  Index n_ = 0;
  Vec<Dim> origin_ = Vec<Dim>::Zero();
  Real cell_size_ = 0;
  Real inv_half_cell_ = 0;  ///< 2 / cell_size_: the cell coordinate is (x/2 - origin/2) * this
  std::array<std::int64_t, Dim> cells_{};  ///< cells per direction
  bool hashed_ = false;
  std::size_t bucket_count_ = 0;

  // buffers kept between rebuilds
  std::vector<Vec<Dim>> chunk_lo_, chunk_hi_;
  std::vector<std::uint8_t> chunk_finite_;
  std::vector<Cell> cell_;                 ///< cell of particle i (input order)
  std::vector<std::uint32_t> bucket_;      ///< bucket of particle i (input order)
  std::vector<Index> bucket_start_;        ///< CSR of sorted particles per bucket, size buckets + 1
  std::vector<Index> cursor_;              ///< scratch for the counting sort
  std::vector<Index> order_;               ///< sorted position k -> input index
  std::array<std::vector<Real>, Dim> sorted_coord_;  ///< positions in cell order, one array per direction
  std::vector<Cell> sorted_cell_;          ///< cells in cell order
};

extern template class CellListSearch<2>;
extern template class CellListSearch<3>;

}  // namespace mpsfsi
