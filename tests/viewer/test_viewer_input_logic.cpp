// The viewer's input and readouts without a window: the click/drag gesture, the
// event queue, the shortcut table, the docked layout, zoom toward the cursor, the
// timeline's text, a clip chosen while paused, printed numbers, and the lesson's
// formulas and figures. Expected values are worked out by hand in the comments.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

#include <glm/gtc/quaternion.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/common/usage_error.hpp"
#include "app/viewer/animation_controls.hpp"
#include "app/viewer/camera_controls.hpp"
#include "app/viewer/event_queue.hpp"
#include "app/viewer/layout.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/playback.hpp"
#include "app/viewer/pointer_gesture.hpp"
#include "app/viewer/readout.hpp"
#include "app/viewer/shortcuts.hpp"
#include "core/anim/pose.hpp"
#include "core/model/cylinder.hpp"
#include "core/rig/heat_diffusion.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

using PK = PointerEvent::Kind;
using AK = PointerAction::Kind;

PointerEvent ev(PK kind, float x, float y, int button = 0) {
  return {.kind = kind, .button = button, .position = {x, y}};
}

}  // namespace

TEST_CASE("gesture: a press and release within 4 pixels is a click and never a drag", "[input]") {
  PointerGesture g;
  CHECK(g.feed(ev(PK::press, 100, 100), false).kind == AK::none);
  // 3 px right, 2.5 px down: 3.9 px from the press, inside the threshold.
  CHECK(g.feed(ev(PK::move, 103, 102.5f), false).kind == AK::none);
  CHECK(g.feed(ev(PK::move, 101, 99), false).kind == AK::none);
  const PointerAction a = g.feed(ev(PK::release, 102, 101), false);
  CHECK(a.kind == AK::click);
  CHECK(a.position == glm::vec2(100, 100));  // where the press aimed
  CHECK(!g.held());
}

TEST_CASE("gesture: a drag starts only past the threshold, with the motion from the press", "[input]") {
  PointerGesture g;
  g.feed(ev(PK::press, 10, 10), false);
  CHECK(g.feed(ev(PK::move, 13, 10), false).kind == AK::none);  // 3 px
  PointerAction a = g.feed(ev(PK::move, 15, 10), false);        // 5 px: a drag of 5
  CHECK(a.kind == AK::drag);
  CHECK(a.delta == glm::vec2(5, 0));
  a = g.feed(ev(PK::move, 16, 8), false);  // once dragging, every move counts
  CHECK(a.kind == AK::drag);
  CHECK(a.delta == glm::vec2(1, -2));
  a = g.feed(ev(PK::release, 16, 8), false);
  CHECK(a.kind == AK::none);  // a drag ends with no click
  // A press and release 6 px apart with no move between: the motion, no click.
  g.feed(ev(PK::press, 0, 0, 1), false);
  a = g.feed(ev(PK::release, 6, 0, 1), false);
  CHECK(a.kind == AK::drag);
  CHECK(a.button == 1);
  CHECK(a.delta == glm::vec2(6, 0));
}

TEST_CASE("gesture: a press the interface owns does nothing in the view, other buttons wait", "[input]") {
  PointerGesture g;
  g.feed(ev(PK::press, 10, 10), true);
  CHECK(g.feed(ev(PK::move, 50, 10), false).kind == AK::none);
  CHECK(g.feed(ev(PK::release, 50, 10), false).kind == AK::none);
  g.feed(ev(PK::press, 10, 10), false);
  CHECK(g.feed(ev(PK::press, 10, 10, 1), false).kind == AK::none);    // right while left held
  CHECK(g.feed(ev(PK::release, 10, 10, 1), false).kind == AK::none);  // not the held button
  CHECK(g.feed(ev(PK::release, 10, 10), false).kind == AK::click);
  PointerEvent wheel = ev(PK::wheel, 5, 5);
  wheel.wheel = 2.0f;
  CHECK(g.feed(wheel, false).kind == AK::wheel);
  CHECK(g.feed(wheel, false).wheel == 2.0f);
  CHECK(g.feed(wheel, true).kind == AK::none);  // over a panel window
}

TEST_CASE("event queue: first in, first out, across the ring's end, and a full one drops and counts", "[input]") {
  EventQueue<int, 3> q;
  int out = 0;
  CHECK(!q.pop(out));
  for (int round = 0; round < 4; ++round) {  // head wraps round the 3 slots
    CHECK(q.push(2 * round));
    CHECK(q.push(2 * round + 1));
    REQUIRE(q.pop(out));
    CHECK(out == 2 * round);
    REQUIRE(q.pop(out));
    CHECK(out == 2 * round + 1);
  }
  CHECK(q.push(1));
  CHECK(q.push(2));
  CHECK(q.push(3));
  CHECK(!q.push(4));
  CHECK(q.dropped() == 1);
  CHECK(q.size() == 3);
}

TEST_CASE("shortcuts: presses count once, arrows repeat, Ctrl+Q quits, Esc is not quit", "[input]") {
  CHECK(action_for({GLFW_KEY_PAGE_DOWN, GLFW_PRESS, 0}) == Action::lesson_next);
  CHECK(action_for({GLFW_KEY_PAGE_DOWN, GLFW_REPEAT, 0}) == Action::none);
  CHECK(action_for({GLFW_KEY_PAGE_DOWN, GLFW_RELEASE, 0}) == Action::none);
  CHECK(action_for({GLFW_KEY_RIGHT, GLFW_REPEAT, 0}) == Action::step_forward);
  CHECK(action_for({GLFW_KEY_LEFT, GLFW_REPEAT, 0}) == Action::step_back);
  CHECK(action_for({GLFW_KEY_SPACE, GLFW_REPEAT, 0}) == Action::none);
  CHECK(action_for({GLFW_KEY_Q, GLFW_PRESS, GLFW_MOD_CONTROL}) == Action::quit);
  CHECK(action_for({GLFW_KEY_Q, GLFW_PRESS, GLFW_MOD_CONTROL | GLFW_MOD_NUM_LOCK}) == Action::quit);
  CHECK(action_for({GLFW_KEY_Q, GLFW_PRESS, 0}) == Action::none);
  CHECK(action_for({GLFW_KEY_ESCAPE, GLFW_PRESS, 0}) == Action::escape);
  CHECK(action_for({GLFW_KEY_S, GLFW_PRESS, GLFW_MOD_CONTROL}) == Action::none);
  CHECK(action_for({GLFW_KEY_F1, GLFW_PRESS, 0}) == Action::help);
  CHECK(action_for({GLFW_KEY_SLASH, GLFW_PRESS, GLFW_MOD_SHIFT}) == Action::help);  // ?
  CHECK(action_for({GLFW_KEY_KP_7, GLFW_PRESS, 0}) == Action::view_top);
  CHECK(action_for({GLFW_KEY_5, GLFW_PRESS, 0}) == Action::view_three_quarter);
  // Every key action is listed for the help, and each listed key maps to its own row's action.
  int keyed = 0;
  for (const Shortcut& s : shortcuts()) {
    CHECK(std::string(s.does).size() > 0);
    if (s.key == 0) continue;
    ++keyed;
    CHECK(action_for({s.key, GLFW_PRESS, s.mods}) == s.action);
  }
  CHECK(keyed >= 20);
}

TEST_CASE("layout: the windows dock to the edges and the free area is what they leave", "[layout]") {
  // 1280 x 800, everything open: panel 380 (< 40 % = 512), timeline 64 at y 736,
  // lesson 28 % of 800 = 224 -> 220 (its maximum) at y 516; free from x 380 to
  // 1280, y 0 to 516 (the inspector floats over it). The inspector at most 480
  // wide (< 45 % = 576), as high as the free area: at the right edge from x 800.
  Layout l = dock_windows({.window = {1280, 800}, .panel = true, .timeline = true, .lesson = true, .inspector = true});
  CHECK(l.panel.size == glm::vec2(380, 800));
  CHECK(l.timeline.min == glm::vec2(380, 736));
  CHECK(l.timeline.size == glm::vec2(900, 64));
  CHECK(l.lesson.min == glm::vec2(380, 516));
  CHECK(l.inspector.min == glm::vec2(800, 0));
  CHECK(l.inspector.size == glm::vec2(480, 516));
  CHECK(l.inspector_bounds.min == l.inspector.min);
  CHECK(l.inspector_bounds.size == l.inspector.size);
  CHECK(l.free.min == glm::vec2(380, 0));
  CHECK(l.free.size == glm::vec2(900, 516));
  const gpu::ViewRegion r = region_of(l.free, {{0, 0}, {1280, 800}});
  CHECK(r.left == Approx(-1.0 + 2.0 * 380 / 1280));  // -0.40625
  CHECK(r.right == Approx(1.0));
  CHECK(r.top == Approx(1.0));
  CHECK(r.bottom == Approx(1.0 - 2.0 * 516 / 800));  // -0.29
  // 800 x 500: panel 40 % = 320, timeline 64 at 436, lesson 28 % = 140 at 296:
  // free 480 x 296 at x 320; the inspector at most 45 % = 360 wide.
  l = dock_windows({.window = {800, 500}, .panel = true, .timeline = true, .lesson = true, .inspector = true});
  CHECK(l.panel.size.x == Approx(320));
  CHECK(l.lesson.min.y == Approx(296));
  CHECK(l.inspector.min.x == Approx(440));
  CHECK(l.inspector.size == glm::vec2(360, 296));
  CHECK(l.free.size == glm::vec2(480, 296));
  // Sized to its content (300 x 200), at each dock: the top or bottom of the free
  // area's right or left edge, or the bottom of the panel's column (at most 60 %
  // of the height there, the panel above it).
  using C = InspectorDock::Column;
  LayoutInput in{.window = {1280, 800},
                 .panel = true,
                 .timeline = true,
                 .lesson = false,
                 .inspector = true,
                 .inspector_size = {300, 200}};
  const auto at = [&](C column, bool bottom) {
    in.inspector_dock = {column, bottom};
    return dock_windows(in);
  };
  CHECK(at(C::right_edge, false).inspector.min == glm::vec2(980, 0));
  CHECK(at(C::right_edge, true).inspector.min == glm::vec2(980, 536));  // above the timeline at 736
  CHECK(at(C::beside_panel, false).inspector.min == glm::vec2(380, 0));
  CHECK(at(C::beside_panel, true).inspector.min == glm::vec2(380, 536));
  l = at(C::panel, true);
  CHECK(l.inspector.min == glm::vec2(0, 600));
  CHECK(l.inspector.size == glm::vec2(300, 200));
  CHECK(l.panel.size == glm::vec2(380, 600));
  CHECK(l.free.min == glm::vec2(380, 0));  // the view keeps its room
  CHECK(l.free.size == glm::vec2(900, 736));
  // Content taller than the panel's column allows (0.6 x 800 = 480): 480, scrolling.
  in.inspector_size = {300, 700};
  l = at(C::panel, true);
  CHECK(l.inspector.min.x == 0);
  CHECK(l.inspector.min.y == Approx(320));
  CHECK(l.inspector.size.x == 300);
  CHECK(l.inspector.size.y == Approx(480));
  CHECK(l.panel.size.y == Approx(320));
  // Panel hidden (H): the whole window is free, nothing docked.
  l = dock_windows({.window = {800, 500}, .panel = false, .timeline = true, .lesson = true, .inspector = true});
  CHECK(l.free.size == glm::vec2(800, 500));
  CHECK(l.lesson.empty());
  CHECK(l.timeline.empty());
  CHECK(l.inspector.empty());
}

TEST_CASE("zoom toward the cursor: the point under it stays under it", "[camera]") {
  gpu::OrbitCamera c;
  c.target = {1, 2, 3};
  c.distance = 40;
  const float aspect = 1.6f;
  const glm::vec2 cursor(0.5f, -0.25f);
  // The point under the cursor at the target's depth, found by unprojecting.
  const glm::mat4 inv = glm::inverse(gpu::view_projection_matrix(c, aspect));
  const glm::vec4 t = gpu::view_projection_matrix(c, aspect) * glm::vec4(c.target, 1.0f);
  glm::vec4 p = inv * glm::vec4(cursor, t.z / t.w, 1.0f);
  const glm::vec3 under = glm::vec3(p) / p.w;
  zoom_toward(c, 3.0f, cursor, aspect);
  CHECK(c.distance == Approx(40.0f * std::pow(0.9f, 3.0f)));
  const glm::vec4 q = gpu::view_projection_matrix(c, aspect) * glm::vec4(under, 1.0f);
  CHECK(q.x / q.w == Approx(0.5f).margin(1e-4));
  CHECK(q.y / q.w == Approx(-0.25f).margin(1e-4));
  // At the centre it is a plain zoom: the target stays.
  gpu::OrbitCamera d;
  zoom_toward(d, 1.0f, {0, 0}, aspect);
  CHECK(glm::length(d.target) == Approx(0.0f).margin(1e-6));
}

TEST_CASE("readouts: no -0 at the printed precision, axes of length 1", "[inspector]") {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", shown(-0.00004, 4));
  CHECK(std::string(text) == "0.0000");
  std::snprintf(text, sizeof text, "%.4f", shown(-0.00006, 4));
  CHECK(std::string(text) == "-0.0001");
  const glm::vec3 a = shown_axis({0.9912f, 0.1405f, -0.0817f});  // length 1.004 as the issue saw
  CHECK(glm::length(a) == Approx(1.0f));
  CHECK(a.x / a.y == Approx(0.9912f / 0.1405f));
  CHECK(shown_axis({0, 0, 0}) == glm::vec3(1, 0, 0));
}

TEST_CASE("timeline: clip, seconds and frame n / N, and a clip chosen while paused shows at once", "[playback]") {
  Model m = make_cylinder(CylinderParams{});  // bend and twist: 4 keys at 1 key per second
  Player p(m);
  p.set_playing(false);
  p.seek_frame(2.0);
  char text[128];
  format_timeline(p, text, sizeof text);
  CHECK(std::string(text) == "bend   2.00 s   frame 2 / 3");
  p.seek_frame(1.5);
  format_timeline(p, text, sizeof text);
  CHECK(std::string(text) == "bend   1.50 s   frame 1.5 / 3");
  // Paused at frame 3 of bend, twist chosen with a 0.5 s fade: a cut, no fade waits for play.
  p.seek_frame(3.0);
  ClipTransition fade;
  fade.seconds = 0.5f;
  change_clip(p, m.find_clip("twist"), fade);
  CHECK(p.clip() == m.find_clip("twist"));
  CHECK(!p.in_transition());
  // Playing, the same choice fades.
  p.set_playing(true);
  change_clip(p, m.find_clip("bend"), fade);
  CHECK(p.in_transition());
}

TEST_CASE("lesson: formulas break only between whole pieces", "[lesson]") {
  std::vector<std::string> pieces;
  for_each_formula_piece("G_j = G_p(j) L_j:   q_j = q_p q_l,   t_j = t_p + q_p t_l q_p*",
                         [&](std::string_view p) { pieces.emplace_back(p); });
  REQUIRE(pieces.size() == 3);
  CHECK(pieces[0] == "G_j = G_p(j) L_j:");
  CHECK(pieces[1] == "q_j = q_p q_l,");
  CHECK(pieces[2] == "t_j = t_p + q_p t_l q_p*");
  // Every step's formula: no piece ends on an operator (it would have been cut mid-expression).
  for (int i = 0; i < lesson_step_count(); ++i) {
    INFO("step " << i + 1);
    for_each_formula_piece(lesson_step(i).formula, [&](std::string_view p) {
      REQUIRE(!p.empty());
      const char last = p.back();
      CHECK(std::string("=+-/(").find(last) == std::string::npos);
      CHECK(p.size() <= 60);  // fits one line of the lesson window at 800 x 500 (480 units, 7 per character)
    });
  }
}

namespace {

// The lesson's step called `name` (steps are found by name, never by number).
const LessonStep& step_named(const char* name) {
  const int i = lesson_step_named(name);
  REQUIRE(i >= 0);
  return lesson_step(i);
}

}  // namespace

TEST_CASE("lesson: every step has its own name, which --lesson takes as it takes a number", "[lesson]") {
  std::vector<std::string> names;
  for (int i = 0; i < lesson_step_count(); ++i) {
    const std::string name = lesson_step(i).name;
    INFO("step " << i + 1 << ": " << name);
    CHECK(!name.empty());
    CHECK(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") == std::string::npos);
    CHECK(std::find(names.begin(), names.end(), name) == names.end());
    names.push_back(name);
    CHECK(lesson_step_named(name) == i);
    CHECK(parse_lesson_step(name) == i);
    CHECK(parse_lesson_step(std::to_string(i + 1)) == i);
  }
  CHECK(lesson_step_named("no-such-step") == -1);
  // The automatic weights' step comes right after the linear weights (Q20).
  CHECK(lesson_step_named("heat-weights") == lesson_step_named("linear-weights") + 1);
  for (const char* bad : {"0", "-1", "99", "", "rigid", "Rigid weights", "3x"}) {
    INFO("--lesson '" << bad << "'");
    try {
      parse_lesson_step(bad);
      FAIL("accepted");
    } catch (const UsageError& e) {
      CHECK(std::string(e.what()).find("--lesson") != std::string::npos);
    }
  }
}

TEST_CASE("lesson: the automatic weights' step shows bone heat's constant as core/rig solves with it", "[lesson]") {
  char c[32];
  std::snprintf(c, sizeof c, "(c = %g)", kHeatC);
  CHECK(std::string(step_named("heat-weights").formula).find(c) != std::string::npos);
}

TEST_CASE("lesson: step 1's figures are the cylinder's", "[lesson]") {
  const CylinderParams p;  // what step 1 builds
  const Mesh mesh = build_cylinder_mesh(p.radius, p.length, p.samples_around, p.samples_along);
  const std::string text = step_named("cylinder-mesh").explanation;
  const std::string formula = step_named("cylinder-mesh").formula;
  CHECK(text.find("m = " + std::to_string(p.samples_along) + " rings") != std::string::npos);
  CHECK(text.find("n = " + std::to_string(p.samples_around) + " vertices around") != std::string::npos);
  CHECK(text.find(std::to_string(p.samples_around + 1) + " stored per ring") != std::string::npos);
  CHECK(text.find(std::to_string(mesh.vertex_count()) + " vertices") != std::string::npos);
  CHECK(mesh.vertex_count() == 40u * 41u);  // 40 rings of 40 + the seam copy
  char r[32], l[32];
  std::snprintf(r, sizeof r, "r = %g", static_cast<double>(p.radius));
  std::snprintf(l, sizeof l, "L = %g", static_cast<double>(p.length));
  CHECK(formula.find(r) != std::string::npos);
  CHECK(formula.find(l) != std::string::npos);
}

TEST_CASE("lesson: the skeleton and clip figures of its first steps are the cylinder's", "[lesson]") {
  const Model m = make_cylinder(CylinderParams{});
  // Step 2: "three joints on the axis, at z = 0, 25 and 50, none rotated".
  Pose pose;
  evaluate_bind_pose(m, pose);
  REQUIRE(m.joint_count() == 3);
  const float z[] = {0.0f, 25.0f, 50.0f};
  for (int j = 0; j < 3; ++j) {
    CHECK(pose.global[static_cast<std::size_t>(j)].translation == glm::vec3(0.0f, 0.0f, z[j]));
    CHECK(std::abs(pose.global[static_cast<std::size_t>(j)].rotation.w) == Approx(1.0f));
  }
  CHECK(std::string(step_named("bind-skeleton").explanation).find("at z = 0, 25 and 50, none rotated") !=
        std::string::npos);
  // Step 4: "four key poses k = 0 to 3, joint 1 turned by 0, 30, 60 and 90 degrees about x";
  // step 3: "at key 2 joint 1 turns 60 degrees".
  const int bend = m.find_clip("bend");
  REQUIRE(bend >= 0);
  REQUIRE(m.clips[static_cast<std::size_t>(bend)].key_count() == 4);
  for (int k = 0; k < 4; ++k) {
    evaluate_pose(m, bend, k, ClipEnd::clamp, pose);
    const glm::quat q = pose.local[1].rotation;
    CHECK(glm::degrees(glm::angle(q)) == Approx(30.0f * static_cast<float>(k)).margin(1e-3));
    if (k > 0) CHECK(glm::abs(glm::axis(q).x) == Approx(1.0f));
  }
  CHECK(std::string(step_named("animated-skeleton").explanation)
            .find("joint 1 turned by 0, 30, 60 and 90 degrees about x") != std::string::npos);
  CHECK(std::string(step_named("local-global").explanation).find("at key 2 joint 1 turns 60 degrees") !=
        std::string::npos);
}
