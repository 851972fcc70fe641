// SPDX-License-Identifier: MIT
#include "io/json_writer.hpp"

#include "unit/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

using namespace mpsfsi;

// Fact: RFC 8259 escaping of quote, backslash and control characters; UTF-8 passes through.
TEST(JsonWriter, StringEscapingFollowsRfc8259) {
  EXPECT_EQ(json_quote("plain"), "\"plain\"");
  EXPECT_EQ(json_quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_quote("l1\nl2\tx\r\b\f"), "\"l1\\nl2\\tx\\r\\b\\f\"");
  EXPECT_EQ(json_quote(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  EXPECT_EQ(json_quote(std::string("nul\0!", 5)), "\"nul\\u0000!\"");
  EXPECT_EQ(json_quote("\xc3\xa9 \xe2\x82\xac"), "\"\xc3\xa9 \xe2\x82\xac\"");  // "é €"
  EXPECT_EQ(json_quote("a/b"), "\"a/b\"");
}

// Fact: doubles are written in a form that reads back to the identical double.
TEST(JsonWriter, NumbersRoundTripAtFullPrecision) {
  const double values[] = {0.1, 1.0 / 3.0, std::numbers::pi, 6.02214076e23, -1.602176634e-19, 5e-324, 1.7976931348623157e308,
                           9.80665, 0.0};
  for (const double x : values) {
    const std::string text = JsonValue(x).to_string();
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
  EXPECT_EQ(JsonValue(0.1).to_string(), "0.1");
  EXPECT_EQ(JsonValue(std::int64_t{9007199254740993}).to_string(), "9007199254740993");  // 2^53 + 1, exact
  EXPECT_EQ(JsonValue(-42).to_string(), "-42");
  // Above INT64_MAX an unsigned value becomes the nearest double, 2^64, not a wrapped negative.
  EXPECT_EQ(std::strtod(JsonValue(std::numeric_limits<std::uint64_t>::max()).to_string().c_str(), nullptr), 0x1p64);
}

// Fact: JSON has no NaN/Inf; they become null without throwing.
TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
  EXPECT_EQ(JsonValue(std::numeric_limits<double>::quiet_NaN()).to_string(), "null");
  EXPECT_EQ(JsonValue(std::numeric_limits<double>::infinity()).to_string(), "null");
  EXPECT_EQ(JsonValue(-std::numeric_limits<double>::infinity()).to_string(), "null");
}

// Fact: objects keep insertion order, replacing a key keeps its position, and the pretty and
// compact layouts are exactly as specified.
TEST(JsonWriter, ObjectsKeepInsertionOrderAndFormatExactly) {
  JsonValue doc = JsonValue::object();
  doc["zeta"] = 1;
  doc["alpha"] = "text";
  doc["list"].push_back(true);
  doc["list"].push_back(nullptr);
  doc["list"].push_back(2.5);
  doc["empty_array"] = JsonValue::array();
  doc["empty_object"] = JsonValue::object();
  doc.set("zeta", false);  // replaces in place
  EXPECT_EQ(doc.size(), 5u);
  EXPECT_EQ(doc.to_string(0), R"({"zeta":false,"alpha":"text","list":[true,null,2.5],"empty_array":[],"empty_object":{}})");
  EXPECT_EQ(doc.to_string(2),
            "{\n"
            "  \"zeta\": false,\n"
            "  \"alpha\": \"text\",\n"
            "  \"list\": [\n"
            "    true,\n"
            "    null,\n"
            "    2.5\n"
            "  ],\n"
            "  \"empty_array\": [],\n"
            "  \"empty_object\": {}\n"
            "}");
  ASSERT_NE(doc.find("alpha"), nullptr);
  EXPECT_EQ(doc.find("missing"), nullptr);
}

// Fact: adding a member to an array (or an element to an object) is a logic error, not silent.
TEST(JsonWriter, TypeMisuseThrows) {
  JsonValue arr = JsonValue::array();
  EXPECT_THROW(arr["key"], std::logic_error);
  JsonValue obj = JsonValue::object();
  EXPECT_THROW(obj.push_back(1), std::logic_error);
}

// Fact: write_json_atomically writes the pretty text plus a final newline.
TEST(JsonWriter, WriteAtomicallyWritesTextAndNewline) {
  mpsfsi::test::TempDir dir;
  JsonValue doc;
  doc["steps"] = 12;
  write_json_atomically(dir.path() / "summary.json", doc);
  EXPECT_EQ(mpsfsi::test::read_text(dir.path() / "summary.json"), "{\n  \"steps\": 12\n}\n");
}
