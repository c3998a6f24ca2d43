#pragma once
// A JSON document read into a tree, for the little the viewer reads of JSON:
// skinlab-cli grade --json's report (lab_grade.hpp). Objects keep their keys in
// order; numbers are doubles; strings are UTF-8 with \uXXXX escapes decoded.
#include <string>
#include <string_view>
#include <vector>

namespace skinlab::viewer {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> items;                            // array
  std::vector<std::pair<std::string, JsonValue>> members;  // object

  // The member called `key` of an object, or a null value.
  const JsonValue& operator[](std::string_view key) const;
  // The string, or "" for anything else (null: a field the report left empty).
  const std::string& text() const;
};

// Throws Error("JSON: ... at byte N") for text that is not one JSON value.
JsonValue parse_json(std::string_view text);

}  // namespace skinlab::viewer
