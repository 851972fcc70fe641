// SPDX-License-Identifier: MIT
// Reads the triangles of an STL file (binary or ASCII; the format is told by the file's size).
#pragma once

#include "scene/scene.hpp"

#include <array>
#include <string>
#include <vector>

namespace mpsfsi {

/// The triangles of the STL file at `path`, vertices in the file's units and order (facet normals
/// are not read: the vertex order, counter-clockwise seen from outside, is what orients a facet).
/// Throws std::runtime_error naming what is wrong (cannot open, truncated, not a number, no facet).
std::vector<std::array<Point, 3>> read_stl(const std::string& path);

}  // namespace mpsfsi
