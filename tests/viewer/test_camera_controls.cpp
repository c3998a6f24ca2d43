// The viewer's mouse mapping onto the renderer's orbit camera, checked against
// hand-derived positions and an independent projection of points (glm::project
// of the renderer's own matrices) for the "stays under the cursor" claims.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "app/viewer/camera_controls.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) { return glm::length(a - b) <= eps; }

// Window coordinates (pixels, y up as GL has them) of a world point.
glm::vec3 to_pixels(const gpu::OrbitCamera& c, const glm::vec3& p, float w, float h) {
  return glm::project(p, gpu::view_matrix(c), gpu::projection_matrix(c, w / h), glm::vec4(0, 0, w, h));
}

// The normalized extent (x, y in [-1, 1] across the view) and the depth range
// (window z) of `points` seen by `c` in a w x h view.
struct ProjectedExtent {
  glm::vec2 lo{1e9f}, hi{-1e9f};
  float nearest = 1e9f, farthest = -1e9f;
};
ProjectedExtent projected_extent(const gpu::OrbitCamera& c, const std::vector<glm::vec3>& points, float w, float h) {
  ProjectedExtent e;
  for (const glm::vec3& p : points) {
    const glm::vec3 px = to_pixels(c, p, w, h);
    const glm::vec2 ndc(2.0f * px.x / w - 1.0f, 2.0f * px.y / h - 1.0f);
    e.lo = glm::min(e.lo, ndc);
    e.hi = glm::max(e.hi, ndc);
    e.nearest = std::min(e.nearest, px.z);
    e.farthest = std::max(e.farthest, px.z);
  }
  return e;
}

gpu::OrbitCamera camera(float yaw, float pitch, float distance, glm::vec3 target = glm::vec3(0.0f)) {
  gpu::OrbitCamera c;
  c.target = target;
  c.yaw_degrees = yaw;
  c.pitch_degrees = pitch;
  c.distance = distance;
  return c;
}

}  // namespace

TEST_CASE("the conventions the mapping relies on: yaw 0 looks from +z, positive pitch from above", "[camera]") {
  CHECK(near(gpu::eye_position(camera(0, 0, 10, {1, 2, 3})), {1, 2, 13}));
  CHECK(near(gpu::eye_position(camera(90, 0, 10, {1, 2, 3})), {11, 2, 3}));
  CHECK(near(gpu::eye_position(camera(0, 30, 10, {1, 2, 3})), {1, 7, 3 + 8.660254f}));  // 10 sin 30, 10 cos 30
}

TEST_CASE("a left drag turns yaw against the cursor, pitch with it, and clamps pitch", "[camera]") {
  gpu::OrbitCamera c = camera(0, 0, 10);
  CameraSensitivity s;
  s.degrees_per_pixel = 0.5f;
  orbit_drag(c, 20, 10, s);
  CHECK(c.yaw_degrees == Approx(-10.0f));
  CHECK(c.pitch_degrees == Approx(5.0f));
  orbit_drag(c, 0, 1000, s);
  CHECK(c.pitch_degrees == Approx(89.0f));
  orbit_drag(c, 0, -5000, s);
  CHECK(c.pitch_degrees == Approx(-89.0f));
  CHECK(glm::length(gpu::eye_position(c) - c.target) == Approx(10.0f));  // orbiting keeps the distance
}

TEST_CASE("dragging right moves the surface facing the viewer to the right", "[camera]") {
  gpu::OrbitCamera c = camera(0, 0, 10);
  const glm::vec3 front = c.target + 2.0f * glm::normalize(gpu::eye_position(c) - c.target);
  CHECK(to_pixels(c, front, 800, 600).x == Approx(400.0f));
  orbit_drag(c, 10, 0);
  CHECK(to_pixels(c, front, 800, 600).x > 400.5f);
  orbit_drag(c, -10, 20);  // dragging down: the eye goes up, the front moves down on screen
  CHECK(to_pixels(c, front, 800, 600).y < 299.5f);
}

TEST_CASE("a pan keeps the point at the target's depth under the cursor", "[camera]") {
  gpu::OrbitCamera c = camera(30, 15, 12, {2, -1, 4});
  const float w = 800, h = 600;
  const glm::vec3 old_target = c.target;
  const glm::vec3 before = to_pixels(c, old_target, w, h);
  CHECK(before.x == Approx(400.0f));
  CHECK(before.y == Approx(300.0f));
  pan_drag(c, 50, 30, h);  // right 50, down 30 (GLFW's y grows downwards)
  const glm::vec3 after = to_pixels(c, old_target, w, h);
  CHECK(after.x == Approx(450.0f).margin(0.01));
  CHECK(after.y == Approx(270.0f).margin(0.01));  // GL's window y grows upwards
  CHECK(c.distance == Approx(12.0f));
  const glm::vec3 panned = c.target;
  pan_drag(c, 1, 1, 0);  // a zero-height viewport (minimized window) changes nothing
  CHECK(near(c.target, panned, 0.0f));
}

TEST_CASE("the wheel scales the distance per notch", "[camera]") {
  gpu::OrbitCamera c = camera(0, 0, 10);
  CameraSensitivity s;
  s.zoom_per_notch = 0.5f;
  zoom_wheel(c, 1, s);
  CHECK(c.distance == Approx(5.0f));
  zoom_wheel(c, -3, s);
  CHECK(c.distance == Approx(40.0f));
  zoom_wheel(c, 0, s);
  CHECK(c.distance == Approx(40.0f));
}

TEST_CASE("F centres the box and fits all its corners inside the viewport", "[camera]") {
  const Bounds box{{-4, -4, 0}, {4, 4, 50}};  // the default cylinder
  for (float aspect : {0.5f, 1.0f, 4.0f / 3.0f, 2.5f}) {
    gpu::OrbitCamera c = camera(35, 20, 1000, {100, 100, 100});
    frame_sphere(c, box, aspect);
    CHECK(near(c.target, {0, 0, 25}));
    CHECK(c.yaw_degrees == 35.0f);  // from the direction the user turned to
    const float h = 600, w = h * aspect;
    float max_extent = 0.0f;  // largest |ndc| over the corners
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 p{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                        (i & 4) ? box.max.z : box.min.z};
      const glm::vec3 px = to_pixels(c, p, w, h);
      const float nx = 2.0f * px.x / w - 1.0f, ny = 2.0f * px.y / h - 1.0f;
      CHECK(std::abs(nx) < 1.0f);
      CHECK(std::abs(ny) < 1.0f);
      CHECK(px.z > 0.0f);  // between the near
      CHECK(px.z < 1.0f);  // and far planes
      max_extent = std::max({max_extent, std::abs(nx), std::abs(ny)});
    }
    CHECK(max_extent > 0.4f);  // framed, not a speck in the middle
  }
  // The sphere of radius sqrt(3) fits the half field of view, with the 5% margin.
  gpu::OrbitCamera c = camera(0, 0, 1);
  frame_sphere(c, Bounds{{-1, -1, -1}, {1, 1, 1}}, 2.0f);
  CHECK(c.distance == Approx(1.05f * std::sqrt(3.0f) / std::sin(0.5f * glm::radians(c.fov_y_degrees))));
}

TEST_CASE("framing points into part of the view keeps near and far points inside it", "[camera]") {
  // A long row running towards the three-quarter camera (yaw 45: from +x +z), so
  // its near end looms large: sliding a centred framing sideways would push it out.
  std::vector<glm::vec3> row;
  for (int i = 0; i <= 40; ++i) row.push_back(glm::vec3(1.0f, 0.0f, 1.0f) * (static_cast<float>(i) - 20.0f));
  row.push_back({0, 3, 0});
  for (const float aspect : {0.8f, 1.6f, 2.5f}) {
    for (const float left : {-1.0f, -0.4f, 0.2f}) {
      INFO("aspect " << aspect << ", left edge " << left);
      const gpu::OrbitCamera c = gpu::frame_points(row, aspect, {.left = left});
      const float h = 600, w = h * aspect;
      const ProjectedExtent e = projected_extent(c, row, w, h);
      const glm::vec2 lo = e.lo, hi = e.hi;
      CHECK(e.nearest > 0.0f);  // every point between the near and far planes
      CHECK(e.farthest < 1.0f);
      CHECK(lo.x > left);
      CHECK(hi.x < 1.0f);
      CHECK(lo.y > -1.0f);
      CHECK(hi.y < 1.0f);
      // As near as it can be: the 8% margin on the tighter side, and centred in the part.
      const float width_used = (hi.x - lo.x) / (1.0f - left), height_used = (hi.y - lo.y) / 2.0f;
      CHECK(std::max(width_used, height_used) == Approx(1.0f / 1.08f).margin(0.01));
      if (width_used > height_used) CHECK((lo.x + hi.x) / 2 == Approx((left + 1.0f) / 2).margin(0.01));
    }
  }
}

TEST_CASE("framing from every preset direction keeps the points inside a region on all four sides", "[camera]") {
  std::vector<glm::vec3> box;
  for (int i = 0; i < 8; ++i) box.push_back({(i & 1) ? 2.0f : -1.0f, (i & 2) ? 3.0f : 0.0f, (i & 4) ? 0.5f : -0.5f});
  const gpu::ViewRegion region{.left = -0.5f, .right = 0.8f, .bottom = -0.6f, .top = 0.4f};
  for (const gpu::ViewPreset preset : gpu::kViewPresets) {
    INFO("view " << gpu::view_preset_name(preset));
    const gpu::OrbitCamera c = gpu::frame_points(box, 1.5f, region, gpu::view_direction(preset));
    const ProjectedExtent e = projected_extent(c, box, 900.0f, 600.0f);
    const glm::vec2 lo = e.lo, hi = e.hi;
    CHECK(lo.x > region.left);
    CHECK(hi.x < region.right);
    CHECK(lo.y > region.bottom);
    CHECK(hi.y < region.top);
    // Tight on one side at least: the 8% margin of the narrower extent.
    const float used =
        std::max((hi.x - lo.x) / (region.right - region.left), (hi.y - lo.y) / (region.top - region.bottom));
    CHECK(used == Approx(1.0f / 1.08f).margin(0.01));
  }
}

TEST_CASE("the view presets look from the directions their names say", "[camera]") {
  auto from = [](gpu::ViewPreset p) {
    gpu::OrbitCamera c;
    c.yaw_degrees = gpu::view_direction(p).yaw_degrees;
    c.pitch_degrees = gpu::view_direction(p).pitch_degrees;
    return glm::normalize(gpu::eye_position(c) - c.target);
  };
  CHECK(glm::length(from(gpu::ViewPreset::front) - glm::vec3(0, 0, 1)) < 1e-6f);
  CHECK(glm::length(from(gpu::ViewPreset::side) - glm::vec3(1, 0, 0)) < 1e-6f);
  CHECK(from(gpu::ViewPreset::top).y > 0.9998f);  // 89 degrees: cos 1 degree
  const glm::vec3 three_quarter = from(gpu::ViewPreset::three_quarter);
  CHECK(three_quarter.x == Approx(three_quarter.z));
  CHECK(three_quarter.y == Approx(std::sin(glm::radians(25.0f))));
  for (const gpu::ViewPreset p : gpu::kViewPresets) CHECK(gpu::parse_view_preset(gpu::view_preset_name(p)) == p);
  CHECK(gpu::view_preset_name(gpu::ViewPreset::three_quarter) == "three-quarter");
  CHECK_FALSE(gpu::parse_view_preset("back").has_value());
}
