// SPDX-License-Identifier: MIT
#include "scene/scene_error.hpp"

#include <sstream>
#include <utility>

namespace mpsfsi {

std::string SceneLocation::str() const {
  std::ostringstream s;  // (a stream, not string '+': g++ 12 -O3 warns falsely on that, -Wrestrict)
  s << (file.empty() ? std::string("<scene>") : file);
  if (!override_text.empty()) {
    s << ": --set " << override_text;
  } else if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  return s.str();
}

SceneError::SceneError(SceneLocation where, std::string key_path, std::string message, std::string expected)
    : std::runtime_error(where.str() + ": " + message),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)),
      expected_(std::move(expected)) {}

}  // namespace mpsfsi
