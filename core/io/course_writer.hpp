#pragma once
// Writing the course's formats, the readers' counterparts: .obj with one "sk" line
// per v (course_obj.hpp), .skeleton (course_skeleton.hpp), .names (course_names.hpp)
// and .animations (course_animation.hpp). The texts are built from double-precision
// numbers in a chosen fixed format, so that a generator (tools/catgen) writes the
// same bytes every time, and a Model (skinlab-cli weights) writes numbers that read
// back to the same floats.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model/model.hpp"

namespace skinlab {

// `decimals` >= 0: fixed-point, rounded to that many decimals, trailing zeros (and
// a trailing point) dropped; < 0 (kExactFloat): "%.9g", which reads back to the same
// float. Never "-0".
inline constexpr int kExactFloat = -1;
std::string course_number(double x, int decimals);

struct CourseObjDecimals {
  int position = kExactFloat, normal = kExactFloat, uv = kExactFloat, weight = kExactFloat;
};
struct CourseObjContent {
  std::string comment;                         // the first line, after "# " (none when empty)
  std::vector<glm::dvec3> positions, normals;  // one normal per position
  std::vector<glm::dvec2> uvs;                 // one per position, or none
  // One row of kMaxInfluences (joint, weight) pairs per position.
  std::vector<std::array<std::pair<int, double>, kMaxInfluences>> weights;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // from 0; written v/vt/vn (v//vn without uvs)
  CourseObjDecimals decimals;
};
// "v" lines, then "vn", "vt", "sk" and "f".
std::string course_obj_text(const CourseObjContent& c);

// One .skeleton line: parent, then the frame as course_bind_frame reads it back
// (x y z in the joint's rotated axes, then qx qy qz qw).
struct CourseJointLine {
  int parent = -1;
  glm::dvec3 xyz{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
};
// `comment` is written as a whole line when not empty ("# ..." included by the caller).
std::string course_skeleton_text(std::span<const CourseJointLine> lines, const std::string& comment, int decimals,
                                 int rotation_decimals);

// One name a line.
std::string course_names_text(std::span<const std::string> names);

// frames[k][j]: joint j's local frame in key k. "# fps N" when fps > 0, then a
// "# frame k" block per key of "x y z qx qy qz qw" lines.
struct CourseLocalFrame {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
};
std::string course_animation_text(const std::vector<std::vector<CourseLocalFrame>>& frames, double fps,
                                  const std::string& comment, int decimals, int rotation_decimals);

// `model` in the course's formats in `directory` (which must exist): STEM.obj with its
// weights as sk lines, STEM.skeleton (its bind pose), STEM.names, CLIP.animations for
// each clip (an imported clip sampled at its rate; joint scale is not kept), and its
// PNG texture copied as STEM.png when it has one; numbers kExactFloat. Returns the
// paths written. Each file is written whole or not at all (atomic_write.hpp); throws
// Error naming the file.
std::vector<std::string> write_course_model(const std::string& directory, const std::string& stem, const Model& model);

}  // namespace skinlab
