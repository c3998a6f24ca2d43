#include "app/viewer/json_value.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"

namespace skinlab::viewer {

namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  JsonValue document() {
    JsonValue v = value();
    space();
    if (i_ != s_.size()) fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw Error("JSON: " + std::string(what) + " at byte " + std::to_string(i_));
  }
  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  bool take(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }
  JsonValue value() {
    if (++depth_ > 64) fail("nesting too deep");
    space();
    if (i_ >= s_.size()) fail("a value expected");
    JsonValue v;
    const char c = s_[i_];
    if (c == '{') {
      v.kind = JsonValue::Kind::object;
      ++i_;
      space();
      if (!take("}")) {
        do {
          space();
          if (i_ >= s_.size() || s_[i_] != '"') fail("a key expected");
          std::string key = string();
          space();
          if (!take(":")) fail("':' expected");
          v.members.emplace_back(std::move(key), value());
          space();
        } while (take(","));
        if (!take("}")) fail("'}' expected");
      }
    } else if (c == '[') {
      v.kind = JsonValue::Kind::array;
      ++i_;
      space();
      if (!take("]")) {
        do v.items.push_back(value());
        while ((space(), take(",")));
        if (!take("]")) fail("']' expected");
      }
    } else if (c == '"') {
      v.kind = JsonValue::Kind::string;
      v.string = string();
    } else if (take("true") || take("false")) {
      v.kind = JsonValue::Kind::boolean;
      v.boolean = s_[i_ - 1] == 'e' && s_[i_ - 2] == 'u';
    } else if (take("null")) {
    } else {
      const std::string number(s_.substr(i_, std::min<std::size_t>(64, s_.size() - i_)));
      char* end = nullptr;
      v.number = std::strtod(number.c_str(), &end);
      if (end == number.c_str()) fail("a value expected");
      v.kind = JsonValue::Kind::number;
      i_ += static_cast<std::size_t>(end - number.c_str());
    }
    --depth_;
    return v;
  }
  std::string string() {
    ++i_;  // the opening quote
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (i_ >= s_.size()) break;
      c = s_[i_++];
      switch (c) {
        case 'n': out.push_back('\n'); break;
        case 't': out.push_back('\t'); break;
        case 'r': out.push_back('\r'); break;
        case 'b': out.push_back('\b'); break;
        case 'f': out.push_back('\f'); break;
        case 'u': {
          if (i_ + 4 > s_.size()) fail("a \\u escape cut short");
          const unsigned code = static_cast<unsigned>(std::strtoul(std::string(s_.substr(i_, 4)).c_str(), nullptr, 16));
          i_ += 4;
          // UTF-8 of the code point (the report's text is ASCII and ✔ / ✘, sent as themselves).
          if (code < 0x80) {
            out.push_back(static_cast<char>(code));
          } else if (code < 0x800) {
            out.push_back(static_cast<char>(0xC0 | (code >> 6)));
            out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
          } else {
            out.push_back(static_cast<char>(0xE0 | (code >> 12)));
            out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
            out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
          }
          break;
        }
        default: out.push_back(c);  // \" \\ \/
      }
    }
    if (!take("\"")) fail("a string without its closing quote");
    return out;
  }

  std::string_view s_;
  std::size_t i_ = 0;
  int depth_ = 0;
};

const JsonValue& null_value() {
  static const JsonValue v;
  return v;
}

}  // namespace

const JsonValue& JsonValue::operator[](std::string_view key) const {
  for (const auto& [k, v] : members)
    if (k == key) return v;
  return null_value();
}

const std::string& JsonValue::text() const { return kind == Kind::string ? string : null_value().string; }

JsonValue parse_json(std::string_view text) { return Parser(text).document(); }

}  // namespace skinlab::viewer
