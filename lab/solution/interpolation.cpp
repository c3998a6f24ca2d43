// Time and interpolation (part 3.4 of the sheet): Q15, Q21, Q22, Q23.
#include <cmath>

#include "lab.hpp"

namespace lab {

int current_key(int elapsed_ms, int key_duration_ms, int key_count) {
  // One key every key_duration_ms, back to 0 after the last.
  return (elapsed_ms / key_duration_ms) % key_count;
}

glm::vec3 lerp(const glm::vec3& p1, const glm::vec3& p2, float alpha) { return (1.0f - alpha) * p1 + alpha * p2; }

glm::quat slerp(const glm::quat& q1, const glm::quat& q2_in, float alpha) {
  // q2 and -q2 are the same rotation: take the one on q1's side, the shorter arc.
  glm::quat q2 = q2_in;
  float cos_theta = glm::dot(q1, q2);
  if (cos_theta < 0.0f) {
    q2 = -q2;
    cos_theta = -cos_theta;
  }
  if (cos_theta > 0.9995f) return glm::normalize((1.0f - alpha) * q1 + alpha * q2);  // nearly equal
  const float theta = std::acos(cos_theta);
  return (std::sin((1.0f - alpha) * theta) * q1 + std::sin(alpha * theta) * q2) / std::sin(theta);
}

skeleton_geometry interpolated(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {
  skeleton_geometry result(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) {
    result[j].translation = lerp(a[j].translation, b[j].translation, alpha);
    result[j].rotation = slerp(a[j].rotation, b[j].rotation, alpha);
  }
  return result;
}

skeleton_geometry pose_at(const skeleton_animation& animation, const skeleton_parent_id& parent_id, int key,
                          float alpha) {
  const std::size_t k = static_cast<std::size_t>(key);
  const std::size_t next = (k + 1) % animation.size();  // looping: after the last key, key 0
  // Interpolate the local frames, then go global.
  return local_to_global(interpolated(animation[k], animation[next], alpha), parent_id);
}

}  // namespace lab
