// render --focus JOINT's framing (core/analysis/framing.hpp's joint_focus_points, and
// the view region render_camera.cpp gives gpu::frame_points): the skin the joint moves
// (its weighted vertices, skinned here by linear blending in the pose shown) lies
// inside the picture with kFocusMargin free on every side, and a small joint is framed
// among what surrounds it, not from up close. (The CLI end to end, in heat-map pixels:
// tests/gpu/test_render_camera.py.)
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/analysis/framing.hpp"
#include "core/anim/blink.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "core/io/model_loader.hpp"
#include "gpu/camera.hpp"

using namespace skinlab;

namespace {

struct Extent {
  glm::vec2 lo{1e9f}, hi{-1e9f};  // normalized device coordinates
};

Extent projected(const gpu::OrbitCamera& camera, float aspect, const std::vector<glm::vec3>& points) {
  const glm::mat4 m = gpu::view_projection_matrix(camera, aspect);
  Extent e;
  for (const glm::vec3& p : points) {
    const glm::vec4 clip = m * glm::vec4(p, 1.0f);
    REQUIRE(clip.w > 0.0f);  // in front of the eye
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    e.lo = glm::min(e.lo, ndc);
    e.hi = glm::max(e.hi, ndc);
  }
  return e;
}

// The vertices with a weight > 0 on `joint`, linear-blend skinned in `pose`.
std::vector<glm::vec3> skinned_vertices_of(const Model& model, const Pose& pose, int joint) {
  std::vector<glm::vec3> positions, normals, out;
  skin_linear_blend(model, pose, positions, normals);
  for (std::size_t v = 0; v < positions.size(); ++v)
    for (std::size_t i = 0; i < kMaxInfluences; ++i)
      if (model.weights.joints[v * kMaxInfluences + i] == joint &&
          model.weights.weights[v * kMaxInfluences + i] > 0.0f) {
        out.push_back(positions[v]);
        break;
      }
  return out;
}

// The camera skinlab-cli render places for --focus (render_camera.cpp's choose_orbit, zoom 1).
gpu::OrbitCamera focus_camera(const Model& model, const std::vector<glm::vec3>& skin, float aspect) {
  const float inset = 1.0f - 2.0f * kFocusMargin;
  return gpu::frame_points(joint_focus_points(model, skin), aspect, {-inset, inset, -inset, inset}, {});
}

}  // namespace

TEST_CASE("focus framing: the joint's skinned vertices inside the picture with the margin", "[gpu][framing]") {
  ModelRequest request;
  request.model = "cat";
  const Model cat = load_model(request);
  const BlinkRig blink = make_blink_rig(cat);
  REQUIRE(!blink.empty());
  const float aspect = 800.0f / 600.0f;
  // head with the eyelids shut (blink 1), eye_L and a paw at frame 0 of walk.
  for (const char* name : {"head", "eye_L", "front_paw_L", "tail_6"}) {
    const int joint = cat.skeleton.find(name);
    REQUIRE(joint >= 0);
    Pose pose;
    evaluate_pose(cat, 0, 0.0, ClipEnd::clamp, pose);
    apply_blink(blink, 1.0f, pose.local);
    finish_pose(cat, pose);
    const std::vector<glm::vec3> skin = skinned_vertices_of(cat, pose, joint);
    REQUIRE(!skin.empty());
    const gpu::OrbitCamera camera = focus_camera(cat, skin, aspect);
    const Extent e = projected(camera, aspect, skin);
    INFO(name << ": x " << e.lo.x << " .. " << e.hi.x << ", y " << e.lo.y << " .. " << e.hi.y);
    // The picture is [-1, 1] across: a margin of 10 % of it is 0.2 in from each edge.
    const float edge = 1.0f - 2.0f * kFocusMargin + 1e-4f;
    CHECK(e.lo.x >= -edge);
    CHECK(e.hi.x <= edge);
    CHECK(e.lo.y >= -edge);
    CHECK(e.hi.y <= edge);
    // Not a close-up: the joint's own skin takes at most the middle 60 % of a small
    // joint's picture (an eye a thirtieth of the cat), while a large one fills it.
    const float across = std::max(e.hi.x - e.lo.x, e.hi.y - e.lo.y);
    if (std::string(name) == "eye_L") CHECK(across < 0.6f * 2.0f);
    if (std::string(name) == "head") CHECK(across > 0.5f * 2.0f);
    // The eye in front of the skin around it: the eye is far outside the head's skin
    // (further than the context radius from the skin's centre).
    const glm::vec3 centre = compute_bounds(skin).center();
    CHECK(glm::distance(gpu::eye_position(camera), centre) > focus_context_radius(cat));
  }
}

TEST_CASE("focus framing: the context cube's size and the skin kept first", "[gpu][framing]") {
  ModelRequest request;
  request.model = "cylinder";  // 50 long, radius 4: rest bounds diagonal sqrt(8^2 + 8^2 + 50^2)
  const Model cylinder = load_model(request);
  CHECK(focus_context_radius(cylinder) == Approx(std::sqrt(64.0f + 64.0f + 2500.0f) / 12.0f).epsilon(1e-3));
  const std::vector<glm::vec3> skin = {{0, 0, 0}, {2, 0, 0}};
  const std::vector<glm::vec3> framed = joint_focus_points(cylinder, skin);
  REQUIRE(framed.size() == 10);
  CHECK(framed[0] == skin[0]);
  CHECK(framed[1] == skin[1]);
  const float r = focus_context_radius(cylinder);
  Bounds cube = compute_bounds({framed.begin() + 2, framed.end()});
  CHECK(cube.min.x == Approx(1.0f - r));
  CHECK(cube.max.z == Approx(r));
  CHECK(joint_focus_points(cylinder, {}).empty());
}
