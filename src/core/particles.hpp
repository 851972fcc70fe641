// SPDX-License-Identifier: MIT
// The one particle container of mpsfsi: fluid, solid, wall and dummy particles in structure-of-
// arrays fields, each kind in one contiguous index range (fluid, solid, wall, dummy).
#pragma once

#include "core/fields.hpp"
#include "core/types.hpp"

#include <array>
#include <span>
#include <vector>

namespace mpsfsi {

template <int Dim>
class ParticleSystem {
 public:
  using VecD = Vec<Dim>;
  static constexpr int dimension = Dim;

  ParticleSystem();

  // Core fields present in every scene. Models register more through fields().
  FieldHandle<VecD> position;         ///< x [m]
  FieldHandle<VecD> velocity;         ///< u [m/s]
  FieldHandle<Real> pressure;         ///< p [Pa]
  FieldHandle<Real> number_density;   ///< n [1], MPS particle number density
  FieldHandle<Kind> kind;             ///< particle kind (fluid, solid, wall, dummy)
  FieldHandle<std::int32_t> body;     ///< body / material id: index of the scene body that made it
  FieldHandle<std::int32_t> id;       ///< stable particle id, unchanged by reordering

  [[nodiscard]] FieldRegistry& fields() { return fields_; }
  [[nodiscard]] const FieldRegistry& fields() const { return fields_; }

  template <class T>
  [[nodiscard]] std::span<T> operator[](FieldHandle<T> h) {
    return fields_[h];
  }
  template <class T>
  [[nodiscard]] std::span<const T> operator[](FieldHandle<T> h) const {
    return fields_[h];
  }

  [[nodiscard]] Index size() const { return static_cast<Index>(fields_.size()); }

  /// Append particles of one kind at the given positions (velocity zero, pressure zero). Call
  /// sort_by_kind() (or finalize()) after all additions so that kind ranges are contiguous.
  void add_particles(Kind k, std::span<const VecD> positions, std::int32_t body_id);

  /// Stable sort by kind so that each kind occupies one contiguous range; within a kind the
  /// order is by `key` when given (e.g. a Morton/cell code), else the current order is kept.
  /// Every registered field is permuted consistently. Returns the permutation used
  /// (new index -> old index).
  std::vector<Index> sort_by_kind(std::span<const std::uint64_t> key = {});

  /// Reorder every field by an explicit permutation (new index -> old index). The caller must
  /// keep kinds contiguous; this is checked.
  void reorder(std::span<const Index> perm);

  /// Index range of one kind (valid after sort_by_kind()).
  [[nodiscard]] Range range(Kind k) const { return ranges_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] Index count(Kind k) const { return range(k).size(); }

  /// After the id field was overwritten wholesale (checkpoint restore): new particles continue
  /// numbering after the largest id present.
  void restore_next_id();

  /// True when the kind field is sorted and the cached ranges match it.
  [[nodiscard]] bool ranges_valid() const;

 private:
  void update_ranges();

  FieldRegistry fields_;
  std::array<Range, kKindCount> ranges_{};
  std::int32_t next_id_ = 0;
};

/// Morton (Z-order) key of a position on a grid of the given cell size, for locality sorting.
template <int Dim>
std::uint64_t morton_key(const Vec<Dim>& x, const Vec<Dim>& origin, Real cell);

extern template class ParticleSystem<2>;
extern template class ParticleSystem<3>;

}  // namespace mpsfsi
