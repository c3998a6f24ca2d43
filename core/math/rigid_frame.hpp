#pragma once
// A rigid frame: a unit quaternion rotation followed by a translation,
// x -> q x q* + t. The lab sheet's joint frame (question 9).
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skinlab {

struct RigidFrame {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order: w, x, y, z
  glm::vec3 translation{0.0f};
};

// a * b: first b, then a (the frame of b expressed in a's parent space).
// q = qa qb, t = ta + qa tb (question 9).
inline RigidFrame operator*(const RigidFrame& a, const RigidFrame& b) {
  return {a.rotation * b.rotation, a.translation + a.rotation * b.translation};
}

// The frame that undoes f: q* and -(q* t).
inline RigidFrame inverse(const RigidFrame& f) {
  const glm::quat qi = glm::conjugate(f.rotation);
  return {qi, -(qi * f.translation)};
}

inline glm::vec3 transform_point(const RigidFrame& f, const glm::vec3& p) { return f.rotation * p + f.translation; }

inline glm::vec3 transform_vector(const RigidFrame& f, const glm::vec3& v) { return f.rotation * v; }

glm::mat4 to_mat4(const RigidFrame& f);

// A rotation of `degrees` about `axis` (any length > 0); exact (w = 0) at 180.
glm::quat axis_angle(const glm::vec3& axis, float degrees);

// Rotation angle in degrees, in [0, 180], of a unit quaternion.
float rotation_angle_degrees(const glm::quat& q);

}  // namespace skinlab
