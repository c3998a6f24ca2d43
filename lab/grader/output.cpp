#include "lab/grader/output.hpp"

#include <cmath>
#include <cstdio>

namespace skinlab::grader {

void Output::add(std::string label, std::vector<double> values, double tolerance, std::string input) {
  items.push_back({std::move(label), std::move(values), tolerance, false, std::move(input)});
}

void Output::add(std::string label, const glm::vec3& v, double tolerance, std::string input) {
  add(std::move(label), std::vector<double>{v.x, v.y, v.z}, tolerance, std::move(input));
}

void Output::add_rotation(std::string label, const glm::quat& q, double tolerance, std::string input) {
  items.push_back({std::move(label), {q.w, q.x, q.y, q.z}, tolerance, true, std::move(input)});
}

void Output::add_number(std::string label, double value, double tolerance, std::string input) {
  add(std::move(label), std::vector<double>{value}, tolerance, std::move(input));
}

void Output::add_count(std::string label, std::size_t n) { add_number(std::move(label), static_cast<double>(n), 0.0); }

namespace {

bool within(const std::vector<double>& a, const std::vector<double>& b, double tolerance, double sign) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::fabs(a[i] - sign * b[i]) <= tolerance)) return false;
  return true;
}

}  // namespace

bool same_item(const Item& expected, const Item& got) {
  if (expected.label != got.label || expected.values.size() != got.values.size()) return false;
  if (within(expected.values, got.values, expected.tolerance, 1.0)) return true;
  return expected.rotation && within(expected.values, got.values, expected.tolerance, -1.0);
}

int first_difference(const Output& expected, const Output& got) {
  for (std::size_t i = 0; i < expected.items.size(); ++i)
    if (i >= got.items.size() || !same_item(expected.items[i], got.items[i])) return static_cast<int>(i);
  return got.items.size() > expected.items.size() ? static_cast<int>(expected.items.size()) : -1;
}

bool same_output(const Output& a, const Output& b) { return first_difference(a, b) < 0; }

std::string format_values(const std::vector<double>& values, double tolerance) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    char buf[32];
    const double v = values[i] == 0.0 || std::fabs(values[i]) < 0.1 * tolerance ? 0.0 : values[i];  // no "-0"
    std::snprintf(buf, sizeof buf, "%.6g", v);
    text += (i ? ", " : "") + std::string(buf);
  }
  return values.size() == 1 ? text : "(" + text + ")";
}

std::string format(const glm::vec3& v) { return format_values({v.x, v.y, v.z}); }
std::string format(const glm::quat& q) { return format_values({q.w, q.x, q.y, q.z}); }

}  // namespace skinlab::grader
