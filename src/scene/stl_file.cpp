// SPDX-License-Identifier: MIT
#include "scene/stl_file.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace mpsfsi {

namespace {

// Binary STL: an 80-byte header, a little-endian uint32 facet count, then per facet 12 float32
// (normal, three vertices) and a 2-byte attribute: 84 + 50 n bytes in all.
bool read_binary(const std::string& bytes, std::vector<std::array<Point, 3>>& out) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  for (int b = 3; b >= 0; --b) n = (n << 8) | static_cast<unsigned char>(bytes[80 + static_cast<std::size_t>(b)]);
  if (bytes.size() != 84 + 50 * static_cast<std::size_t>(n)) return false;
  out.resize(n);
  for (std::size_t f = 0; f < n; ++f) {
    const char* p = bytes.data() + 84 + 50 * f + 12;  // skip the normal
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) {
        unsigned char raw[4];
        std::memcpy(raw, p + 4 * (3 * v + c), 4);
        const std::uint32_t u = raw[0] | (raw[1] << 8) | (raw[2] << 16) | (static_cast<std::uint32_t>(raw[3]) << 24);
        float x = 0;
        std::memcpy(&x, &u, 4);
        out[f][static_cast<std::size_t>(v)][static_cast<std::size_t>(c)] = x;
      }
  }
  return true;
}

// ASCII STL: solid NAME / facet normal ... / outer loop / vertex x y z (3x) / endloop / endfacet / endsolid.
void read_ascii(const std::string& text, const std::string& path, std::vector<std::array<Point, 3>>& out) {
  std::istringstream in(text);
  std::string word;
  std::size_t line = 1;
  std::array<Point, 3> tri{};
  int vertices = 0;
  std::string rest;
  for (std::string l; std::getline(in, l); ++line) {
    std::istringstream ls(l);
    if (!(ls >> word)) continue;
    if (word == "vertex") {
      if (vertices == 3)
        throw std::runtime_error(path + ":" + std::to_string(line) + ": a facet with more than 3 vertices");
      Point& v = tri[static_cast<std::size_t>(vertices)];
      if (!(ls >> v[0] >> v[1] >> v[2]))
        throw std::runtime_error(path + ":" + std::to_string(line) + ": expected 'vertex x y z' with three numbers");
      ++vertices;
    } else if (word == "endloop" || word == "endfacet") {
      if (word == "endloop") {
        if (vertices != 3)
          throw std::runtime_error(path + ":" + std::to_string(line) + ": a facet with " + std::to_string(vertices) +
                                   " vertices; expected 3");
        out.push_back(tri);
        vertices = 0;
      }
    }
  }
  if (vertices != 0) throw std::runtime_error(path + ": the file ends inside a facet (truncated?)");
}

}  // namespace

std::vector<std::array<Point, 3>> read_stl(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("cannot open the STL file '" + path + "': no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error("'" + path + "' is not a regular file (a folder or a device?)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open the STL file '" + path + "'");
  in.seekg(0, std::ios::end);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0, std::ios::beg);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw std::runtime_error("cannot read the STL file '" + path + "'");
  std::vector<std::array<Point, 3>> out;
  if (!read_binary(bytes, out)) {
    if (bytes.compare(0, 5, "solid") != 0)
      throw std::runtime_error("'" + path + "' is neither a binary STL file (84 + 50 n bytes for n facets) nor an "
                               "ASCII one (starting with 'solid')");
    read_ascii(bytes, path, out);
  }
  if (out.empty()) throw std::runtime_error("the STL file '" + path + "' holds no facet");
  return out;
}

}  // namespace mpsfsi
