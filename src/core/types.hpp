// SPDX-License-Identifier: MIT
// Basic numeric types shared by every part of mpsfsi.
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mpsfsi {

/// Floating-point type of every physical quantity (SI units throughout).
using Real = double;

/// Index of a particle in the container. 32 bits hold 4e9 particles and halve neighbour-list memory.
using Index = std::uint32_t;

template <int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<Real, Dim, Dim>;

/// Particle kind. The numeric order is the storage order: particles of one kind occupy one
/// contiguous index range, fluid first, then solid, wall and dummy.
enum class Kind : std::uint8_t {
  Fluid = 0,  ///< incompressible fluid, moved by the fluid step
  Solid = 1,  ///< elastic (or prescribed rigid) structure
  Wall = 2,   ///< rigid wall layer: a PPE unknown, carries wall pressure
  Dummy = 3,  ///< ghost layers behind walls: count in number density only
};
inline constexpr int kKindCount = 4;

constexpr std::string_view kind_name(Kind k) {
  switch (k) {
    case Kind::Fluid: return "fluid";
    case Kind::Solid: return "solid";
    case Kind::Wall: return "wall";
    case Kind::Dummy: return "dummy";
  }
  return "unknown";
}

/// Half-open index range [begin, end).
struct Range {
  Index begin = 0;
  Index end = 0;
  [[nodiscard]] constexpr Index size() const { return end - begin; }
  [[nodiscard]] constexpr bool empty() const { return end == begin; }
  [[nodiscard]] constexpr bool contains(Index i) const { return i >= begin && i < end; }
};

}  // namespace mpsfsi
