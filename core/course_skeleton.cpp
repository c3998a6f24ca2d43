// The course's .skeleton (bind pose) and .names files.
#include <cmath>
#include <unordered_set>

#include "core/course_format.hpp"

namespace skinlab {

glm::quat normalized_quaternion(const LineReader& reader, float x, float y, float z, float w) {
  const double norm = std::sqrt(double(x) * x + double(y) * y + double(z) * z + double(w) * w);
  // The course stores rotations unnormalized (its animation's norms run from 0.11 to 1.22); only a quaternion
  // with no length at all says nothing about a rotation.
  if (!(norm > 1e-6)) throw reader.error("the quaternion (" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                                         std::to_string(z) + ", " + std::to_string(w) + ") has zero length");
  const auto s = static_cast<float>(1.0 / norm);
  return glm::quat(w * s, x * s, y * s, z * s);
}

std::vector<CourseSkeletonLine> read_course_skeleton_lines(const std::string& path) {
  const std::string text = read_course_text(path);
  std::vector<CourseSkeletonLine> lines;
  LineReader r(path, text);
  while (r.next()) {
    std::string_view rest;
    const std::string_view word = first_word(r.line(), rest);
    if (word.empty() || word[0] == '#') continue;
    Fields f(r, r.line());
    CourseSkeletonLine line;
    const long parent = f.integer("parent");
    const long joint = static_cast<long>(lines.size());
    if (parent < -1 || parent >= joint)
      throw r.error("joint " + std::to_string(joint) + " has parent " + std::to_string(parent) +
                    ", which is neither -1 (a root) nor an earlier joint");
    line.parent = static_cast<int>(parent);
    line.xyz.x = f.real("x");
    line.xyz.y = f.real("y");
    line.xyz.z = f.real("z");
    const float qx = f.real("qx"), qy = f.real("qy"), qz = f.real("qz"), qw = f.real("qw");
    f.expect_end("parent x y z qx qy qz qw");
    line.rotation = normalized_quaternion(r, qx, qy, qz, qw);
    lines.push_back(line);
  }
  if (lines.empty()) throw file_error(path, r.number(), "no joints (only comments)");
  return lines;
}

RigidFrame course_bind_frame(const CourseSkeletonLine& line) {
  // B x = q (x + t): translation first, then the rotation (see the header).
  return {line.rotation, line.rotation * line.xyz};
}

CourseSkeleton read_course_skeleton(const std::string& path) {
  CourseSkeleton s;
  for (const CourseSkeletonLine& line : read_course_skeleton_lines(path)) {
    s.parents.push_back(line.parent);
    s.bind_global.push_back(course_bind_frame(line));
  }
  return s;
}

std::vector<std::string> read_course_names(const std::string& path, int joint_count) {
  const std::string text = read_course_text(path);
  std::vector<std::string> names;
  std::unordered_set<std::string> seen;
  LineReader r(path, text);
  while (r.next()) {
    std::string_view rest;
    const std::string_view word = first_word(r.line(), rest);
    if (!word.empty() && word[0] == '#') continue;
    std::string_view name = r.line();
    while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
    if (name.empty()) throw r.error("empty joint name");
    if (static_cast<int>(names.size()) == joint_count)
      throw r.error("more names than the skeleton's " + std::to_string(joint_count) + " joints");
    if (!seen.insert(std::string(name)).second) throw r.error("joint name '" + std::string(name) + "' given twice");
    names.emplace_back(name);
  }
  if (static_cast<int>(names.size()) != joint_count)
    throw file_error(path, r.number(), std::to_string(names.size()) + " names for the skeleton's " +
                                           std::to_string(joint_count) + " joints");
  return names;
}

}  // namespace skinlab
