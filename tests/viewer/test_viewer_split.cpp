// The viewer's split view and scripts on its state, on an OSMesa context: the
// left half of a split frame is the linear-blend view of a window half as wide,
// the right half the dual-quaternion view; a script drives the pose until it is
// stopped, and then the player goes on from the script's state.
#include <catch2/catch.hpp>

#include "core/io/timeline_script_reader.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/framebuffer.hpp"
#include "tests/viewer/image_columns.hpp"

using namespace skinlab;
using namespace skinlab::viewer;
using skinlab::test::columns;

namespace {

gpu::GlContext& context() {
  static std::unique_ptr<gpu::GlContext> c = gpu::create_headless_context(16, 16);
  c->make_current();
  return *c;
}

std::vector<ModelSlot> slots(const char* name) {
  ModelRequest r;
  r.model = name;
  return make_slots({r}, {});
}

// The cylinder twisted by 180 degrees (clip twist, key 3), paused there, drawn
// into a single-sampled framebuffer of `size`.
gpu::Image twisted_frame(ViewSettings view, glm::ivec2 size) {
  ViewerApp app(slots("cylinder"), view);
  app.select(0, float(size.x) / float(size.y));
  REQUIRE(app.model());
  Player& p = *app.player();
  p.play(app.model()->find_clip("twist"));
  p.seek_frame(3.0);
  p.set_playing(false);
  app.update(0.0);
  gpu::Framebuffer fb(size.x, size.y, 1);
  fb.bind();
  app.render(size);
  CHECK(app.draw_refusal().empty());
  gpu::Image image;
  fb.read_back(image);
  return image;
}

// Pixels unlike the top-left corner (the background).
int model_pixels(const gpu::Image& a) {
  int n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(a.rgba[i + c]) - int(a.rgba[c])) > 8) {
        ++n;
        break;
      }
  return n;
}

}  // namespace

TEST_CASE("split view: LBS on the left half, DQS on the right, each as a half-wide window draws it", "[split]") {
  context();
  ViewSettings view;
  view.display = gpu::DisplayOptions{};  // the mesh alone
  view.split = true;
  const gpu::Image split = twisted_frame(view, {160, 80});
  view.split = false;
  view.display.method = SkinningMethod::linear_blend;
  const gpu::Image lbs = twisted_frame(view, {80, 80});
  view.display.method = SkinningMethod::dual_quaternion;
  const gpu::Image dqs = twisted_frame(view, {80, 80});
  const gpu::Image left = columns(split, 0, 80), right = columns(split, 80, 80);
  CHECK(gpu::count_differing_pixels(left, lbs, 8) <= 8);
  CHECK(gpu::count_differing_pixels(right, dqs, 8) <= 8);
  // The methods differ: at 180 degrees linear blend pinches the tube to a point.
  const int left_pixels = model_pixels(left), right_pixels = model_pixels(right);
  INFO("model pixels: LBS " << left_pixels << ", DQS " << right_pixels);
  CHECK(gpu::count_differing_pixels(left, right, 8) > 200);
  CHECK(left_pixels < 0.8 * right_pixels);
}

TEST_CASE("turning the split view on frames the model for a half-wide view", "[split]") {
  context();
  ViewerApp app(slots("cylinder"), ViewSettings{});
  app.select(0, 2.0f);
  REQUIRE(app.render_model());
  const auto& points = app.render_model()->framing_points();
  auto same = [](const gpu::OrbitCamera& a, const gpu::OrbitCamera& b) {
    return gpu::view_matrix(a) == gpu::view_matrix(b) && a.fov_y_degrees == b.fov_y_degrees;
  };
  CHECK(same(app.camera(), gpu::frame_points(points, 2.0f)));
  app.set_split(true, 2.0f);
  CHECK(app.settings().split);
  CHECK(app.view_aspect(2.0f) == 1.0f);
  // Framed for the half-wide view (from the direction looked from, here the home one):
  // never nearer than for the whole width.
  CHECK(same(app.camera(), gpu::frame_points(points, 1.0f)));
  CHECK(app.camera().distance >= gpu::frame_points(points, 2.0f).distance);
  app.reset_camera();
  CHECK(same(app.camera(), gpu::frame_points(points, 1.0f)));
  app.set_split(false, 2.0f);
  app.reset_camera();
  CHECK(same(app.camera(), gpu::frame_points(points, 2.0f)));
}

TEST_CASE("a script drives the viewer's pose, and stopping it hands its state to the player", "[split][script]") {
  context();
  ViewerApp app(slots("cat"), ViewSettings{});
  app.select(0, 1.0f);
  REQUIRE(app.model());
  const Model& m = *app.model();
  const char* text = "play walk\nat 1.0 crossfade sit 1.0 ease-in\nend 3\n";
  app.play_script(parse_timeline_text(text, "s.script"));
  REQUIRE(app.script());
  TimelineScript reference_script = parse_timeline_text(text, "s.script");
  bind_timeline(reference_script, m, &app.blink_rig());
  Timeline reference(m, reference_script, &app.blink_rig());
  Pose expected;
  for (int i = 0; i < 3; ++i) app.update(0.5);  // 1.5 s: halfway through the fade
  reference.evaluate(1.5, expected);
  CHECK(app.pose().skinning == expected.skinning);
  CHECK(app.script()->player().transition_weight() == Approx(0.25f));  // ease-in: (1/2)^2
  // The panel's player is not what moves while the script plays.
  CHECK(app.player()->clock() == 0.0);

  app.stop_script();
  CHECK(app.script() == nullptr);
  CHECK(app.player()->clip() == m.find_clip("sit"));
  CHECK(app.player()->in_transition());
  CHECK(app.player()->clock() == 1.5);
  CHECK(app.pose().skinning == expected.skinning);  // nothing jumps
  app.update(0.25);
  reference.evaluate(1.75, expected);
  const std::vector<glm::mat4> after = app.pose().skinning;
  for (std::size_t j = 0; j < after.size(); ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) CHECK(after[j][c][r] == Approx(expected.skinning[j][c][r]).margin(1e-4));

  // A script ends with its model: selecting another drops it.
  app.play_script(parse_timeline_text(text, "s.script"));
  app.select(1, 1.0f);
  CHECK(app.script() == nullptr);
  // The cylinder has no walk: the line is named.
  try {
    app.play_script(parse_timeline_text(text, "s.script"));
    FAIL("the cylinder accepted a walk");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).rfind("s.script:1:", 0) == 0);
  }
  CHECK(app.script() == nullptr);
}

TEST_CASE("the automatic blink through the viewer's update", "[split][animation]") {
  context();
  ViewerApp app(slots("cat"), ViewSettings{});
  app.select(0, 1.0f);
  REQUIRE(app.can_blink());
  app.player()->set_playing(false);
  app.update(0.0);
  const std::vector<glm::mat4> open = app.pose().skinning;
  app.animation().auto_blink.enabled = true;
  app.animation().auto_blink.interval = 0.5;
  auto moved = [&] {
    float d = 0.0f;
    for (std::size_t j = 0; j < open.size(); ++j)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(open[j][c][r] - app.pose().skinning[j][c][r]));
    return d;
  };
  app.update(0.4);
  CHECK(moved() == 0.0f);
  app.update(0.18);  // 0.58: 80 ms into the blink due at 0.5, the lids shut
  CHECK(moved() > 1e-3f);
  app.update(0.2);  // 0.78: over
  CHECK(moved() == 0.0f);
}
