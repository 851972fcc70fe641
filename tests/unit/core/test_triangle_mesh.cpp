// SPDX-License-Identifier: MIT
// Closed triangle meshes (STL bodies) and round shapes on the l0 lattice: the fill equals the box
// fill where the two describe the same body, the enclosed volume converges to the analytic one,
// and a broken surface is named for what is wrong with it.
#include "core/geometry.hpp"
#include "core/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

using namespace mpsfsi;

namespace {

/// The box [lo, hi] as 12 outward (counter-clockwise from outside) triangles; each square face is
/// split along a diagonal, which lattice rows at (k + 1/2) l0 cross exactly (the ray's nudge case).
TriangleMesh box_mesh(const Vec<3>& lo, const Vec<3>& hi) {
  const auto c = [&](int i) {
    return Vec<3>(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  };
  // Corners 0..7 by bits (x, y, z); faces listed counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
  TriangleMesh m;
  for (const auto& f : faces) {
    m.triangles.push_back({c(f[0]), c(f[1]), c(f[2])});
    m.triangles.push_back({c(f[0]), c(f[2]), c(f[3])});
  }
  return m;
}

/// A sphere of radius r about c as a UV mesh (n_lat x n_lon), outward.
TriangleMesh sphere_mesh(const Vec<3>& c, Real r, int n_lat, int n_lon) {
  auto at = [&](int i, int j) {
    const Real th = std::numbers::pi * i / n_lat, ph = 2 * std::numbers::pi * (j % n_lon) / n_lon;  // bit-equal seam
    if (i == 0) return Vec<3>(c + Vec<3>(0, 0, r));
    if (i == n_lat) return Vec<3>(c - Vec<3>(0, 0, r));
    return Vec<3>(c + r * Vec<3>(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
  };
  TriangleMesh m;
  for (int i = 0; i < n_lat; ++i)
    for (int j = 0; j < n_lon; ++j) {
      const Vec<3> a = at(i, j), b = at(i + 1, j), d = at(i + 1, j + 1), e = at(i, j + 1);
      if (i > 0) m.triangles.push_back({a, b, e});
      if (i < n_lat - 1) m.triangles.push_back({e, b, d});
    }
  return m;
}

std::set<std::array<long long, 3>> keys(const std::vector<Vec<3>>& pts, Real l0) {
  std::set<std::array<long long, 3>> s;
  for (const auto& p : pts)
    s.insert({std::llround(p.x() / l0 - 0.5), std::llround(p.y() / l0 - 0.5), std::llround(p.z() / l0 - 0.5)});
  return s;
}

}  // namespace

// The box as a mesh fills exactly the lattice points of the box, also off the origin and with
// faces that are not on multiples of l0 (a face at 0.0137 m keeps the points with x < 0.0137).
TEST(TriangleMesh, BoxMeshFillsTheSamePointsAsTheBox) {
  const Real l0 = 0.01;
  for (const auto& [lo, hi] : {std::pair{Vec<3>(0, 0, 0), Vec<3>(0.1, 0.05, 0.07)},
                               std::pair{Vec<3>(-0.0437, 0.0213, -0.1), Vec<3>(0.0612, 0.0911, 0.0137)}}) {
    const TriangleMesh m = box_mesh(lo, hi);
    EXPECT_EQ(check_closed_surface(m), "");
    EXPECT_NEAR(signed_volume(m), (hi - lo).prod(), 1e-15);
    const auto mesh_pts = fill_mesh(m, l0);
    const auto box_pts = fill_box<3>(lo, hi, l0);
    EXPECT_EQ(mesh_pts.size(), box_pts.size());
    EXPECT_EQ(keys(mesh_pts, l0), keys(box_pts, l0));
  }
}

// Walls: of a 10^3 cube with 2 wall layers, the inner 6^3 are dummies (as for a box wall body).
TEST(TriangleMesh, WallLayersOfACubeAreItsOuterTwoLatticeLayers) {
  const Real l0 = 0.01;
  const auto layers = mesh_layers(box_mesh(Vec<3>(0, 0, 0), Vec<3>(0.1, 0.1, 0.1)), l0, 2);
  EXPECT_EQ(layers.dummy.size(), 6u * 6u * 6u);
  EXPECT_EQ(layers.wall.size(), 1000u - 216u);
  for (const auto& p : layers.dummy) EXPECT_GE(std::min({p.x(), p.y(), p.z(), 0.1 - p.x(), 0.1 - p.y(), 0.1 - p.z()}), 2 * l0);
}

// A sphere mesh fills N l0^3 -> its enclosed volume; the error falls with l0 (lattice error ~ l0/r).
TEST(TriangleMesh, SphereMeshFillConvergesToItsVolume) {
  const Vec<3> c(0.013, -0.021, 0.4);
  const Real r = 0.1;
  const TriangleMesh m = sphere_mesh(c, r, 48, 96);
  ASSERT_EQ(check_closed_surface(m), "");
  const Real v = signed_volume(m);
  EXPECT_NEAR(v, 4.0 / 3 * std::numbers::pi * r * r * r, 0.005 * v);  // the polyhedron is inscribed
  Real previous = 1;
  for (const Real l0 : {0.02, 0.01, 0.005}) {
    const Real err = std::abs(fill_mesh(m, l0).size() * l0 * l0 * l0 / v - 1);
    EXPECT_LT(err, 1.5 * l0 / r) << "l0 = " << l0;
    EXPECT_LT(err, previous) << "l0 = " << l0;
    previous = err;
  }
  EXPECT_LT(previous, 0.01);
}

// Round shapes: disk (2D), sphere and an x-axis cylinder (3D) hold their area/volume in l0^d.
TEST(RoundShape, FillHoldsTheAreaOrVolume) {
  const Real l0 = 0.004, r = 0.1;
  // Centres off the lattice: on a lattice point, the many points exactly on the circle (left out:
  // strictly inside) would bias the count.
  RoundShape disk{RoundShape::Type::Cylinder, Vec<3>(0.3117, 0.2731, 0), r, 2, 0};
  EXPECT_NEAR(fill_round<2>(disk, l0).size() * l0 * l0, std::numbers::pi * r * r, 0.01 * std::numbers::pi * r * r);
  RoundShape ball{RoundShape::Type::Sphere, Vec<3>(0.3117, 0.2731, -0.0509), r, 2, 0};
  const Real vs = 4.0 / 3 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(fill_round<3>(ball, l0).size() * std::pow(l0, 3), vs, 0.02 * vs);
  RoundShape rod{RoundShape::Type::Cylinder, Vec<3>(0.31, 0.2731, -0.0509), r, 0, 0.2};
  const auto pts = fill_round<3>(rod, l0);
  const Real vc = std::numbers::pi * r * r * 0.2;
  EXPECT_NEAR(pts.size() * std::pow(l0, 3), vc, 0.02 * vc);
  for (const auto& p : pts) {
    EXPECT_LE(std::abs(p.x() - 0.31), 0.1);
    EXPECT_LE(std::hypot(p.y() - 0.2731, p.z() + 0.0509), r);
  }
}

// A round wall body: particles deeper than wall_layers l0 below the surface are dummies, the rest walls.
TEST(RoundShape, WallLayersByDepth) {
  const Real l0 = 0.01, r = 0.1;
  RoundShape ball{RoundShape::Type::Sphere, Vec<3>(0, 0, 0), r, 2, 0};
  const auto layers = round_layers<3>(ball, l0, 2);
  ASSERT_FALSE(layers.wall.empty());
  ASSERT_FALSE(layers.dummy.empty());
  for (const auto& p : layers.wall) EXPECT_LE(r - p.norm(), 2 * l0 + 1e-12);
  for (const auto& p : layers.dummy) EXPECT_GT(r - p.norm(), 2 * l0);
}

// A broken surface is named for what is wrong: open, a flipped triangle, all inverted, degenerate.
TEST(TriangleMesh, BrokenSurfacesAreNamed) {
  const TriangleMesh cube = box_mesh(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
  TriangleMesh open = cube;
  open.triangles.pop_back();
  EXPECT_NE(check_closed_surface(open).find("not closed: 3 edges belong to one triangle only"), std::string::npos)
      << check_closed_surface(open);
  TriangleMesh flipped = cube;
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  EXPECT_NE(check_closed_surface(flipped).find("not consistently oriented"), std::string::npos);
  TriangleMesh inverted = cube;
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_NE(check_closed_surface(inverted).find("normals point inwards"), std::string::npos);
  EXPECT_NEAR(signed_volume(inverted), -1, 1e-15);
  TriangleMesh doubled = cube;
  doubled.triangles.insert(doubled.triangles.end(), cube.triangles.begin(), cube.triangles.end());
  EXPECT_NE(check_closed_surface(doubled).find("three or more triangles"), std::string::npos);
  TriangleMesh degenerate = cube;
  degenerate.triangles[0][1] = degenerate.triangles[0][0];
  EXPECT_NE(check_closed_surface(degenerate).find("degenerate"), std::string::npos);
  EXPECT_NE(check_closed_surface(TriangleMesh{}).find("at least 4"), std::string::npos);
}
