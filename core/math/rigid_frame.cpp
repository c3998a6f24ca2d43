#include "core/math/rigid_frame.hpp"

#include <cmath>

namespace skinlab {

glm::mat4 to_mat4(const RigidFrame& f) {
  glm::mat4 m = glm::mat4_cast(f.rotation);
  m[3] = glm::vec4(f.translation, 1.0f);
  return m;
}

glm::quat axis_angle(const glm::vec3& axis, float degrees) {
  return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

float rotation_angle_degrees(const glm::quat& q) {
  const float w = std::fmin(1.0f, std::fabs(q.w) / glm::length(q));
  return glm::degrees(2.0f * std::acos(w));
}

}  // namespace skinlab
