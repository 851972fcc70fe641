// SPDX-License-Identifier: MIT
// Non-ASCII text in scene files (regression cases from tests/fuzz). toml++ 3.3.0 tests code
// points such as U+00A7 for whitespace through a function with undefined behaviour (upstream
// marzer/tomlplusplus#190 and #295); Debian's library answers "not whitespace", and these tests pin
// that the scene parser then does the right thing: UTF-8 in comments, strings and quoted keys is
// kept byte for byte, and a stray non-ASCII character is a TOML syntax error at its line
// (tests/unit/scene/bad/syntax_non_ascii_after_value.toml).
#include "scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace mpsfsi;

namespace {

std::string scene_with(const std::string& name_value, const std::string& extra = {}) {
  return "# \xC2\xA7 comment with U+00A7 and \xCE\xBD (nu)\n"
         "[simulation]\nname = " +
         name_value +
         "\ndimension = 2\nparticle_spacing_m = 0.01\nend_time_s = 1\ngravity_m_s2 = [0, -9.81]\n"
         "[domain]\nmin_m = [0, 0]\nmax_m = [1, 1]\n[fluid]\n"
         "[[body]]\nname = \"water\"\nkind = \"fluid\"\nshape = \"box\"\nmin_m = [0.1, 0.1]\nmax_m = [0.5, 0.4]\n" +
         extra;
}

}  // namespace

// The input the fuzzer reduced upstream's report to: a line-ending backslash in a multi-line
// string followed by U+00A7. TOML trims the line break and keeps the character.
TEST(SceneUnicode, LineEndingBackslashBeforeNonAsciiKeepsTheCharacter) {
  const Scene s = parse_scene_string(scene_with("\"\"\"\\\n\xC2\xA7 x\"\"\""), "u.toml");
  EXPECT_EQ(s.name, "\xC2\xA7 x");
}

TEST(SceneUnicode, Utf8InStringsAndQuotedKeysIsKeptByteForByte) {
  const Scene s = parse_scene_string(
      scene_with("\"d\xC3\xA4mm \xE3\x80\x81\"",
                 "[material.\"\xCE\xBD-steel\"]\nyoungs_modulus_pa = 2e11\npoisson_ratio = 0.3\ndensity_kg_m3 = 7800\n"),
      "u.toml");
  EXPECT_EQ(s.name, "d\xC3\xA4mm \xE3\x80\x81");
  ASSERT_NE(find_material(s, "\xCE\xBD-steel"), nullptr);
}

// U+00A7, U+3001 and U+FE00 lie in the three code-point ranges where toml++'s whitespace test has
// no answer; each, standing where TOML expects whitespace, must be a syntax error on its line.
TEST(SceneUnicode, StrayNonAsciiCharacterIsASyntaxErrorOnItsLine) {
  for (const std::string ch : {"\xC2\xA7", "\xE3\x80\x81", "\xEF\xB8\x80"}) {
    SCOPED_TRACE(ch);
    try {
      (void)parse_scene_string(scene_with("\"a\" " + ch), "u.toml");
      ADD_FAILURE() << "parsed without error";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_NE(std::string(e.what()).find("TOML syntax error"), std::string::npos) << e.what();
    }
  }
}
