// SPDX-License-Identifier: MIT
// The corpus of bad scene files: each file tests/unit/scene/bad/NAME.toml names, in its header,
// the message fragment it must produce (`# error:`), the line it must point at (`# line:`, 0 for
// problems of the scene as a whole) and optional `# set:` overrides. Also: no input crashes the
// parser (truncated and mutated files give a SceneError or a Scene, nothing else).
#include "scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace mpsfsi;

namespace {

const std::string kSource = MPSFSI_SOURCE_DIR;

struct BadCase {
  std::string path;
  std::string fragment;
  int line = -1;
  std::vector<std::string> overrides;
};

BadCase read_case(const std::filesystem::path& p) {
  BadCase c;
  c.path = p.string();
  std::ifstream in(p);
  std::string l;
  auto value = [&](const std::string& tag) { return l.substr(tag.size()); };
  while (std::getline(in, l)) {
    if (l.rfind("# error: ", 0) == 0) c.fragment = value("# error: ");
    if (l.rfind("# line: ", 0) == 0) c.line = std::stoi(value("# line: "));
    if (l.rfind("# set: ", 0) == 0) c.overrides.push_back(value("# set: "));
  }
  return c;
}

std::vector<std::filesystem::path> bad_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/tests/unit/scene/bad"))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// Each bad file raises a SceneError whose message holds the expected fragment, names the file,
// and points at the expected line.
TEST(SceneErrors, EveryBadFileGivesItsMessageFileAndLine) {
  const auto files = bad_files();
  EXPECT_GE(files.size(), 50u);
  for (const auto& f : files) {
    const BadCase c = read_case(f);
    SCOPED_TRACE(c.path);
    ASSERT_FALSE(c.fragment.empty()) << "no '# error:' header";
    ASSERT_GE(c.line, 0) << "no '# line:' header";
    try {
      (void)parse_scene_file(c.path, c.overrides);
      ADD_FAILURE() << "parsed without error";
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.fragment), std::string::npos) << "message: " << what << "\nexpected: " << c.fragment;
      EXPECT_EQ(e.file(), c.path);
      EXPECT_EQ(e.line(), c.line) << "message: " << what;
      EXPECT_EQ(what.rfind(c.path + (c.line > 0 ? ":" + std::to_string(c.line) + ":" : ":"), 0), 0u) << what;
      if (!c.overrides.empty()) {
        EXPECT_FALSE(e.location().override_text.empty()) << what;
      }
    }
  }
}

// Every prefix of a valid file, and many single-byte mutations of it, give a Scene or a
// SceneError: no crash and no other exception type.
TEST(SceneErrors, TruncatedAndMutatedFilesNeverCrash) {
  const std::string text = read_text(kSource + "/tests/unit/scene/good/full_3d.toml");
  ASSERT_FALSE(text.empty());
  int errors = 0, scenes = 0;
  auto attempt = [&](const std::string& t) {
    try {
      (void)parse_scene_string(t, "fuzz.toml");
      ++scenes;
    } catch (const SceneError&) {
      ++errors;
    }
  };
  for (std::size_t n = 0; n <= text.size(); n += 3) attempt(text.substr(0, n));
  std::mt19937 rng(12345);
  const std::string alphabet = "[]{}=\"'.,-+0123456789e#\n abcxyz_\\\x01\xff";
  for (int i = 0; i < 1500; ++i) {
    std::string t = text;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < edits; ++k) {
      const std::size_t pos = rng() % t.size();
      switch (rng() % 3) {
        case 0: t[pos] = alphabet[rng() % alphabet.size()]; break;
        case 1: t.erase(pos, 1 + rng() % 8); break;
        default: t.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
      }
      if (t.empty()) t.push_back('x');
    }
    attempt(t);
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(scenes, 0);  // the full file itself and harmless mutations parse
}

// Nonsense overrides are SceneErrors too.
TEST(SceneErrors, NonsenseOverridesNeverCrash) {
  const std::string path = kSource + "/tests/unit/scene/good/minimal_2d.toml";
  for (const std::string o : {"=", "=1", ".=1", "a..b=1", "body.=1", "body.x.name=1", "body.99999999999.name=1",
                              "body.0=1", "simulation=3", "simulation.dimension=3", "simulation.gravity_m_s2={}",
                              "domain.min_m=[[1]]", "body.0.vertices_m=[1,2,3]", "x=\"unterminated",
                              "material.m.youngs_modulus_pa=1", "body.0.kind=solid"}) {
    SCOPED_TRACE(o);
    EXPECT_THROW((void)parse_scene_file(path, {o}), SceneError);
  }
}
