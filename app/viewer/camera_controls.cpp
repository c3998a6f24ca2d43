#include "app/viewer/camera_controls.hpp"

#include <algorithm>
#include <cmath>

namespace skinlab::viewer {

void orbit_drag(gpu::OrbitCamera& c, float dx_pixels, float dy_pixels, const CameraSensitivity& s) {
  // The eye goes the other way round than the cursor, so the surface follows it;
  // dragging down lifts the eye (see the model from above).
  gpu::orbit(c, -dx_pixels * s.degrees_per_pixel, dy_pixels * s.degrees_per_pixel);
}

void pan_drag(gpu::OrbitCamera& c, float dx_pixels, float dy_pixels, float viewport_height) {
  if (viewport_height <= 0.0f) return;
  // The target moves against the drag by the drag's share of the view height.
  gpu::pan(c, -dx_pixels / viewport_height, dy_pixels / viewport_height);
}

void zoom_wheel(gpu::OrbitCamera& c, float notches, const CameraSensitivity& s) {
  gpu::zoom(c, std::pow(1.0f / s.zoom_per_notch, notches));
}

void zoom_toward(gpu::OrbitCamera& c, float notches, glm::vec2 cursor_ndc, float aspect, const CameraSensitivity& s) {
  const float factor = std::pow(1.0f / s.zoom_per_notch, notches);
  // The cursor's point on the plane through the target facing the eye.
  const glm::mat4 view = gpu::view_matrix(c);
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
  const float half_height = c.distance * std::tan(0.5f * glm::radians(c.fov_y_degrees));
  const glm::vec3 under = c.target + right * (cursor_ndc.x * aspect * half_height) + up * (cursor_ndc.y * half_height);
  // Distance over `factor`: offsets on that plane shrink by it, so moving the
  // target that share of the way keeps `under` where it projects.
  gpu::zoom(c, factor);
  const float shrink =
      half_height > 0.0f ? c.distance * std::tan(0.5f * glm::radians(c.fov_y_degrees)) / half_height : 1.0f;
  c.target = under + (c.target - under) * shrink;
}

void frame_sphere(gpu::OrbitCamera& c, const Bounds& bounds, float aspect) {
  const float radius = 0.5f * bounds.diagonal();
  const float half_y = 0.5f * glm::radians(c.fov_y_degrees);
  const float half_x = std::atan(std::tan(half_y) * (aspect > 0.0f ? aspect : 1.0f));
  c.target = bounds.center();
  // A small margin so the silhouette does not touch the border.
  c.distance = radius > 0.0f ? 1.05f * radius / std::sin(std::min(half_y, half_x)) : 1.0f;
}

}  // namespace skinlab::viewer
