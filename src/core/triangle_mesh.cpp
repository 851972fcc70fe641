// SPDX-License-Identifier: MIT
#include "core/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace mpsfsi {

namespace {

std::string point_text(const Vec<3>& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

/// Index box of the lattice points in the mesh's bounding box grown by `pad` lattice cells.
struct LatticeBox {
  std::array<long long, 3> first{}, count{};
  [[nodiscard]] std::size_t size() const {
    return static_cast<std::size_t>(count[0] * count[1] * count[2]);
  }
  [[nodiscard]] std::size_t at(long long i, long long j, long long k) const {
    return static_cast<std::size_t>(((k - first[2]) * count[1] + (j - first[1])) * count[0] + (i - first[0]));
  }
};

LatticeBox lattice_box(const TriangleMesh& mesh, Real l0, int pad) {
  Vec<3> lo = Vec<3>::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
  for (const auto& t : mesh.triangles)
    for (const auto& v : t) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  LatticeBox b;
  for (int d = 0; d < 3; ++d) {
    const auto [first, last] = lattice_index_range(lo[d], hi[d], l0);
    b.first[d] = first - pad;
    b.count[d] = std::max<long long>(0, last - first + 1 + 2 * pad);
  }
  return b;
}

/// inside[b.at(i, j, k)] for every lattice point of the box: ray casting along +x per row (see
/// fill_mesh in the header). Triangles are binned by the (j, k) rows their y-z bounding box covers.
std::vector<char> inside_mask(const TriangleMesh& mesh, Real l0, const LatticeBox& b) {
  std::vector<char> inside(b.size(), 0);
  if (b.size() == 0) return inside;
  // The ray's offset off the lattice row: tiny, and in an irrational direction.
  const Real dy = 1e-7 * l0 * std::numbers::sqrt2, dz = 1e-7 * l0 * std::numbers::sqrt3 / 2;
  std::vector<std::vector<std::uint32_t>> rows(static_cast<std::size_t>(b.count[1] * b.count[2]));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Real ylo = std::min({tri[0].y(), tri[1].y(), tri[2].y()}), yhi = std::max({tri[0].y(), tri[1].y(), tri[2].y()});
    const Real zlo = std::min({tri[0].z(), tri[1].z(), tri[2].z()}), zhi = std::max({tri[0].z(), tri[1].z(), tri[2].z()});
    // Rows j with (j + 1/2) l0 + dy in [ylo, yhi], the same for k.
    const auto j0 = std::max(b.first[1], static_cast<long long>(std::ceil((ylo - dy) / l0 - 0.5)));
    const auto j1 = std::min(b.first[1] + b.count[1] - 1, static_cast<long long>(std::floor((yhi - dy) / l0 - 0.5)));
    const auto k0 = std::max(b.first[2], static_cast<long long>(std::ceil((zlo - dz) / l0 - 0.5)));
    const auto k1 = std::min(b.first[2] + b.count[2] - 1, static_cast<long long>(std::floor((zhi - dz) / l0 - 0.5)));
    for (long long k = k0; k <= k1; ++k)
      for (long long j = j0; j <= j1; ++j)
        rows[static_cast<std::size_t>((k - b.first[2]) * b.count[1] + (j - b.first[1]))].push_back(
            static_cast<std::uint32_t>(t));
  }
  struct Crossing {
    Real x;
    int sign;
  };
  std::vector<Crossing> crossings;
  for (long long k = b.first[2]; k < b.first[2] + b.count[2]; ++k)
    for (long long j = b.first[1]; j < b.first[1] + b.count[1]; ++j) {
      const auto& list = rows[static_cast<std::size_t>((k - b.first[2]) * b.count[1] + (j - b.first[1]))];
      if (list.empty()) continue;
      const Real y = lattice_coordinate(j, l0) + dy, z = lattice_coordinate(k, l0) + dz;
      crossings.clear();
      for (const std::uint32_t t : list) {
        const auto& [a, p, q] = mesh.triangles[t];
        // Barycentric coordinates of (y, z) in the triangle's y-z projection (edge functions).
        const Real det = (p.y() - a.y()) * (q.z() - a.z()) - (q.y() - a.y()) * (p.z() - a.z());
        if (det == 0) continue;  // the triangle is parallel to the ray
        const Real u = ((y - a.y()) * (q.z() - a.z()) - (q.y() - a.y()) * (z - a.z())) / det;
        const Real v = ((p.y() - a.y()) * (z - a.z()) - (y - a.y()) * (p.z() - a.z())) / det;
        if (u < 0 || v < 0 || u + v > 1) continue;
        // n_x of (p - a) x (q - a) is det: its sign is the crossing's orientation.
        crossings.push_back({a.x() + u * (p.x() - a.x()) + v * (q.x() - a.x()), det > 0 ? 1 : -1});
      }
      std::sort(crossings.begin(), crossings.end(), [](const Crossing& l, const Crossing& r) { return l.x > r.x; });
      // Sweep from +x: the winding of a point is the sum of the crossings ahead of it.
      int winding = 0;
      std::size_t c = 0;
      for (long long i = b.first[0] + b.count[0] - 1; i >= b.first[0]; --i) {
        const Real x = lattice_coordinate(i, l0);
        while (c < crossings.size() && crossings[c].x > x) winding += crossings[c++].sign;
        inside[b.at(i, j, k)] = winding > 0 ? 1 : 0;
      }
    }
  return inside;
}

Vec<3> lattice_point(long long i, long long j, long long k, Real l0) {
  return {lattice_coordinate(i, l0), lattice_coordinate(j, l0), lattice_coordinate(k, l0)};
}

}  // namespace

Real signed_volume(const TriangleMesh& mesh) {
  Real v = 0;
  for (const auto& [a, b, c] : mesh.triangles) v += a.dot(b.cross(c));
  return v / 6;
}

std::string check_closed_surface(const TriangleMesh& mesh) {
  if (mesh.triangles.size() < 4) {
    return "the surface has " + std::to_string(mesh.triangles.size()) +
           " triangles; a closed surface needs at least 4";
  }
  // Weld vertices by their exact coordinates, then count each undirected edge's uses per direction.
  std::map<std::array<Real, 3>, std::uint32_t> ids;
  std::vector<Vec<3>> where;
  auto id = [&](const Vec<3>& v) {
    const auto [it, added] = ids.try_emplace({v.x(), v.y(), v.z()}, static_cast<std::uint32_t>(where.size()));
    if (added) where.push_back(v);
    return it->second;
  };
  struct Uses {
    int forward = 0, backward = 0;  // forward: from the smaller vertex id to the larger
    std::size_t triangle = 0;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, Uses> edges;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const std::array<std::uint32_t, 3> v{id(tri[0]), id(tri[1]), id(tri[2])};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      return "triangle " + std::to_string(t + 1) + " has two equal vertices at " +
             point_text(v[0] == v[1] ? tri[0] : tri[2]) + " (a degenerate triangle)";
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = v[static_cast<std::size_t>(e)], b = v[static_cast<std::size_t>((e + 1) % 3)];
      Uses& u = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? u.forward : u.backward) += 1;
      u.triangle = t;
    }
  }
  std::size_t open = 0, shared = 0, flipped = 0;
  std::string first_open, first_shared, first_flipped;
  for (const auto& [e, u] : edges) {
    const std::string at = "the edge " + point_text(where[e.first]) + " - " + point_text(where[e.second]) +
                           " (triangle " + std::to_string(u.triangle + 1) + ")";
    const int n = u.forward + u.backward;
    if (n == 1) {
      if (open++ == 0) first_open = at;
    } else if (n > 2) {
      if (shared++ == 0) first_shared = at;
    } else if (u.forward != 1) {
      if (flipped++ == 0) first_flipped = at;
    }
  }
  if (open > 0)
    return "the surface is not closed: " + std::to_string(open) + " edges belong to one triangle only, e.g. " +
           first_open;
  if (shared > 0)
    return "the surface is not a simple closed surface: " + std::to_string(shared) +
           " edges belong to three or more triangles, e.g. " + first_shared;
  if (flipped > 0)
    return "the triangles are not consistently oriented: " + std::to_string(flipped) +
           " edges are run in the same direction by both their triangles, e.g. " + first_flipped +
           " (some normals point in, some out)";
  const Real v = signed_volume(mesh);
  if (v < 0) {
    std::ostringstream s;
    s.precision(6);
    s << "the normals point inwards: the triangles run clockwise seen from outside, so the enclosed volume is "
      << v << " m^3 (negative); expected counter-clockwise triangles (right-hand normals out of the body)";
    return s.str();
  }
  if (!(v > 0)) return "the surface encloses no volume";
  return {};
}

std::vector<Vec<3>> fill_mesh(const TriangleMesh& mesh, Real l0) {
  if (!(l0 > 0) || !std::isfinite(l0)) throw std::invalid_argument("particle spacing l0 must be > 0");
  const LatticeBox b = lattice_box(mesh, l0, 0);
  const std::vector<char> inside = inside_mask(mesh, l0, b);
  std::vector<Vec<3>> out;
  for (long long k = b.first[2]; k < b.first[2] + b.count[2]; ++k)
    for (long long j = b.first[1]; j < b.first[1] + b.count[1]; ++j)
      for (long long i = b.first[0]; i < b.first[0] + b.count[0]; ++i)
        if (inside[b.at(i, j, k)]) out.push_back(lattice_point(i, j, k, l0));
  return out;
}

BoundaryLayers<3> mesh_layers(const TriangleMesh& mesh, Real l0, int wall_layers) {
  if (!(l0 > 0) || !std::isfinite(l0)) throw std::invalid_argument("particle spacing l0 must be > 0");
  if (wall_layers < 0) throw std::invalid_argument("layer counts must be >= 0");
  const int w = wall_layers;
  const LatticeBox b = lattice_box(mesh, l0, w + 1);  // room for the outside neighbours
  const std::vector<char> inside = inside_mask(mesh, l0, b);
  // Lattice offsets within w cells (Euclidean).
  std::vector<std::array<int, 3>> reach;
  for (int c = -w; c <= w; ++c)
    for (int bb = -w; bb <= w; ++bb)
      for (int a = -w; a <= w; ++a)
        if (a * a + bb * bb + c * c <= w * w && (a | bb | c) != 0) reach.push_back({a, bb, c});
  BoundaryLayers<3> out;
  for (long long k = b.first[2]; k < b.first[2] + b.count[2]; ++k)
    for (long long j = b.first[1]; j < b.first[1] + b.count[1]; ++j)
      for (long long i = b.first[0]; i < b.first[0] + b.count[0]; ++i) {
        if (!inside[b.at(i, j, k)]) continue;
        bool near_outside = false;
        for (const auto& o : reach) {
          // The padding keeps every offset inside the box: a point within w of the box's edge is outside.
          if (!inside[b.at(i + o[0], j + o[1], k + o[2])]) {
            near_outside = true;
            break;
          }
        }
        (near_outside ? out.wall : out.dummy).push_back(lattice_point(i, j, k, l0));
      }
  return out;
}

}  // namespace mpsfsi
