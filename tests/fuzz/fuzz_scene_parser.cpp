// SPDX-License-Identifier: MIT
// libFuzzer target on the scene parser and validator (tools/fuzz.sh builds and runs it; see
// docs/reliability.md). The input is the text of a scene file; its lines that start with
// "# set: " (the header convention of tests/unit/scene/bad/) are also applied as `--set`
// overrides, so the override path is fuzzed too.
//
// Properties checked (anything else is a bug the fuzzer reports):
//   * parse_scene_string returns a Scene or throws SceneError; any other exception aborts;
//   * a SceneError names the file label given and has a non-empty message;
//   * a Scene reads back from its resolved TOML to the same Scene, and the resolved TOML is a
//     fixed point (the guarantee stated in scene_parser.hpp);
//   * crashes, hangs (-timeout) and AddressSanitizer / UndefinedBehaviorSanitizer reports are
//     caught by libFuzzer itself.
#include "scene/scene_parser.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr const char* kLabel = "fuzz.toml";

[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scene_parser: %s\n%s\n", what, detail.c_str());
  std::abort();
}

std::vector<std::string> overrides_of(std::string_view text) {
  std::vector<std::string> out;
  constexpr std::string_view tag = "# set: ";
  std::size_t start = 0;
  while (start < text.size() && out.size() < 8) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (line.substr(0, tag.size()) == tag) out.emplace_back(line.substr(tag.size()));
    start = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> overrides = overrides_of(text);
  mpsfsi::Scene scene;
  try {
    scene = mpsfsi::parse_scene_string(text, kLabel, overrides);
  } catch (const mpsfsi::SceneError& e) {
    if (e.file() != kLabel || e.message().empty()) bug("SceneError without file label or message", e.what());
    return 0;
  } catch (const std::exception& e) {
    bug("exception other than SceneError", e.what());
  } catch (...) {
    bug("exception other than SceneError", "(not a std::exception)");
  }
  // A valid scene: its resolved TOML must read back to the same scene.
  try {
    const mpsfsi::Scene again = mpsfsi::parse_scene_string(scene.resolved_toml, "resolved.toml");
    if (!(mpsfsi::without_origin(again) == mpsfsi::without_origin(scene)))
      bug("resolved TOML reads back to a different Scene", scene.resolved_toml);
    if (again.resolved_toml != scene.resolved_toml)
      bug("resolved TOML is not a fixed point", scene.resolved_toml + "\n----\n" + again.resolved_toml);
  } catch (const mpsfsi::SceneError& e) {
    bug("resolved TOML of a valid scene is rejected", std::string(e.what()) + "\n----\n" + scene.resolved_toml);
  }
  return 0;
}
