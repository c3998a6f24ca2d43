// Framing around the docked windows: for every lesson step, and for F on imported
// models, the model's surface over its whole clip (skinned here on the CPU, frame
// by frame, independently of the framing's own sampled points) projects inside the
// free area the panel, lesson and timeline leave, at 1280x800 and 800x500.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "app/viewer/layout.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/skin.hpp"
#include "gpu/context.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

void framing_context() {
  static std::unique_ptr<gpu::GlContext> c = gpu::create_headless_context(64, 64);
  c->make_current();
}

struct Extent {
  float left = 1e9f, right = -1e9f, bottom = 1e9f, top = -1e9f;
};

// The projected extent (normalized device coordinates) of the current model's
// surface and joints over its current clip, sampled every `step` frames, as the
// app's camera shows it in a view of `aspect`.
Extent projected_over_clip(ViewerApp& app, float aspect, double step) {
  const Model& m = *app.model();
  const glm::mat4 vp = gpu::view_projection_matrix(app.camera(), aspect);
  Extent e;
  auto add = [&](const glm::vec3& p) {
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    REQUIRE(c.w > 0.0f);  // in front of the eye
    e.left = std::min(e.left, c.x / c.w), e.right = std::max(e.right, c.x / c.w);
    e.bottom = std::min(e.bottom, c.y / c.w), e.top = std::max(e.top, c.y / c.w);
  };
  Pose pose;
  std::vector<glm::vec3> positions, normals;
  const int clip = app.player()->clip();
  const bool has_clip = clip >= 0 && clip < static_cast<int>(m.clips.size()) && !app.settings().bind_pose;
  const double last = has_clip ? m.clips[static_cast<std::size_t>(clip)].key_count() - 1 : 0.0;
  for (double f = 0.0; f <= last + 1e-9; f += step) {
    if (has_clip) evaluate_pose(m, clip, f, ClipEnd::clamp, pose);
    else evaluate_bind_pose(m, pose);
    skin(m, pose, SkinningMethod::linear_blend, positions, normals);
    for (const glm::vec3& p : positions) add(p);
  }
  return e;
}

void check_inside(const Extent& e, const gpu::ViewRegion& r) {
  constexpr float kSlack = 0.01f;  // the framing samples the clip at its own frames
  CHECK(e.left >= r.left - kSlack);
  CHECK(e.right <= r.right + kSlack);
  CHECK(e.bottom >= r.bottom - kSlack);
  CHECK(e.top <= r.top + kSlack);
}

std::vector<ModelSlot> slots_of(std::initializer_list<const char*> names) {
  std::vector<ModelRequest> requests;
  for (const char* n : names) requests.emplace_back().model = n;
  return make_slots(requests, {});
}

}  // namespace

TEST_CASE("framing: every lesson step shows its model over the clip inside the free area", "[framing][lesson]") {
  framing_context();
  for (const glm::vec2 window : {glm::vec2(1280.0f, 800.0f), glm::vec2(800.0f, 500.0f)}) {
    ViewerApp app(slots_of({"cylinder"}), ViewSettings{});
    app.place_in_window(window);
    const float aspect = window.x / window.y;
    for (int i = 0; i < lesson_step_count(); ++i) {
      INFO(window.x << "x" << window.y << ", step " << i + 1 << ": " << lesson_step(i).title);
      apply_lesson_step(app, i, aspect);
      const Layout l = app.layout();
      REQUIRE(!l.lesson.empty());
      // The free area ends above the lesson window and right of the panel.
      CHECK(l.free.max().y == Approx(l.lesson.min.y));
      CHECK(l.free.min.x == Approx(l.panel.max().x));
      const gpu::ViewRegion free = app.framing_region();
      if (app.settings().split) {
        // Each half of the part right of the panel, framed as a window of its width.
        CHECK(free.left == -1.0f);
        CHECK(free.right == 1.0f);
      } else {
        CHECK(free.left == Approx(-1.0f + 2.0f * l.panel.size.x / window.x));
      }
      CHECK(free.bottom == Approx(1.0f - 2.0f * l.lesson.min.y / window.y));
      const double step = app.model()->joint_count() > 3 ? 2.0 : 0.25;  // the cat: 299 frames
      if (const std::vector<int> joints = lesson_close_up_joints(app, i); !joints.empty()) {
        // A close-up (a joint of the cylinder, the cat's eyelids): the joints in the
        // free area, the model beyond it.
        for (const int joint : joints) {
          const glm::vec4 c = gpu::view_projection_matrix(app.camera(), app.view_aspect(aspect)) *
                              glm::vec4(app.pose().global[static_cast<std::size_t>(joint)].translation, 1.0f);
          check_inside({c.x / c.w, c.x / c.w, c.y / c.w, c.y / c.w}, free);
        }
        const Extent whole = projected_over_clip(app, app.view_aspect(aspect), step);
        CHECK(whole.top - whole.bottom > free.top - free.bottom);
        continue;
      }
      check_inside(projected_over_clip(app, app.view_aspect(aspect), step), free);
    }
  }
}

TEST_CASE("framing: F on imported models frames them over the clip inside the free area, keeping the direction",
          "[framing][assimp]") {
  framing_context();
  const char* env = std::getenv("SKINLAB_ASSIMP_MODELS");
  const std::string dir = env && *env ? env : "/usr/share/assimp/models";
  for (const char* file : {"/X/Testwuson.X", "/FBX/huesitos.fbx"}) {
    const std::string path = dir + file;
    for (const glm::vec2 window : {glm::vec2(1280.0f, 800.0f), glm::vec2(800.0f, 500.0f)}) {
      INFO(path << " at " << window.x << "x" << window.y);
      ViewerApp app(slots_of({path.c_str()}), ViewSettings{});
      app.place_in_window(window);
      const float aspect = window.x / window.y;
      app.select(0, aspect);
      REQUIRE(app.model());
      // The home view, then F after turning and zooming away.
      check_inside(projected_over_clip(app, aspect, 1.0), app.framing_region());
      app.camera().yaw_degrees += 100.0f;
      app.camera().pitch_degrees = -10.0f;
      app.camera().distance *= 7.0f;
      app.camera().target += glm::vec3(50.0f);
      app.frame_model(aspect);
      CHECK(app.camera().pitch_degrees == Approx(-10.0f));
      const gpu::ViewRegion free = app.framing_region();
      CHECK(free.left == Approx(-1.0f + 2.0f * std::min(380.0f, 0.4f * window.x) / window.x));
      CHECK(free.bottom == Approx(1.0f - 2.0f * (window.y - 64.0f) / window.y));
      check_inside(projected_over_clip(app, aspect, 1.0), free);
    }
  }
}

TEST_CASE("framing: the view presets look from their direction and frame the model in the free area",
          "[framing][camera]") {
  framing_context();
  ViewerApp app(slots_of({"cylinder"}), ViewSettings{});
  app.place_in_window({800.0f, 500.0f});
  app.select(0, 1.6f);
  REQUIRE(app.model());
  for (const gpu::ViewPreset preset : gpu::kViewPresets) {
    INFO(gpu::view_preset_name(preset));
    app.look_from(gpu::view_direction(preset), 1.6f);
    // front: from +z, yaw 0 pitch 0; side: yaw 90; top: pitch 89; three-quarter: 45 and 25.
    const float yaw[] = {0.0f, 90.0f, 0.0f, 45.0f}, pitch[] = {0.0f, 0.0f, 89.0f, 25.0f};
    CHECK(app.camera().yaw_degrees == Approx(yaw[static_cast<int>(preset)]));
    CHECK(app.camera().pitch_degrees == Approx(pitch[static_cast<int>(preset)]));
    check_inside(projected_over_clip(app, 1.6f, 0.25), app.framing_region());
  }
}
