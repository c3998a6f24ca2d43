#include "gpu/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace skinlab::gpu {

namespace {
glm::vec3 direction_to_eye(const OrbitCamera& c) {
  const float yaw = glm::radians(c.yaw_degrees), pitch = glm::radians(c.pitch_degrees);
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}
}  // namespace

glm::vec3 eye_position(const OrbitCamera& c) { return c.target + c.distance * direction_to_eye(c); }

glm::mat4 view_matrix(const OrbitCamera& c) {
  return glm::lookAt(eye_position(c), c.target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 projection_matrix(const OrbitCamera& c, float aspect) {
  const float near_plane = std::max(c.distance * 0.01f, 1e-4f);
  const float far_plane = c.distance * 100.0f;
  return glm::perspective(glm::radians(c.fov_y_degrees), aspect > 0.0f ? aspect : 1.0f, near_plane, far_plane);
}

namespace {

struct CameraAxes {
  glm::vec3 back, right, up;  // back points from the target to the eye
  float tan_x, tan_y;         // half fields of view
};

CameraAxes axes_of(const OrbitCamera& c, float aspect) {
  CameraAxes a;
  a.back = direction_to_eye(c);
  a.right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), a.back));
  a.up = glm::cross(a.back, a.right);
  a.tan_y = std::tan(glm::radians(c.fov_y_degrees) * 0.5f);
  a.tan_x = a.tan_y * (aspect > 0.0f ? aspect : 1.0f);
  return a;
}

// The nearest eye distance from c.target that keeps every point in view: a point
// at (x, y, z) in camera axes needs distance >= z + |x| / tan_x (and so for y).
float fit_distance(const OrbitCamera& c, const CameraAxes& a, std::span<const glm::vec3> points) {
  float distance = 1e-3f;
  for (const glm::vec3& p : points) {
    const glm::vec3 d = p - c.target;
    distance = std::max(distance, glm::dot(d, a.back) + std::max(std::abs(glm::dot(d, a.right)) / a.tan_x,
                                                                 std::abs(glm::dot(d, a.up)) / a.tan_y));
  }
  return distance * 1.08f;  // a margin round the model
}

}  // namespace

OrbitCamera frame_points(std::span<const glm::vec3> points, float aspect) {
  OrbitCamera c;
  if (points.empty()) return c;
  const CameraAxes a = axes_of(c, aspect);
  c.target = compute_bounds({points.begin(), points.end()}).center();
  c.distance = fit_distance(c, a, points);
  // Then twice: centre the points' projection on the screen and move in as far as they allow.
  for (int pass = 0; pass < 2; ++pass) {
    glm::vec2 lo(1e30f), hi(-1e30f);
    const glm::vec3 eye = c.target + c.distance * a.back;
    for (const glm::vec3& p : points) {
      const glm::vec3 d = p - eye;
      const float depth = std::max(-glm::dot(d, a.back), 1e-4f);
      const glm::vec2 ndc(glm::dot(d, a.right) / (depth * a.tan_x), glm::dot(d, a.up) / (depth * a.tan_y));
      lo = glm::min(lo, ndc);
      hi = glm::max(hi, ndc);
    }
    const glm::vec2 mid = 0.5f * (lo + hi);
    c.target += c.distance * (a.right * mid.x * a.tan_x + a.up * mid.y * a.tan_y);
    c.distance = fit_distance(c, a, points);
  }
  return c;
}

OrbitCamera frame_bounds(const Bounds& bounds, float aspect) {
  glm::vec3 corners[8];
  for (int i = 0; i < 8; ++i)
    corners[i] = {(i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                  (i & 4) ? bounds.max.z : bounds.min.z};
  return frame_points(corners, aspect);
}

void orbit(OrbitCamera& c, float yaw_delta, float pitch_delta) {
  c.yaw_degrees = std::fmod(c.yaw_degrees + yaw_delta, 360.0f);
  c.pitch_degrees = std::clamp(c.pitch_degrees + pitch_delta, -89.0f, 89.0f);
}

void pan(OrbitCamera& c, float right_fraction, float up_fraction) {
  const glm::mat4 v = view_matrix(c);
  const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
  const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
  const float height = 2.0f * c.distance * std::tan(glm::radians(c.fov_y_degrees) * 0.5f);
  c.target += (right * right_fraction + up * up_fraction) * height;
}

void zoom(OrbitCamera& c, float factor) {
  if (factor > 0.0f) c.distance = std::max(c.distance / factor, 1e-3f);
}

}  // namespace skinlab::gpu
