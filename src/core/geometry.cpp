// SPDX-License-Identifier: MIT
#include "core/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpsfsi {

namespace {

void check_spacing(Real l0) {
  if (!(l0 > 0) || !std::isfinite(l0)) throw std::invalid_argument("particle spacing l0 must be > 0");
}

/// Call fn(point) for every lattice point in the box [lo, hi).
template <int Dim, class Fn>
void for_each_lattice_point(const Vec<Dim>& lo, const Vec<Dim>& hi, Real l0, Fn&& fn) {
  std::array<std::pair<long long, long long>, 3> r{};
  for (int d = 0; d < Dim; ++d) r[d] = lattice_index_range(lo[d], hi[d], l0);
  for (int d = Dim; d < 3; ++d) r[d] = {0, 0};
  Vec<Dim> p;
  for (long long k2 = r[2].first; k2 <= r[2].second; ++k2)
    for (long long k1 = r[1].first; k1 <= r[1].second; ++k1)
      for (long long k0 = r[0].first; k0 <= r[0].second; ++k0) {
        p[0] = lattice_coordinate(k0, l0);
        p[1] = lattice_coordinate(k1, l0);
        if constexpr (Dim == 3) p[2] = lattice_coordinate(k2, l0);
        fn(p);
      }
}

bool point_in_polygon(std::span<const Vec<2>> v, const Vec<2>& p) {
  // Even-odd rule by ray casting along +x.
  bool inside = false;
  const std::size_t n = v.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2>& a = v[i];
    const Vec<2>& b = v[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const Real x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

Real segment_distance(const Vec<2>& a, const Vec<2>& b, const Vec<2>& p) {
  const Vec<2> ab = b - a;
  const Real len2 = ab.squaredNorm();
  const Real t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

void polygon_bounds(std::span<const Vec<2>> v, Vec<2>& lo, Vec<2>& hi) {
  lo = Vec<2>::Constant(std::numeric_limits<Real>::infinity());
  hi = -lo;
  for (const auto& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

Real cross(const Vec<2>& a, const Vec<2>& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_intersect(const Vec<2>& p1, const Vec<2>& p2, const Vec<2>& q1, const Vec<2>& q2) {
  const Real d1 = cross(q2 - q1, p1 - q1), d2 = cross(q2 - q1, p2 - q1);
  const Real d3 = cross(p2 - p1, q1 - p1), d4 = cross(p2 - p1, q2 - p1);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

}  // namespace

template <int Dim>
std::vector<Vec<Dim>> fill_box(const Vec<Dim>& min, const Vec<Dim>& max, Real l0) {
  check_spacing(l0);
  std::vector<Vec<Dim>> out;
  for_each_lattice_point<Dim>(min, max, l0, [&](const Vec<Dim>& p) { out.push_back(p); });
  return out;
}

Real polygon_signed_distance(std::span<const Vec<2>> v, const Vec<2>& p) {
  Real d = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) d = std::min(d, segment_distance(v[j], v[i], p));
  return point_in_polygon(v, p) ? -d : d;
}

bool polygon_is_simple(std::span<const Vec<2>> v) {
  const std::size_t n = v.size();
  if (n < 3) return false;
  Real area2 = 0;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) area2 += cross(v[j], v[i]);
  if (std::abs(area2) <= 0) return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = i + 1; k < n; ++k) {
      const bool adjacent = k == i + 1 || (i == 0 && k == n - 1);
      if (adjacent) continue;
      if (segments_intersect(v[i], v[(i + 1) % n], v[k], v[(k + 1) % n])) return false;
    }
  return true;
}

template <int Dim>
std::vector<Vec<Dim>> fill_polygon(std::span<const Vec<2>> vertices, Real l0, Real z_min, Real z_max) {
  check_spacing(l0);
  if (vertices.size() < 3) throw std::invalid_argument("a polygon needs at least 3 vertices");
  Vec<2> lo2, hi2;
  polygon_bounds(vertices, lo2, hi2);
  Vec<Dim> lo, hi;
  lo.template head<2>() = lo2;
  hi.template head<2>() = hi2;
  if constexpr (Dim == 3) {
    lo[2] = z_min;
    hi[2] = z_max;
  }
  std::vector<Vec<Dim>> out;
  for_each_lattice_point<Dim>(lo, hi, l0, [&](const Vec<Dim>& p) {
    // Strictly inside: points on the outline (possible on slanted edges) are left out.
    if (polygon_signed_distance(vertices, p.template head<2>()) < -1e-9 * l0) out.push_back(p);
  });
  return out;
}

template <int Dim>
std::vector<Vec<Dim>> fill_wedge(const Vec<2>& keel, Real deadrise_rad, Real half_span, Real thickness, Real l0,
                                 Real z_min, Real z_max, bool right_panel_only) {
  check_spacing(l0);
  if (!(deadrise_rad >= 0 && deadrise_rad < 1.5)) throw std::invalid_argument("wedge deadrise must be in [0, 86) degrees");
  const Real c = std::cos(deadrise_rad), t = std::tan(deadrise_rad);
  const auto columns = static_cast<long>(std::lround(half_span / (l0 * c)));
  const auto rows = static_cast<long>(std::lround(thickness / l0));
  if (columns < 1 || rows < 1) throw std::invalid_argument("wedge narrower or thinner than one particle spacing");
  std::vector<Real> zs{0};
  if constexpr (Dim == 3) {
    zs.clear();
    for (long k = static_cast<long>(std::ceil(z_min / l0 - 0.5)); (k + 0.5) * l0 < z_max; ++k) zs.push_back((k + 0.5) * l0);
  }
  std::vector<Vec<Dim>> out;
  for (const Real z : zs)
    for (int side : {-1, 1})
      for (long i = 0; i < columns && !(right_panel_only && side < 0); ++i) {
        const Real dx = (static_cast<Real>(i) + 0.5) * l0 * c;
        for (long j = 0; j < rows; ++j) {
          Vec<Dim> p;
          p[0] = keel.x() + side * dx;
          p[1] = keel.y() + dx * t + (static_cast<Real>(j) + 0.5) * l0 / c;
          if constexpr (Dim == 3) p[2] = z;
          out.push_back(p);
        }
      }
  return out;
}

template <int Dim>
BoundaryLayers<Dim> tank_layers(const Vec<Dim>& inner_min, const Vec<Dim>& inner_max, Real l0, int wall_layers,
                                int dummy_layers, bool open_top, std::array<bool, 3> through) {
  check_spacing(l0);
  if (wall_layers < 0 || dummy_layers < 0) throw std::invalid_argument("layer counts must be >= 0");
  const int layers = wall_layers + dummy_layers;
  // Per axis: the global lattice coordinates inside the inner box (layer 0, where the fluid fill
  // lies too), then `layers` more lattice coordinates beyond each end (layer 1, 2, ...). Every
  // particle stays on the one global lattice, so the nearest fluid-wall distance is always l0; a
  // face that does not fall on a lattice face (e.g. 1.61 m at l0 = 4 mm, 402.5 l0) is thereby
  // snapped to the nearest lattice face at or inside it (the wall row's centre is l0/2 behind the
  // effective face). Each face gets its full set of layers.
  struct Coordinate {
    Real x;
    int layer;
  };
  std::array<std::vector<Coordinate>, 3> axis;
  for (int d = 0; d < Dim; ++d) {
    auto& c = axis[static_cast<std::size_t>(d)];
    const auto [first, last] = lattice_index_range(inner_min[d], inner_max[d], l0);
    const bool walls = !through[static_cast<std::size_t>(d)];
    for (int k = layers; k >= 1 && walls; --k) c.push_back({lattice_coordinate(first - k, l0), k});
    for (long long k = first; k <= last; ++k) c.push_back({lattice_coordinate(k, l0), 0});
    if (!(open_top && d == Dim - 1) && walls)
      for (int k = 1; k <= layers; ++k) c.push_back({lattice_coordinate(last + k, l0), k});
  }
  if constexpr (Dim == 2) axis[2] = {{0, 0}};
  BoundaryLayers<Dim> out;
  for (const auto& c2 : axis[2])
    for (const auto& c1 : axis[1])
      for (const auto& c0 : axis[0]) {
        const int layer = std::max({c0.layer, c1.layer, c2.layer});  // Chebyshev layer index
        if (layer == 0) continue;
        Vec<Dim> p;
        p[0] = c0.x;
        p[1] = c1.x;
        if constexpr (Dim == 3) p[2] = c2.x;
        (layer <= wall_layers ? out.wall : out.dummy).push_back(p);
      }
  return out;
}

template <int Dim>
BoundaryLayers<Dim> polygon_layers(std::span<const Vec<2>> vertices, Real l0, int wall_layers, Real z_min,
                                   Real z_max) {
  BoundaryLayers<Dim> out;
  for (const auto& p : fill_polygon<Dim>(vertices, l0, z_min, z_max)) {
    const Real depth = -polygon_signed_distance(vertices, p.template head<2>());
    if (depth <= wall_layers * l0) {
      out.wall.push_back(p);
    } else {
      out.dummy.push_back(p);
    }
  }
  return out;
}

Real RoundShape::signed_distance(const Vec<3>& p, int dim) const {
  if (dim == 2) return std::hypot(p.x() - center.x(), p.y() - center.y()) - radius;
  const Vec<3> r = p - center;
  if (type == Type::Sphere) return r.norm() - radius;
  // Cylinder: the larger of the distances to the mantle and to the end planes (a signed box-like
  // distance), which is exact everywhere inside.
  Vec<3> across = r;
  across[axis] = 0;
  return std::max(across.norm() - radius, std::abs(r[axis]) - length / 2);
}

std::pair<Vec<3>, Vec<3>> RoundShape::bounds() const {
  Vec<3> half = Vec<3>::Constant(radius);
  if (type == Type::Cylinder) half[axis] = length / 2;
  return {center - half, center + half};
}

template <int Dim>
std::vector<Vec<Dim>> fill_round(const RoundShape& shape, Real l0) {
  check_spacing(l0);
  if (!(shape.radius > 0)) throw std::invalid_argument("a cylinder or sphere needs a radius > 0");
  const auto [lo3, hi3] = shape.bounds();
  const Vec<Dim> lo = lo3.template head<Dim>(), hi = hi3.template head<Dim>();
  std::vector<Vec<Dim>> out;
  for_each_lattice_point<Dim>(lo, hi, l0, [&](const Vec<Dim>& p) {
    Vec<3> p3 = Vec<3>::Zero();
    p3.template head<Dim>() = p;
    if (shape.signed_distance(p3, Dim) < -1e-9 * l0) out.push_back(p);
  });
  return out;
}

template <int Dim>
BoundaryLayers<Dim> round_layers(const RoundShape& shape, Real l0, int wall_layers) {
  BoundaryLayers<Dim> out;
  for (const auto& p : fill_round<Dim>(shape, l0)) {
    Vec<3> p3 = Vec<3>::Zero();
    p3.template head<Dim>() = p;
    (-shape.signed_distance(p3, Dim) <= wall_layers * l0 ? out.wall : out.dummy).push_back(p);
  }
  return out;
}

template std::vector<Vec<2>> fill_round<2>(const RoundShape&, Real);
template std::vector<Vec<3>> fill_round<3>(const RoundShape&, Real);
template BoundaryLayers<2> round_layers<2>(const RoundShape&, Real, int);
template BoundaryLayers<3> round_layers<3>(const RoundShape&, Real, int);
template std::vector<Vec<2>> fill_box<2>(const Vec<2>&, const Vec<2>&, Real);
template std::vector<Vec<3>> fill_box<3>(const Vec<3>&, const Vec<3>&, Real);
template std::vector<Vec<2>> fill_polygon<2>(std::span<const Vec<2>>, Real, Real, Real);
template std::vector<Vec<3>> fill_polygon<3>(std::span<const Vec<2>>, Real, Real, Real);
template std::vector<Vec<2>> fill_wedge<2>(const Vec<2>&, Real, Real, Real, Real, Real, Real, bool);
template std::vector<Vec<3>> fill_wedge<3>(const Vec<2>&, Real, Real, Real, Real, Real, Real, bool);
template BoundaryLayers<2> tank_layers<2>(const Vec<2>&, const Vec<2>&, Real, int, int, bool, std::array<bool, 3>);
template BoundaryLayers<3> tank_layers<3>(const Vec<3>&, const Vec<3>&, Real, int, int, bool, std::array<bool, 3>);
template BoundaryLayers<2> polygon_layers<2>(std::span<const Vec<2>>, Real, int, Real, Real);
template BoundaryLayers<3> polygon_layers<3>(std::span<const Vec<2>>, Real, int, Real, Real);

}  // namespace mpsfsi
