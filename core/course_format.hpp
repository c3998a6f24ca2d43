#pragma once
// Readers for the course's file formats, one per file (the cat of ../shared/tp-cat):
//   .obj        v / vt / vn / f through tinyobjloader, plus one "sk j0 w0 ... j5 w5" line per v
//   .skeleton   one joint a line: "parent x y z qx qy qz qw", the bind pose (see read_course_skeleton)
//   .animations "# frame k" blocks of one "x y z qx qy qz qw" line per joint, local frames
//   .names      one joint name a line, in skeleton order
// Lines starting with '#' are comments everywhere ("# frame k" and "# fps N" mean
// something in .animations). Each reader throws skinlab::Error naming the file and
// line at fault and returns nothing partial.
#include <string>
#include <vector>

#include "core/clip.hpp"
#include "core/course_text.hpp"
#include "core/mesh.hpp"
#include "core/rigid_frame.hpp"
#include "core/skin_weights.hpp"

namespace skinlab {

struct CourseMesh {
  // One entry per `v` line, in the file's order: uvs and normals are those the
  // faces give each v (the course's faces use the same index for v, vt and vn).
  Mesh mesh;
  SkinWeights weights;  // normalized rows, one per v
  // Range of the per-v weight sums as written, before normalization.
  float weight_sum_min = 1.0f;
  float weight_sum_max = 1.0f;
};

// `joint_count` bounds the sk joint indices. Corners that give one v differing vt or
// vn indices are accepted while the values agree; two different uvs or normals for
// one v cannot be kept per v and are an error. A v no face gives a normal gets the
// area-weighted normal of its triangles; no vt at all leaves mesh.uvs empty.
CourseMesh read_course_obj(const std::string& path, int joint_count);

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
// tests/core/test_course_cat.cpp: read this way, the bind pose's local frames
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

// One clip of `joint_count` joints named `name`. Frame blocks must each hold one
// line per joint; without "# frame" headers the line count must be a multiple of
// the joint count. "# fps N" sets the rate, otherwise `default_fps`: the course's
// cat has no rate in its file, and 30 fps plays its 299 frames in 9.9 s with a
// median joint turn of 2.4 degrees a frame (73 degrees/s), a natural pace.
// Quaternions are normalized (the course's animation has norms from 0.11 to 1.22); their
// signs are kept as written, since interpolation takes the short way anyway.
Clip read_course_animation(const std::string& path, int joint_count, const std::string& name,
                           float default_fps = 30.0f);

// One name per joint, trimmed; empty or repeated names are errors.
std::vector<std::string> read_course_names(const std::string& path, int joint_count);

// Normalizes a quaternion read from `reader`'s current line; a zero-length one
// (no rotation at all) is an error there.
glm::quat normalized_quaternion(const LineReader& reader, float x, float y, float z, float w);

}  // namespace skinlab
