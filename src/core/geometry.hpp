// SPDX-License-Identifier: MIT
// Geometry fill: particles on the square (2D) / cubic (3D) lattice of spacing l0.
//
// Lattice convention: every fill uses the global lattice x = (k + 1/2) l0 (k integer, per axis), so
// bodies filled separately line up, and a box [min, max] whose faces lie on multiples of l0 holds
// exactly (max - min)/l0 particles per axis, each at l0/2 from the faces.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

namespace mpsfsi {

/// Lattice indices k with (k + 1/2) l0 in [lo, hi), as (first, last); empty when last < first.
inline std::pair<long long, long long> lattice_index_range(Real lo, Real hi, Real l0) {
  // Small tolerance so that faces on exact multiples of l0 behave as intended despite rounding.
  const Real eps = 1e-9;
  const auto first = static_cast<long long>(std::ceil(lo / l0 - 0.5 - eps));
  const auto last = static_cast<long long>(std::ceil(hi / l0 - 0.5 - eps)) - 1;
  return {first, last};
}

/// The lattice coordinate (k + 1/2) l0.
inline Real lattice_coordinate(long long k, Real l0) { return (static_cast<Real>(k) + 0.5) * l0; }

/// Lattice points inside the box min <= x < max (componentwise).
template <int Dim>
std::vector<Vec<Dim>> fill_box(const Vec<Dim>& min, const Vec<Dim>& max, Real l0);

/// 2D: lattice points strictly inside a closed polygon (vertices in order, either orientation;
/// the closing edge is implicit). 3D: the polygon in the x-y plane extruded over z in [z_min, z_max).
template <int Dim>
std::vector<Vec<Dim>> fill_polygon(std::span<const Vec<2>> vertices, Real l0, Real z_min = 0, Real z_max = 0);

/// A symmetric wedge of two flat panels (2D; in 3D extruded over z in [z_min, z_max)), keel down:
/// the bottom (wetted) surface is y = keel_y + |x - keel_x| tan(beta) for |x - keel_x| <= half_span,
/// beta the deadrise angle [rad]. Each panel is a sheared lattice that follows its slope: columns at
/// x = keel_x +- (i + 1/2) l0 cos(beta) (i = 0 .. round(half_span / (l0 cos beta)) - 1), so that
/// neighbours along the panel are l0 apart, and rows at normal distance (j + 1/2) l0 from the bottom
/// surface (j = 0 .. round(thickness / l0) - 1), i.e. vertically (j + 1/2) l0 / cos(beta) above it.
/// Every particle has the area l0^2 (l0 cos(beta) x l0 / cos(beta)), the normal thickness is
/// rows x l0 and the two panels meet at the keel without gap or overlap.
/// right_panel_only: only the panel at x > keel_x (the half of a symmetric scene).
template <int Dim>
std::vector<Vec<Dim>> fill_wedge(const Vec<2>& keel, Real deadrise_rad, Real half_span, Real thickness, Real l0,
                                 Real z_min = 0, Real z_max = 0, bool right_panel_only = false);

/// Layers of a rigid boundary, sorted by depth: the first `wall_layers` lattice layers behind the
/// fluid-facing surface are wall particles (PPE unknowns), the next `dummy_layers` are dummies.
template <int Dim>
struct BoundaryLayers {
  std::vector<Vec<Dim>> wall;
  std::vector<Vec<Dim>> dummy;
};

/// A rectangular tank whose inner (fluid-facing) box is [inner_min, inner_max]: layers are laid
/// outside the inner box (corners included, Chebyshev distance), up to inner_max along the last
/// axis when open_top, all round otherwise. No layers along the axes flagged in `through` (the
/// periodic axes of the domain: the tank continues through them).
template <int Dim>
BoundaryLayers<Dim> tank_layers(const Vec<Dim>& inner_min, const Vec<Dim>& inner_max, Real l0, int wall_layers,
                                int dummy_layers, bool open_top, std::array<bool, 3> through = {});

/// A rigid polygonal body (2D) or extruded polygon (3D): lattice points inside it; those within
/// wall_layers*l0 of its outline are wall particles, the rest dummies.
template <int Dim>
BoundaryLayers<Dim> polygon_layers(std::span<const Vec<2>> vertices, Real l0, int wall_layers, Real z_min = 0,
                                   Real z_max = 0);

/// A circular cylinder or a sphere. In 2D both are the disk of the radius about the centre's x-y
/// (a cylinder seen along its axis, z). In 3D a cylinder's axis is parallel to coordinate axis
/// `axis` (0 x, 1 y, 2 z), centred on `center`, `length` long, with flat ends.
struct RoundShape {
  enum class Type { Cylinder, Sphere };
  Type type = Type::Cylinder;
  Vec<3> center = Vec<3>::Zero();
  Real radius = 0;
  int axis = 2;     ///< 3D cylinder only
  Real length = 0;  ///< 3D cylinder only
  /// Negative inside, positive outside. Exact inside; outside a cylinder, next to its rim, it is
  /// the larger of the distances to the mantle and to the end plane (less than the true distance).
  [[nodiscard]] Real signed_distance(const Vec<3>& p, int dim) const;
  /// Axis-aligned bounding box.
  [[nodiscard]] std::pair<Vec<3>, Vec<3>> bounds() const;
};

/// Lattice points strictly inside the round shape.
template <int Dim>
std::vector<Vec<Dim>> fill_round(const RoundShape& shape, Real l0);

/// A rigid round body: lattice points inside; those within wall_layers*l0 of its surface are wall
/// particles, the rest dummies.
template <int Dim>
BoundaryLayers<Dim> round_layers(const RoundShape& shape, Real l0, int wall_layers);

/// Signed distance from p to a closed polygon outline: negative inside, positive outside.
Real polygon_signed_distance(std::span<const Vec<2>> vertices, const Vec<2>& p);

/// True when the polygon has >= 3 vertices, non-zero area and no two non-adjacent edges intersect.
bool polygon_is_simple(std::span<const Vec<2>> vertices);

}  // namespace mpsfsi
