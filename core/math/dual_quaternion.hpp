#pragma once
// A unit dual quaternion: a rigid frame in the form that blends linearly
// (Kavan, Collins, Zara, O'Sullivan 2007). For the frame x -> q x q* + t:
//   real = q,   dual = 1/2 (0, t) q
// so t = 2 vec(dual real*). Memory: two glm::quat, each stored x, y, z, w, so an
// array of DualQuaternion is the GPU's uniform vec4[2 * joints]: per joint
// real then dual, .xyz the vector part and .w the scalar part.
#include <cmath>
#include <cstddef>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

struct DualQuaternion {
  glm::quat real{1.0f, 0.0f, 0.0f, 0.0f};  // glm constructor order: w, x, y, z
  glm::quat dual{0.0f, 0.0f, 0.0f, 0.0f};
};

static_assert(sizeof(DualQuaternion) == 8 * sizeof(float), "two vec4 per joint");
static_assert(offsetof(glm::quat, x) == 0 && offsetof(glm::quat, w) == 3 * sizeof(float),
              "glm::quat stored x, y, z, w (GLM_FORCE_QUAT_DATA_WXYZ must not be defined)");

inline DualQuaternion to_dual_quaternion(const RigidFrame& f) {
  const glm::quat t(0.0f, f.translation.x, f.translation.y, f.translation.z);
  return {f.rotation, 0.5f * (t * f.rotation)};
}

// The translation of a unit dual quaternion: 2 vec(dual real*).
inline glm::vec3 translation(const DualQuaternion& d) {
  const glm::quat t = d.dual * glm::conjugate(d.real);
  return 2.0f * glm::vec3(t.x, t.y, t.z);
}

// Back to a frame; `d` must be unit (normalize() first after a blend).
inline RigidFrame to_rigid_frame(const DualQuaternion& d) { return {d.real, translation(d)}; }

// a * b: first b, then a, as for RigidFrame.
inline DualQuaternion operator*(const DualQuaternion& a, const DualQuaternion& b) {
  return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

inline DualQuaternion operator+(const DualQuaternion& a, const DualQuaternion& b) {
  return {a.real + b.real, a.dual + b.dual};
}

inline DualQuaternion operator*(float s, const DualQuaternion& d) { return {s * d.real, s * d.dual}; }

// The quaternion conjugate of both parts: for a unit dual quaternion, its inverse.
inline DualQuaternion conjugate(const DualQuaternion& d) { return {glm::conjugate(d.real), glm::conjugate(d.dual)}; }

// The nearest unit dual quaternion: both parts divided by |real|, then the dual's
// component along the real removed (a unit one has real . dual = 0). |real| > 0.
inline DualQuaternion normalize(const DualQuaternion& d) {
  const float inv = 1.0f / glm::length(d.real);
  const glm::quat r = inv * d.real;
  const glm::quat e = inv * d.dual;
  return {r, e - glm::dot(r, e) * r};
}

// For a unit dual quaternion.
inline glm::vec3 transform_point(const DualQuaternion& d, const glm::vec3& p) { return d.real * p + translation(d); }

inline glm::vec3 transform_vector(const DualQuaternion& d, const glm::vec3& v) { return d.real * v; }

// A similarity x -> s (q x q*) + t (a rotation with a uniform scale s > 0) in the
// same eight numbers: the unit dual quaternion of (q, t) times sqrt(s), so
// |real|^2 = s. The scale reads back to float rounding whatever t is (a unit
// one's real . dual is only zero to within |t| times the rounding), a sign flip
// keeps it, and the GPU's array stays two vec4 a joint. translation() and
// transform_point() want the unit one: without_scale() first.
inline DualQuaternion with_scale(const DualQuaternion& unit, float s) {
  const float root = std::sqrt(s);
  return {root * unit.real, root * unit.dual};
}
// The s of with_scale: |real|^2, 1 for a rigid one.
inline float scale_of(const DualQuaternion& d) { return glm::dot(d.real, d.real); }
// The unit dual quaternion with_scale started from.
inline DualQuaternion without_scale(const DualQuaternion& d) {
  const float inv = 1.0f / glm::length(d.real);
  return {inv * d.real, inv * d.dual};
}

}  // namespace skinlab
