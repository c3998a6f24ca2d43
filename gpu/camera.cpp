#include "gpu/camera.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

glm::mat4 view_projection_matrix(const OrbitCamera& c, float aspect) {
  return projection_matrix(c, aspect) * view_matrix(c);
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

// The view's edges as slopes (x / depth and y / depth) for the camera's axes.
struct RegionSlopes {
  float left, right, bottom, top;
};

// For an eye at depth `eye_z` (camera axes about the points' centre, z forward),
// the eye's x and y that keep every point inside the region's slopes. Empty
// intervals: none.
struct EyeRange {
  glm::vec2 lo{-1e30f}, hi{1e30f};
  bool empty() const { return lo.x > hi.x || lo.y > hi.y; }
};
EyeRange eye_range(std::span<const glm::vec3> local, float eye_z, const RegionSlopes& s) {
  EyeRange r;
  for (const glm::vec3& p : local) {
    const float depth = p.z - eye_z;
    r.lo = glm::max(r.lo, glm::vec2(p.x - s.right * depth, p.y - s.top * depth));
    r.hi = glm::min(r.hi, glm::vec2(p.x - s.left * depth, p.y - s.bottom * depth));
  }
  return r;
}

// The region shrunk about its centre by a small margin (and kept at least a
// tenth of the view wide and high), as slopes.
RegionSlopes slopes_of(const ViewRegion& region, const CameraAxes& a) {
  constexpr float kMargin = 1.08f, kSmallest = 0.2f;
  auto side = [](float lo, float hi, float tan_half, float& out_lo, float& out_hi) {
    lo = std::clamp(lo, -1.0f, 1.0f - kSmallest);
    hi = std::clamp(hi, lo + kSmallest, 1.0f);
    const float mid = 0.5f * (lo + hi), half = 0.5f * (hi - lo) / kMargin;
    out_lo = (mid - half) * tan_half;
    out_hi = (mid + half) * tan_half;
  };
  RegionSlopes s{};
  side(region.left, region.right, a.tan_x, s.left, s.right);
  side(region.bottom, region.top, a.tan_y, s.bottom, s.top);
  return s;
}

}  // namespace

OrbitCamera frame_points(std::span<const glm::vec3> points, float aspect, const ViewRegion& region,
                         const ViewDirection& direction) {
  OrbitCamera c;
  c.yaw_degrees = direction.yaw_degrees;
  c.pitch_degrees = std::clamp(direction.pitch_degrees, -89.0f, 89.0f);
  if (points.empty()) return c;
  const CameraAxes a = axes_of(c, aspect);
  const glm::vec3 centre = compute_bounds({points.begin(), points.end()}).center();
  std::vector<glm::vec3> local;
  local.reserve(points.size());
  float nearest = 1e30f, extent = 1e-3f;
  for (const glm::vec3& p : points) {
    const glm::vec3 d = p - centre;
    local.push_back({glm::dot(d, a.right), glm::dot(d, a.up), -glm::dot(d, a.back)});
    nearest = std::min(nearest, local.back().z);
    extent = std::max(extent, glm::length(d));
  }
  const RegionSlopes s = slopes_of(region, a);
  // The ranges only grow as the eye backs away: bisect for the nearest depth
  // that has room, between one just in front of the nearest point and one far
  // enough for any of them.
  const float narrowest = std::min(s.right - s.left, s.top - s.bottom) * 0.5f;
  float far_z = nearest - extent * (2.0f + 2.0f / narrowest);
  for (int i = 0; i < 30 && eye_range(local, far_z, s).empty(); ++i) far_z = nearest - 2.0f * (nearest - far_z);
  float near_z = nearest - 1e-4f * extent;
  for (int i = 0; i < 60; ++i) {
    const float z = 0.5f * (far_z + near_z);
    (eye_range(local, z, s).empty() ? near_z : far_z) = z;
  }
  const EyeRange r = eye_range(local, far_z, s);
  const glm::vec2 eye = 0.5f * (r.lo + r.hi);
  c.target = centre + eye.x * a.right + eye.y * a.up;
  c.distance = -far_z;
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
