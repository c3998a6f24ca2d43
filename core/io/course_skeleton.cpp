#include "core/io/course_skeleton.hpp"

#include "core/io/course_frame_fields.hpp"
#include "core/io/line_reader.hpp"

namespace skinlab {

std::vector<CourseSkeletonLine> read_course_skeleton_lines(const std::string& path) {
  const std::string text = read_text_file(path);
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
    const XyzQuaternion frame = read_xyz_quaternion(r, f, "parent x y z qx qy qz qw");
    line.xyz = frame.xyz;
    line.rotation = frame.rotation;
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

}  // namespace skinlab
