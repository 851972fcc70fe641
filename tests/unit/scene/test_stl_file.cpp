// SPDX-License-Identifier: MIT
// read_stl: binary and ASCII files of the same surface give the same triangles; broken files are
// named for what is wrong with them.
#include "scene/stl_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace mpsfsi;

namespace {

const std::string kStl = std::string(MPSFSI_SOURCE_DIR) + "/tests/unit/scene/stl/";

void write_binary(const std::string& path, const std::vector<std::array<Point, 3>>& tris, std::size_t drop_bytes = 0) {
  std::string bytes(80, ' ');
  auto put32 = [&](std::uint32_t u) {
    for (int b = 0; b < 4; ++b) bytes.push_back(static_cast<char>((u >> (8 * b)) & 0xff));
  };
  put32(static_cast<std::uint32_t>(tris.size()));
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) put32(0);  // normal
    for (const auto& v : t)
      for (const Real c : v) {
        const float f = static_cast<float>(c);
        std::uint32_t u = 0;
        std::memcpy(&u, &f, 4);
        put32(u);
      }
    bytes += std::string(2, '\0');
  }
  bytes.resize(bytes.size() - drop_bytes);
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

TEST(StlFile, BinaryAndAsciiGiveTheSameTriangles) {
  const auto ascii = read_stl(kStl + "cube_100mm.stl");
  ASSERT_EQ(ascii.size(), 12u);
  EXPECT_EQ(ascii[0][1][0], 100.0);  // the file's units: no conversion here
  const std::string bin = (std::filesystem::temp_directory_path() / "mpsfsi_cube_binary.stl").string();
  write_binary(bin, ascii);
  EXPECT_EQ(read_stl(bin), ascii);
  // A binary file with its last bytes cut off is neither binary nor ASCII.
  write_binary(bin, ascii, 7);
  EXPECT_THROW((void)read_stl(bin), std::runtime_error);
  std::filesystem::remove(bin);
  try {
    (void)read_stl(kStl + "no_such_file.stl");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(StlFile, AsciiFacetWithTwoVerticesIsAnError) {
  const std::string path = (std::filesystem::temp_directory_path() / "mpsfsi_two_vertices.stl").string();
  std::ofstream(path) << "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid s\n";
  try {
    (void)read_stl(path);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":6: a facet with 2 vertices; expected 3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}
