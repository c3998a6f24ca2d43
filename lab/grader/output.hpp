#pragma once
// What a check compares: a function's output on one case as a list of labelled
// items ("joint 2 translation": 3 numbers), each with its tolerance. The
// reference's output, the student's and each known mistake's are built by the
// same code from their answers, so they line up item by item; a size comes
// first ("number of joints"), so outputs of different sizes differ there.
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skinlab::grader {

struct Item {
  std::string label;           // "joint 2 translation"
  std::vector<double> values;  // NaN never equals anything
  double tolerance = 0.0;      // the largest difference per value that is still equal
  bool rotation = false;       // a unit quaternion (w, x, y, z): q and -q are equal
  std::string input = {};      // the inputs behind this item, when they are its own ("vertex 12 at (...)")
};

struct Output {
  std::vector<Item> items;

  void add(std::string label, std::vector<double> values, double tolerance, std::string input = {});
  void add(std::string label, const glm::vec3& v, double tolerance, std::string input = {});
  void add_rotation(std::string label, const glm::quat& q, double tolerance, std::string input = {});
  void add_number(std::string label, double value, double tolerance, std::string input = {});
  void add_count(std::string label, std::size_t n);
};

// Whether two items hold the same values within the expected item's tolerance.
bool same_item(const Item& expected, const Item& got);
// The index of the first item where `got` differs from `expected`, or -1 when
// none does (a missing item differs).
int first_difference(const Output& expected, const Output& got);
bool same_output(const Output& a, const Output& b);

// "(1, 0, 25)", "3": values as a person reads them (6 significant digits); with a
// tolerance, a value within a tenth of it from 0 shows as 0 (rounding, not a result).
std::string format_values(const std::vector<double>& values, double tolerance = 0.0);
std::string format(const glm::vec3& v);
std::string format(const glm::quat& q);  // "(w, x, y, z)"

}  // namespace skinlab::grader
