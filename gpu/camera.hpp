#pragma once
// An orbit camera: it looks at `target` from `distance`, turned by yaw about the
// world's +y axis and raised by pitch. Plain values and free functions; the viewer
// changes the fields (orbit: yaw/pitch, pan: target, zoom: distance).
#include <span>

#include <glm/glm.hpp>

#include "core/model/mesh.hpp"
#include "gpu/view_preset.hpp"

namespace skinlab::gpu {

struct OrbitCamera {
  glm::vec3 target{0.0f};
  float distance = 10.0f;
  float yaw_degrees = 45.0f;    // 0 looks from +z towards -z, 90 from +x
  float pitch_degrees = 25.0f;  // positive: from above
  float fov_y_degrees = 35.0f;
};

glm::vec3 eye_position(const OrbitCamera& camera);
glm::mat4 view_matrix(const OrbitCamera& camera);
// Near and far planes follow the distance, so any zoom keeps the depth precise.
glm::mat4 projection_matrix(const OrbitCamera& camera, float aspect);
// projection_matrix * view_matrix: world to clip space, for drawing and picking.
glm::mat4 view_projection_matrix(const OrbitCamera& camera, float aspect);

// The part of the view a framing must stay inside, in normalized device
// coordinates (x right, y up, each in [-1, 1]): the whole view by default, or
// what the windows over it leave free.
struct ViewRegion {
  float left = -1.0f, right = 1.0f, bottom = -1.0f, top = 1.0f;
};

// The view of `points` from `direction` at `aspect`: the nearest eye that keeps
// every point's projection inside `region`, with a small margin, centred there.
// The target is on the view axis at the depth of the points' centre. With a
// region off centre (beside a panel over the left of the view) the framing is
// found for the perspective as it is, since moving a centred framing sideways
// would push near points out of the view.
OrbitCamera frame_points(std::span<const glm::vec3> points, float aspect, const ViewRegion& region = {},
                         const ViewDirection& direction = {});
// The same for the eight corners of `bounds`.
OrbitCamera frame_bounds(const Bounds& bounds, float aspect);

// Orbit/pan/zoom helpers for mouse input: degrees, fractions of the view height
// (pan moves the target in the camera plane), and a zoom factor (> 1 goes closer).
void orbit(OrbitCamera& camera, float yaw_delta_degrees, float pitch_delta_degrees);
void pan(OrbitCamera& camera, float right_fraction, float up_fraction);
void zoom(OrbitCamera& camera, float factor);

}  // namespace skinlab::gpu
