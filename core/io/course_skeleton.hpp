#pragma once
// The course's .skeleton: one joint a line, "parent x y z qx qy qz qw", the bind pose
// (read as course_bind_frame says). '#' starts a comment line. Throws skinlab::Error
// naming the file and line at fault and returns nothing partial.
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

// A .skeleton line as written: parent and the frame's numbers, quaternion normalized.
struct CourseSkeletonLine {
  int parent = -1;
  glm::vec3 xyz{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};
std::vector<CourseSkeletonLine> read_course_skeleton_lines(const std::string& path);

// The bind frame B_j that a .skeleton line stands for. The file does NOT hold the
// frames the way .animations does (x -> q x + t, local to the parent): each line is
// the joint's GLOBAL bind frame with the translation applied first,
//   B_j x = q (x + t),   so   B_j = (q, q t)   and   B_j^-1 = (q*, -t),
// that is, (x y z) is the joint's position expressed in its own rotated axes (the
// negated translation of the inverse bind frame). Evidence, in
// tests/core/io/test_course_cat.cpp: read this way, the bind pose's local frames
// B_parent^-1 B_j have the bone lengths of the animation's local translations, each
// joint lies inside the box of the vertices it drives, and the animated cat keeps its
// edge lengths within 5%; the other readings (global q x + t, local q x + t, inverse
// frames) miss the vertices by tens of units and stretch edges by 300% or more.
RigidFrame course_bind_frame(const CourseSkeletonLine& line);

struct CourseSkeleton {
  std::vector<int> parents;
  std::vector<RigidFrame> bind_global;  // B_j, by course_bind_frame
};
CourseSkeleton read_course_skeleton(const std::string& path);

}  // namespace skinlab
