#include "core/io/line_reader.hpp"

#include "core/io/read_file.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace skinlab {

std::string read_text_file(const std::string& path) {
  std::string text = read_file(path, "text file");
  if (without_bom(text).size() != text.size()) text.erase(0, 3);
  if (text.empty()) throw file_error(path, 1, "the file is empty");
  if (text.back() != '\n') {
    long lines = 1;
    for (const char c : text) lines += c == '\n';
    throw file_error(path, lines, "the file ends inside this line (truncated?)");
  }
  return text;
}

bool LineReader::next() {
  if (rest_.empty()) return false;
  const std::size_t end = rest_.find('\n');
  line_ = rest_.substr(0, end);
  rest_ = end == std::string_view::npos ? std::string_view() : rest_.substr(end + 1);
  if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
  ++number_;
  return true;
}

static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view Fields::token() {
  std::size_t i = 0;
  while (i < rest_.size() && is_space(rest_[i])) ++i;
  std::size_t j = i;
  while (j < rest_.size() && !is_space(rest_[j])) ++j;
  const std::string_view t = rest_.substr(i, j - i);
  rest_ = rest_.substr(j);
  return t;
}

bool Fields::at_end() {
  std::size_t i = 0;
  while (i < rest_.size() && is_space(rest_[i])) ++i;
  rest_ = rest_.substr(i);
  return rest_.empty();
}

std::string_view Fields::required(const char* what) {
  const std::string_view t = token();
  if (t.empty()) throw reader_.error(std::string("missing ") + what);
  return t;
}

float Fields::real(const char* what) {
  const std::string_view t = required(what);
  float x = 0.0f;
  if (!parse_float(t, x)) throw reader_.error(std::string(what) + " '" + std::string(t) + "' is not a number");
  if (!std::isfinite(x)) throw reader_.error(std::string(what) + " is " + std::string(t) + ", not a finite number");
  return x;
}

void Fields::check_real(const char* what) {
  std::string_view rest = rest_;
  const std::string_view t = token();
  if (is_plain_finite_number(t)) return;
  rest_ = rest;
  real(what);
}

bool is_plain_finite_number(std::string_view t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  int digits = 0, leading = 0;  // digits of the mantissa, and those before the point
  bool point = false;
  for (; i < t.size(); ++i) {
    const char c = t[i];
    if (c >= '0' && c <= '9') {
      ++digits;
      if (!point) ++leading;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (digits == 0) return false;
  int exponent = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
    int exponent_digits = 0;
    for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
      if (++exponent_digits > 3) return false;
      exponent = exponent * 10 + (t[i] - '0');
    }
    if (exponent_digits == 0) return false;
    if (negative) exponent = -exponent;
  }
  // Below 10^38 in magnitude stays finite as a float (FLT_MAX is 3.4e38); tiny
  // values round to 0, which is finite too.
  return i == t.size() && leading + exponent <= 38;
}

long Fields::integer(const char* what) {
  const std::string_view t = required(what);
  long x = 0;
  if (!parse_long(t, x)) throw reader_.error(std::string(what) + " '" + std::string(t) + "' is not an integer");
  return x;
}

void Fields::expect_end(const char* expected) {
  if (!at_end()) throw reader_.error("unexpected '" + std::string(token()) + "': the line should hold " + expected);
}

bool parse_float(std::string_view text, float& out) {
  // from_chars takes no leading '+', which some writers emit.
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), end, x);
  if (text.empty() || ptr != end) return false;
  // Out of double's range: below it (a negative exponent) rounds to 0; beyond it is
  // a number, but not a finite one (the caller says so).
  if (ec == std::errc::result_out_of_range) {
    const bool tiny = text.find("e-") != std::string_view::npos || text.find("E-") != std::string_view::npos;
    x = tiny ? 0.0 : std::numeric_limits<double>::infinity();
  } else if (ec != std::errc()) return false;
  // Beyond float's range becomes infinite too (a plain cast would be undefined).
  const double top = std::numeric_limits<float>::max();
  out = x > top    ? std::numeric_limits<float>::infinity()
        : x < -top ? -std::numeric_limits<float>::infinity()
                   : static_cast<float>(x);
  return true;
}

bool parse_long(std::string_view text, long& out) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && ptr == end;
}

std::string_view first_word(std::string_view line, std::string_view& rest) {
  std::size_t i = 0;
  while (i < line.size() && is_space(line[i])) ++i;
  std::size_t j = i;
  while (j < line.size() && !is_space(line[j])) ++j;
  rest = line.substr(j);
  return line.substr(i, j - i);
}

}  // namespace skinlab
