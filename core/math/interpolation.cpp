#include "core/math/interpolation.hpp"

#include <cassert>
#include <cmath>

namespace skinlab {

glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b_in, float t) {
  glm::quat b = b_in;
  float cos_theta = glm::dot(a, b);
  if (cos_theta < 0.0f) {
    b = -b;
    cos_theta = -cos_theta;
  }
  if (cos_theta > 0.9995f) {
    // sin(theta) ~ 0: the arc is a line here, and slerp's division would be unstable.
    return glm::normalize(a * (1.0f - t) + b * t);
  }
  const float theta = std::acos(cos_theta);
  const float sin_theta = std::sin(theta);
  const float wa = std::sin((1.0f - t) * theta) / sin_theta;
  const float wb = std::sin(t * theta) / sin_theta;
  return a * wa + b * wb;
}

RigidFrame interpolate(const RigidFrame& a, const RigidFrame& b, float t) {
  return {slerp_shortest(a.rotation, b.rotation, t), glm::mix(a.translation, b.translation, t)};
}

void interpolate(std::span<const RigidFrame> a, std::span<const RigidFrame> b, float t, std::span<RigidFrame> out) {
  assert(a.size() == b.size() && a.size() == out.size());
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = interpolate(a[j], b[j], t);
}

}  // namespace skinlab
