// SPDX-License-Identifier: MIT
// A closed triangulated surface (e.g. read from an STL file) and the lattice points it encloses.
//
// Convention (the STL one): each triangle's vertices go counter-clockwise seen from outside, so the
// right-hand normal (b - a) x (c - a) points out of the body. A surface is usable when it is closed
// and consistently oriented (every edge is shared by exactly two triangles that run it in opposite
// directions) and encloses a positive volume; check_closed_surface says what is wrong otherwise.
#pragma once

#include "core/geometry.hpp"
#include "core/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace mpsfsi {

/// Triangles as vertex triples; vertices shared between triangles are equal coordinates (welded
/// exactly, as STL writers repeat them).
struct TriangleMesh {
  std::vector<std::array<Vec<3>, 3>> triangles;
};

/// Enclosed volume by the divergence theorem, sum of a . (b x c) / 6: positive when the triangles
/// face outwards (right-hand rule), negative when every normal points in.
Real signed_volume(const TriangleMesh& mesh);

/// Empty when the mesh is a closed, consistently and outwards oriented surface; otherwise one
/// sentence that says what is wrong and where (an open edge, an edge of 3+ triangles, two
/// triangles that run an edge the same way, an inverted or zero volume).
std::string check_closed_surface(const TriangleMesh& mesh);

/// Lattice points strictly inside the closed mesh (core/geometry.hpp's lattice). Each lattice row
/// along x is a ray: the mesh's crossings of it are sorted, and a point is inside when the crossings
/// ahead of it sum to a positive winding (+1 where a triangle's outward normal has n_x > 0, -1
/// where n_x < 0). The rows are moved off the lattice by 1e-7 l0 times two irrational factors, so a
/// ray does not run exactly through an edge or vertex that sits on round coordinates (e.g. the
/// diagonal of a square face).
std::vector<Vec<3>> fill_mesh(const TriangleMesh& mesh, Real l0);

/// A rigid body bounded by the closed mesh: lattice points inside; those within wall_layers*l0 of
/// the surface are wall particles, the rest dummies (as polygon_layers does for an outline). The
/// distance is measured on the lattice: a point is a wall particle when a lattice point outside the
/// mesh lies within wall_layers*l0 of it, which for a face on the lattice's cell faces is the same
/// as depth <= wall_layers*l0 and elsewhere is within l0/2 of it.
BoundaryLayers<3> mesh_layers(const TriangleMesh& mesh, Real l0, int wall_layers);

}  // namespace mpsfsi
