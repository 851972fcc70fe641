// SPDX-License-Identifier: MIT
// The one exception the scene parser throws: a message that names the file, line and column, the
// key path and what was expected, e.g.
//   examples/x.toml:12:3: fluid.density_kg_m3 = -5: expected a number > 0 [kg/m^3]
#pragma once

#include <stdexcept>
#include <string>

namespace mpsfsi {

/// Where in the input a problem is. `line`/`column` are 1-based; 0 means unknown (e.g. a problem
/// of the scene as a whole). `override_text` is set when the value came from a `--set` override.
struct SceneLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string override_text;

  /// "file:line:column", "file:line", "file", or "file: --set key=value".
  [[nodiscard]] std::string str() const;
};

class SceneError : public std::runtime_error {
 public:
  /// `message` is what follows the location, e.g. "fluid.density_kg_m3 = -5: expected a number > 0
  /// [kg/m^3]"; `expected` is the bare expectation ("a number > 0 [kg/m^3]"), empty if none applies.
  SceneError(SceneLocation where, std::string key_path, std::string message, std::string expected = {});

  [[nodiscard]] const std::string& file() const { return where_.file; }
  [[nodiscard]] int line() const { return where_.line; }
  [[nodiscard]] int column() const { return where_.column; }
  [[nodiscard]] const SceneLocation& location() const { return where_; }
  /// Dotted path of the offending key ("fluid.density_kg_m3", "body.1.shape"); empty for syntax errors.
  [[nodiscard]] const std::string& key_path() const { return key_path_; }
  /// The message without the location prefix.
  [[nodiscard]] const std::string& message() const { return message_; }
  /// What a valid value looks like, e.g. "a number > 0 [kg/m^3]"; empty where it does not apply.
  [[nodiscard]] const std::string& expected() const { return expected_; }

 private:
  SceneLocation where_;
  std::string key_path_;
  std::string message_;
  std::string expected_;
};

}  // namespace mpsfsi
