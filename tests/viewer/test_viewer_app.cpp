// The viewer's state without a window: an OSMesa context stands in for GLFW's,
// so model slots, live cylinder rebuilds, the pose choice, the blink and the
// start options are checked here; the window itself is tested under Xvfb.
#include <catch2/catch.hpp>

#include "app/viewer/start.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/skin/skin.hpp"
#include "gpu/camera.hpp"
#include "gpu/context.hpp"
#include "tests/viewer/headless_context.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

gpu::GlContext& context() { return test::viewer_context(); }

std::vector<ModelRequest> requests(std::initializer_list<const char*> names) {
  std::vector<ModelRequest> r;
  for (const char* n : names) {
    ModelRequest q;
    q.model = n;
    r.push_back(q);
  }
  return r;
}

float max_difference(const glm::mat4& a, const glm::mat4& b) {
  float d = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

}  // namespace

TEST_CASE("slots: the command line's models, then the cylinder, failures keep their message", "[app]") {
  auto slots = make_slots(requests({"/nonexistent/model", "cylinder"}), {});
  REQUIRE(slots.size() == 2);  // the cylinder was named: not added twice
  // Nothing is read before it is shown.
  CHECK_FALSE(slots[0].tried);
  CHECK_FALSE(slots[1].tried);
  CHECK_FALSE(slots[1].model);
  for (ModelSlot& s : slots) load_if_untried(s);
  CHECK_FALSE(slots[0].model);
  CHECK(slots[0].error.find("/nonexistent/model") != std::string::npos);
  CHECK(slots[1].model);
  CHECK(slots[1].error.empty());
  const auto defaults = make_slots({}, {});
  REQUIRE(defaults.size() == 2);  // the project's cat, then the cylinder
  CHECK(defaults[0].label == "cat");
  CHECK(defaults[0].model);
  CHECK(defaults[1].is_cylinder());
}

TEST_CASE("the cylinder's parameters rebuild it live, keeping the view and the frame", "[app]") {
  context();
  ViewerApp app(make_slots(requests({"cylinder"}), {}), ViewSettings{});
  app.select(0, 1.0f);
  REQUIRE(app.model());
  CHECK(app.model()->mesh.vertex_count() == 41u * 40u);  // (40 + seam) around x 40 along
  app.player()->set_playing(false);
  app.player()->set_speed(0.5);
  app.player()->set_loop_mode(LoopMode::clamp);
  app.player()->seek_frame(2.0);
  orbit_drag(app.camera(), 30, 10);
  const gpu::OrbitCamera moved = app.camera();

  CylinderParams params = app.cylinder_params();
  params.samples_around = 12;
  params.length = 80.0f;
  app.rebuild_cylinder(params, 1.0f);
  REQUIRE(app.model());
  CHECK(app.model()->mesh.vertex_count() == 13u * 40u);
  CHECK(app.cylinder_error().empty());
  CHECK(app.camera().yaw_degrees == moved.yaw_degrees);
  CHECK(app.camera().distance == moved.distance);
  CHECK(app.player()->frame() == Approx(2.0));
  CHECK_FALSE(app.player()->playing());
  CHECK(app.player()->speed() == 0.5);
  CHECK(app.player()->loop_mode() == LoopMode::clamp);
  // Joint 2 sits at the tip: at 60 degrees about x from joint 1 (z = 40), 40 further on.
  const glm::vec3 tip = glm::vec3(app.pose().global[2].translation);
  CHECK(tip.x == Approx(0.0f).margin(1e-4));
  CHECK(std::abs(tip.y) == Approx(40.0f * std::sin(glm::radians(60.0f))).epsilon(1e-4));
  CHECK(tip.z == Approx(40.0f + 40.0f * std::cos(glm::radians(60.0f))).epsilon(1e-4));

  params.radius = -1.0f;  // refused: the old cylinder stays
  app.rebuild_cylinder(params, 1.0f);
  CHECK_FALSE(app.cylinder_error().empty());
  REQUIRE(app.model());
  CHECK(app.model()->mesh.vertex_count() == 13u * 40u);
}

TEST_CASE("bind pose shows the rest mesh, a failed model draws nothing and keeps running", "[app]") {
  context();
  ViewerApp app(make_slots(requests({"/nonexistent/model"}), {}), ViewSettings{});
  REQUIRE(app.slot_count() == 2);
  app.select(0, 1.0f);
  CHECK(app.model() == nullptr);
  CHECK(app.player() == nullptr);
  app.update(0.1);
  app.render({64, 64});  // clears; check_gl inside would throw on a GL error
  app.select(1, 1.0f);
  REQUIRE(app.model());
  app.player()->seek_frame(2.0);
  app.update(0.0);
  CHECK(max_difference(app.pose().skinning[2], glm::mat4(1.0f)) > 0.5f);  // bent
  app.settings().bind_pose = true;
  app.update(0.0);
  for (const glm::mat4& s : app.pose().skinning) CHECK(max_difference(s, glm::mat4(1.0f)) < 1e-5f);
  for (gpu::Skinning path : {gpu::Skinning::gpu, gpu::Skinning::cpu}) {
    app.settings().display.skinning = path;
    app.render({64, 64});
  }
  CHECK(app.gpu_timing().cpu_ms >= 0.0);
  CHECK(app.cpu_timing().cpu_ms >= 0.0);
}

TEST_CASE("slots stay where they are: adding keeps the current model, removing shifts the rest", "[app]") {
  context();
  ViewerApp app(make_slots(requests({"cylinder"}), {}), ViewSettings{});
  app.select(0, 1.0f);
  REQUIRE(app.model());
  const Model* current = app.model();
  const ModelSlot* first = &app.slot(0);
  for (int i = 0; i < 20; ++i) {  // enough to have moved a vector's elements
    ModelSlot extra;
    extra.label = "extra " + std::to_string(i);
    CHECK(app.add_slot(std::move(extra)) == i + 1);
  }
  CHECK(&app.slot(0) == first);
  CHECK(app.model() == current);
  CHECK(&*app.slot(0).model == current);  // the GPU copy still draws the slot's own model
  app.render({64, 64});
  app.remove_slot(1);
  CHECK(app.slot_count() == 20);
  CHECK(app.slot(1).label == "extra 1");
  CHECK(app.current() == 0);
  app.select(2, 1.0f);
  app.remove_slot(0);
  CHECK(app.current() == 1);
  app.remove_slot(1);  // the current one: none is current
  CHECK(app.current() == -1);
  CHECK(app.model() == nullptr);
}

TEST_CASE("the cat blinks, the cylinder cannot", "[app]") {
  context();
  ViewerApp app(make_slots({}, {}), ViewSettings{});
  app.select(1, 1.0f);  // the cylinder
  CHECK_FALSE(app.can_blink());
  CHECK_FALSE(app.blink());
  CHECK_FALSE(app.blink_unavailable().empty());
  app.select(0, 1.0f);  // the cat
  REQUIRE(app.model());
  REQUIRE(app.can_blink());
  app.player()->set_playing(false);
  app.update(0.0);
  const std::vector<glm::mat4> open = app.pose().skinning;
  app.animation().held_blink = 1.0f;
  app.update(0.0);
  float moved = 0.0f;
  for (std::size_t j = 0; j < open.size(); ++j)
    moved = std::max(moved, max_difference(open[j], app.pose().skinning[j]));
  CHECK(moved > 1e-3f);
  app.animation().held_blink = 0.0f;
  CHECK(app.blink());
  CHECK(app.player()->active_layers() == 1);
  app.update(kBlinkSeconds * kBlinkClosedAt);  // shut at 40% of the blink, even while paused
  float blinking = 0.0f;
  for (std::size_t j = 0; j < open.size(); ++j)
    blinking = std::max(blinking, max_difference(open[j], app.pose().skinning[j]));
  CHECK(blinking > 1e-3f);
  app.update(kBlinkSeconds);  // over: back to the open pose
  for (std::size_t j = 0; j < open.size(); ++j) CHECK(max_difference(open[j], app.pose().skinning[j]) < 1e-6f);
}

TEST_CASE("start options are checked against the first model", "[app]") {
  context();
  auto start = [](std::vector<std::string> args) {
    ViewerApp app(make_slots(requests({"cylinder"}), {}), ViewSettings{});
    apply_start(app, parse_viewer_args(args), 1.0f);
    return std::make_pair(app.settings().display.heat_joint, app.player()->frame());
  };
  CHECK(start({"--heat", "joint1"}).first == 1);
  CHECK(start({"--heat", "2"}).first == 2);
  CHECK(start({"--frame", "2.5"}).second == Approx(2.5));
  CHECK_THROWS_AS(start({"--heat", "elbow"}), UsageError);
  CHECK_THROWS_AS(start({"--heat", "3"}), UsageError);
  CHECK_THROWS_AS(start({"--clip", "wave"}), UsageError);
  CHECK_THROWS_AS(start({"--frame", "3.5"}), UsageError);
  CHECK_THROWS_AS(start({"--blink", "1"}), UsageError);
  CHECK_NOTHROW(start({"--clip", "twist"}));
}

TEST_CASE("the home view is the renderer's framing, R goes back to it", "[app][camera]") {
  context();
  ViewerApp app(make_slots(requests({"cylinder"}), {}), ViewSettings{});
  app.select(0, 1.5f);
  REQUIRE(app.render_model());
  const gpu::OrbitCamera framed = gpu::frame_points(app.render_model()->framing_points(), 1.5f);
  CHECK(max_difference(gpu::view_matrix(app.camera()), gpu::view_matrix(framed)) == 0.0f);
  const gpu::OrbitCamera home = app.camera();
  orbit_drag(app.camera(), 100, 40);
  pan_drag(app.camera(), 20, -10, 600);
  zoom_wheel(app.camera(), 2);
  app.reset_camera();
  CHECK(max_difference(gpu::view_matrix(app.camera()), gpu::view_matrix(home)) == 0.0f);
  // F: the model's motion bounds fit, from the direction the user turned to.
  orbit_drag(app.camera(), 200, 0);
  zoom_wheel(app.camera(), -20);
  const float yaw = app.camera().yaw_degrees;
  app.frame_model(1.5f);
  CHECK(app.camera().yaw_degrees == yaw);
  // The framing of the motion's points from that direction (gpu::frame_points, tested in gpu/).
  const gpu::OrbitCamera f = gpu::frame_points(app.render_model()->framing_points(), 1.5f, app.framing_region(),
                                               {.yaw_degrees = yaw, .pitch_degrees = home.pitch_degrees});
  CHECK(max_difference(gpu::view_matrix(app.camera()), gpu::view_matrix(f)) == 0.0f);
  CHECK(app.camera().distance < home.distance * 2.0f);
}

TEST_CASE("with the panel covering the left of the window, the home view frames the model beside it", "[app][camera]") {
  context();
  ViewerApp app(make_slots(requests({"cylinder"}), {}), ViewSettings{});
  app.set_panel_cover(0.3f);  // the left 30% of the width
  app.select(0, 1.6f);
  REQUIRE(app.render_model());
  const glm::mat4 clip = gpu::projection_matrix(app.camera(), 1.6f) * gpu::view_matrix(app.camera());
  float min_x = 1.0f, max_x = -1.0f;
  for (const glm::vec3& p : app.render_model()->framing_points()) {
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    min_x = std::min(min_x, c.x / c.w);
    max_x = std::max(max_x, c.x / c.w);
  }
  // Normalized x from -1 (left edge) to 1: the panel ends at -1 + 2 * 0.3 = -0.4.
  CHECK(min_x > -0.4f);
  CHECK(max_x < 1.0f);
  CHECK((min_x + max_x) / 2 == Approx(0.3f).margin(0.05));  // centred in [-0.4, 1]
  // Without the panel the framing is the renderer's own.
  app.settings().show_panel = false;
  app.select(0, 1.6f);
  const gpu::OrbitCamera framed = gpu::frame_points(app.render_model()->framing_points(), 1.6f);
  CHECK(max_difference(gpu::view_matrix(app.camera()), gpu::view_matrix(framed)) == 0.0f);
}

TEST_CASE("the inspector opens on the side of the view away from what --select chose", "[app][inspector]") {
  context();
  // The cylinder's home view in a 1280 x 800 window: joint 0 (the tube's base)
  // projects into the left half of the free area, joint 2 (its tip) into the right.
  for (const char* select : {"joint:0", "joint:2", "vertex:0", "vertex:1639"}) {
    INFO(select);
    ViewerApp app(make_slots(requests({"cylinder"}), {}), ViewSettings{});
    app.place_in_window({1280.0f, 800.0f});
    apply_start(app, parse_viewer_args({"--select", select}), 1280.0f / 800.0f);
    REQUIRE(app.selection().kind != Selection::Kind::none);
    std::vector<glm::vec3> skinned, normals;
    skin(*app.model(), app.pose(), SkinningMethod::linear_blend, skinned, normals);
    const glm::vec3 p = app.selection().kind == Selection::Kind::joint
                            ? app.pose().global[static_cast<std::size_t>(app.selection().index)].translation
                            : skinned[static_cast<std::size_t>(app.selection().index)];
    // Projected here by hand: clip space, then window units with y down.
    const glm::vec4 clip = gpu::view_projection_matrix(app.camera(), 1280.0f / 800.0f) * glm::vec4(p, 1.0f);
    REQUIRE(clip.w > 0.0f);
    const glm::vec2 at((clip.x / clip.w + 1.0f) * 640.0f, (1.0f - clip.y / clip.w) * 400.0f);
    const Layout l = app.layout();
    REQUIRE(!l.inspector.empty());
    const bool inside_inspector = at.x >= l.inspector.min.x && at.x <= l.inspector.max().x &&
                                  at.y >= l.inspector.min.y && at.y <= l.inspector.max().y;
    CHECK_FALSE(inside_inspector);
    CHECK((at.x >= l.free.min.x && at.x <= l.free.max().x));  // still in the view the windows leave
  }
}
