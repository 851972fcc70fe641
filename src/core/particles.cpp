// SPDX-License-Identifier: MIT
#include "core/particles.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace mpsfsi {

template <int Dim>
ParticleSystem<Dim>::ParticleSystem() {
  position = fields_.add<VecD>({"position", "m", false, true, "particle position x"}, VecD::Zero());
  velocity = fields_.add<VecD>({"velocity", "m/s", true, true, "particle velocity u"}, VecD::Zero());
  pressure = fields_.add<Real>({"pressure", "Pa", true, true, "pressure p"}, 0.0);
  number_density = fields_.add<Real>(
      {"number_density", "1", true, true, "MPS particle number density n = sum_j w(r_ij)"}, 0.0);
  kind = fields_.add<Kind>({"kind", "1", true, true, "0 fluid, 1 solid, 2 wall, 3 dummy"}, Kind::Fluid);
  body = fields_.add<std::int32_t>({"body", "1", true, true, "index of the scene body"}, 0);
  id = fields_.add<std::int32_t>({"id", "1", true, true, "stable particle id"}, 0);
}

template <int Dim>
void ParticleSystem<Dim>::add_particles(Kind k, std::span<const VecD> positions, std::int32_t body_id) {
  const std::size_t first = fields_.size();
  fields_.append_default(positions.size());
  auto x = fields_[position];
  auto kd = fields_[kind];
  auto b = fields_[body];
  auto ident = fields_[id];
  for (std::size_t n = 0; n < positions.size(); ++n) {
    x[first + n] = positions[n];
    kd[first + n] = k;
    b[first + n] = body_id;
    ident[first + n] = next_id_++;
  }
  update_ranges();
}

template <int Dim>
std::vector<Index> ParticleSystem<Dim>::sort_by_kind(std::span<const std::uint64_t> key) {
  const Index n = size();
  if (!key.empty() && key.size() != n) throw std::logic_error("sort key length differs from particle count");
  std::vector<Index> perm(n);
  std::iota(perm.begin(), perm.end(), Index{0});
  const auto kd = fields_[kind];
  if (key.empty()) {
    std::stable_sort(perm.begin(), perm.end(), [&](Index a, Index b) { return kd[a] < kd[b]; });
  } else {
    std::stable_sort(perm.begin(), perm.end(), [&](Index a, Index b) {
      return kd[a] != kd[b] ? kd[a] < kd[b] : key[a] < key[b];
    });
  }
  fields_.permute(perm);
  update_ranges();
  return perm;
}

template <int Dim>
void ParticleSystem<Dim>::reorder(std::span<const Index> perm) {
  fields_.permute(perm);
  update_ranges();
  if (!ranges_valid()) throw std::logic_error("reorder() broke the contiguity of particle kinds");
}

template <int Dim>
void ParticleSystem<Dim>::update_ranges() {
  // Ranges are computed assuming sorted kinds; ranges_valid() tells whether they are.
  const auto kd = fields_[kind];
  std::array<Index, kKindCount> counts{};
  for (Kind k : kd) ++counts[static_cast<std::size_t>(k)];
  Index start = 0;
  for (std::size_t k = 0; k < kKindCount; ++k) {
    ranges_[k] = Range{start, start + counts[k]};
    start += counts[k];
  }
}

template <int Dim>
void ParticleSystem<Dim>::restore_next_id() {
  std::int32_t next = 0;
  for (std::int32_t i : fields_[id]) next = std::max(next, i + 1);
  next_id_ = next;
}

template <int Dim>
bool ParticleSystem<Dim>::ranges_valid() const {
  const auto kd = fields_[kind];
  for (std::size_t k = 0; k < kKindCount; ++k)
    for (Index i = ranges_[k].begin; i < ranges_[k].end; ++i)
      if (static_cast<std::size_t>(kd[i]) != k) return false;
  return true;
}

namespace {
std::uint64_t spread_bits(std::uint64_t v, int dim) {
  // Interleave the low bits of v with (dim-1) zero bits between them.
  std::uint64_t out = 0;
  const int bits = dim == 2 ? 32 : 21;
  for (int b = 0; b < bits; ++b) out |= ((v >> b) & 1ULL) << (b * dim);
  return out;
}
}  // namespace

template <int Dim>
std::uint64_t morton_key(const Vec<Dim>& x, const Vec<Dim>& origin, Real cell) {
  std::uint64_t key = 0;
  const std::uint64_t max_cell = Dim == 2 ? 0xFFFFFFFFULL : 0x1FFFFFULL;
  for (int d = 0; d < Dim; ++d) {
    const Real c = std::floor((x[d] - origin[d]) / cell);
    const std::uint64_t ci = c <= 0 ? 0 : std::min<std::uint64_t>(static_cast<std::uint64_t>(c), max_cell);
    key |= spread_bits(ci, Dim) << d;
  }
  return key;
}

template class ParticleSystem<2>;
template class ParticleSystem<3>;
template std::uint64_t morton_key<2>(const Vec<2>&, const Vec<2>&, Real);
template std::uint64_t morton_key<3>(const Vec<3>&, const Vec<3>&, Real);

}  // namespace mpsfsi
