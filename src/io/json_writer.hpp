// SPDX-License-Identifier: MIT
// A tiny JSON document model for machine-readable outputs (summary.json): null, bool, number,
// string, array and object (keys kept in insertion order). Writing only; no parser.
//
// Numbers: integers (from integral C++ types) are written exactly; doubles are written in the
// shortest form that reads back to the same double (std::to_chars), so no precision is lost.
// JSON has no NaN or infinity: non-finite doubles are written as null. Strings are escaped per
// RFC 8259 (quote, backslash and control characters; UTF-8 bytes pass through).
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace mpsfsi {

class JsonValue {
 public:
  enum class Type : std::uint8_t { Null, Bool, Integer, Number, String, Array, Object };

  JsonValue() = default;  ///< null
  JsonValue(std::nullptr_t) {}
  JsonValue(bool b) : type_(Type::Bool), bool_(b) {}
  JsonValue(double x) : type_(Type::Number), number_(x) {}
  JsonValue(float x) : JsonValue(static_cast<double>(x)) {}
  /// Integers are exact; an unsigned value above INT64_MAX is stored as a double.
  template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool>, int> = 0>
  JsonValue(I i) : type_(Type::Integer), integer_(static_cast<std::int64_t>(i)) {
    if constexpr (std::is_unsigned_v<I> && sizeof(I) >= sizeof(std::int64_t)) {
      if (i > static_cast<I>(std::numeric_limits<std::int64_t>::max())) {
        type_ = Type::Number;
        number_ = static_cast<double>(i);
      }
    }
  }
  JsonValue(std::string s) : type_(Type::String), string_(std::move(s)) {}
  JsonValue(std::string_view s) : JsonValue(std::string(s)) {}
  JsonValue(const char* s) : JsonValue(std::string(s)) {}

  [[nodiscard]] static JsonValue array() { return JsonValue(Type::Array); }
  [[nodiscard]] static JsonValue object() { return JsonValue(Type::Object); }

  [[nodiscard]] Type type() const { return type_; }
  [[nodiscard]] bool is_null() const { return type_ == Type::Null; }

  /// Append to an array (a null value becomes an empty array first). Returns the new element.
  JsonValue& push_back(JsonValue v);
  /// Set key in an object (a null value becomes an empty object first). An existing key keeps its
  /// position and gets the new value. Returns the stored value.
  JsonValue& set(const std::string& key, JsonValue v);
  /// Object member, inserted as null if absent (a null value becomes an empty object first).
  JsonValue& operator[](const std::string& key);
  /// Object member or nullptr.
  [[nodiscard]] const JsonValue* find(const std::string& key) const;
  /// Number of array elements or object members (0 for scalars).
  [[nodiscard]] std::size_t size() const { return items_.size(); }

  /// JSON text. indent > 0: pretty-printed with that many spaces per level; indent <= 0: compact.
  [[nodiscard]] std::string to_string(int indent = 2) const;

 private:
  explicit JsonValue(Type t) : type_(t) {}
  void write(std::string& out, int indent, int depth) const;

  Type type_ = Type::Null;
  bool bool_ = false;
  std::int64_t integer_ = 0;
  double number_ = 0;
  std::string string_;
  std::vector<std::string> keys_;   // object keys, parallel to items_
  std::vector<JsonValue> items_;    // array elements or object values
};

/// `s` as a quoted JSON string literal.
[[nodiscard]] std::string json_quote(std::string_view s);

/// Shortest decimal text that reads back to exactly `x` ("nan", "inf", "-inf" for non-finite
/// values); used for JSON numbers and CSV cells.
[[nodiscard]] std::string shortest_real(double x);

/// Write value.to_string(indent) plus a newline to `path` atomically.
void write_json_atomically(const std::filesystem::path& path, const JsonValue& value, int indent = 2);

}  // namespace mpsfsi
