#include "core/math/rigid_frame.hpp"

#include <cmath>

namespace skinlab {

glm::mat4 to_mat4(const RigidFrame& f) {
  glm::mat4 m = glm::mat4_cast(f.rotation);
  m[3] = glm::vec4(f.translation, 1.0f);
  return m;
}

glm::quat axis_angle(const glm::vec3& axis, float degrees) {
  // The half angle's cosine and sine, exact where one of them is 0 (a turn by a
  // multiple of 180 degrees): float cos(90 degrees) is -4.4e-8, not 0, and that
  // sign decides the hemisphere dual quaternion skinning blends in.
  const double half = 0.5 * static_cast<double>(degrees);
  const double quarter_turns = half / 90.0;
  double c = std::cos(half * 3.14159265358979323846 / 180.0), s = std::sin(half * 3.14159265358979323846 / 180.0);
  if (quarter_turns == std::floor(quarter_turns)) {
    const long k = static_cast<long>(std::fmod(quarter_turns, 4.0) + 4.0) % 4;
    c = k == 0 ? 1.0 : k == 2 ? -1.0 : 0.0;
    s = k == 1 ? 1.0 : k == 3 ? -1.0 : 0.0;
  }
  const glm::vec3 u = glm::normalize(axis);
  return glm::quat(static_cast<float>(c), static_cast<float>(s) * u);
}

float rotation_angle_degrees(const glm::quat& q) {
  const float w = std::fmin(1.0f, std::fabs(q.w) / glm::length(q));
  return glm::degrees(2.0f * std::acos(w));
}

}  // namespace skinlab
