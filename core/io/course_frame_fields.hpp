#pragma once
// The "x y z qx qy qz qw" that both the .skeleton and the .animations lines end with.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/io/line_reader.hpp"

namespace skinlab {

struct XyzQuaternion {
  glm::vec3 xyz{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // normalized
};

// Reads the seven numbers from `fields`, then expects the end of the line (`form`
// names the whole line in the message). The course stores rotations unnormalized
// (its animation's norms run from 0.11 to 1.22): they are normalized here, and only
// a quaternion of zero length is an error.
XyzQuaternion read_xyz_quaternion(const LineReader& reader, Fields& fields, const char* form);

}  // namespace skinlab
