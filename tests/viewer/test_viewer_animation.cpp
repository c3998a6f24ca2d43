// The viewer's animation controls over core's Player: a clip change as a cut or
// an eased crossfade, the automatic blink on its schedule, timeline scripts in
// the viewer (the same pose as core's Timeline at the same time), and their
// command-line options.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/timeline_script_reader.hpp"
#include "app/viewer/animation_controls.hpp"
#include "app/viewer/script_playback.hpp"
#include "app/viewer/viewer_args.hpp"
#include "core/model/cylinder.hpp"
#include "core/error.hpp"
#include "core/io/model_loader.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

const Model& own_cat() {
  static const Model m = [] {
    ModelRequest r;
    r.model = "cat";
    return load_model(r);
  }();
  return m;
}

float max_difference(const Pose& a, const Pose& b) {
  float d = 0.0f;
  for (std::size_t j = 0; j < a.skinning.size(); ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a.skinning[j][c][r] - b.skinning[j][c][r]));
  return d;
}

bool same_bits(const Pose& a, const Pose& b) {
  if (a.skinning.size() != b.skinning.size()) return false;
  for (std::size_t j = 0; j < a.skinning.size(); ++j)
    if (a.skinning[j] != b.skinning[j]) return false;
  return true;
}

// docs/formats.md's example: walk, ease into sitting, blink on the way.
const char* const kScript =
    "play walk\n"
    "at 1.2 blink\n"
    "at 2.0 crossfade sit 0.8 ease-in-out\n"
    "loop clamp\n"
    "at 3.5 blink\n"
    "end 4.5\n";

}  // namespace

TEST_CASE("a clip change cuts at 0 seconds, otherwise fades in with the easing", "[animation]") {
  const Model m = make_cylinder({});  // clips bend, twist
  Player p(m);
  change_clip(p, 1, ClipTransition{0.0f, Easing::linear});
  CHECK(p.clip() == 1);
  CHECK_FALSE(p.in_transition());
  change_clip(p, 0, ClipTransition{0.5f, Easing::ease_in_out});
  CHECK(p.clip() == 0);
  REQUIRE(p.in_transition());
  p.advance(0.1);  // t = 0.2 of the fade: smoothstep 3 (0.2)^2 - 2 (0.2)^3 = 0.104
  CHECK(p.transition_weight() == Approx(0.104f).margin(1e-6));
  p.advance(0.15);  // t = 0.5: 0.5
  CHECK(p.transition_weight() == Approx(0.5f).margin(1e-6));
  p.advance(0.26);
  CHECK_FALSE(p.in_transition());
}

TEST_CASE("the automatic blink starts each blink at its own time, whatever the frame steps", "[animation]") {
  const Model& m = own_cat();
  const BlinkRig rig = make_blink_rig(m);
  REQUIRE_FALSE(rig.empty());
  // The lids shut on a still base pose: the blink's closure 80 ms in is 1.
  Player still(m);
  still.set_playing(false);
  Pose shut;
  shut.resize(m.joint_count());
  still.evaluate_local(shut.local);
  apply_blink(rig, blink_weight(0.08), shut.local);
  finish_pose(m, shut);
  Pose open;
  still.evaluate(open);
  REQUIRE(max_difference(open, shut) > 1e-3f);

  for (const double step : {0.3, 0.04, 1.0 / 30.0}) {
    INFO("step " << step);
    Player p(m);
    p.set_playing(false);  // blinks run on the wall clock, also while paused
    AutoBlink b;
    b.enabled = true;
    b.interval = 1.0;
    Pose pose;
    int blinking_frames = 0;
    while (p.clock() + step < 1.0) {
      advance_with_auto_blink(p, b, rig, step);
      CHECK(p.active_layers() == 0);
    }
    // The steps land on 1.08 (the blink due at 1.0, shut 80 ms later).
    advance_with_auto_blink(p, b, rig, 1.08 - p.clock());
    CHECK(p.active_layers() == 1);
    p.evaluate(pose);
    CHECK(max_difference(pose, shut) < 1e-5f);
    CHECK(b.next == 2.0);
    // The next two at 2.0 and 3.0, each 200 ms long; open in between.
    while (p.clock() < 3.5) {
      advance_with_auto_blink(p, b, rig, step);
      const double since = p.clock() - std::floor(p.clock());
      if (since < kBlinkSeconds - 1e-9) {
        ++blinking_frames;
        CHECK(p.active_layers() == 1);
      }
      if (since > kBlinkSeconds + 1e-9) CHECK(p.active_layers() == 0);
    }
    CHECK(blinking_frames >= (step < 0.1 ? 8 : 1));  // 0.3 s steps see only the one at 3.0
    p.evaluate(pose);
    CHECK(same_bits(pose, open));  // each blink over: the base pose, bit for bit
  }

  // A step passing the due time: the blink began at 1.0, so at 1.25 it is over
  // (started at the frame, 1.25, it would run until 1.45).
  Player p(m);
  AutoBlink b;
  b.enabled = true;
  b.interval = 1.0;
  advance_with_auto_blink(p, b, rig, 0.9);
  advance_with_auto_blink(p, b, rig, 0.35);
  CHECK(p.clock() == Approx(1.25));
  CHECK(p.active_layers() == 0);
  advance_with_auto_blink(p, b, rig, 1.0);  // to 2.25, past 2.0: the next began there, over at 2.2
  CHECK(p.active_layers() == 0);
  CHECK(b.next == 3.0);
}

TEST_CASE("the automatic blink off, re-enabled, or without eyelids", "[animation]") {
  const Model& m = own_cat();
  const BlinkRig rig = make_blink_rig(m);
  Player p(m);
  AutoBlink b;
  b.interval = 0.5;
  for (int i = 0; i < 20; ++i) {
    advance_with_auto_blink(p, b, rig, 0.1);
    CHECK(p.active_layers() == 0);
  }
  b.enabled = true;  // from clock 2.0: the first at 2.5
  advance_with_auto_blink(p, b, rig, 0.45);
  CHECK(p.active_layers() == 0);
  advance_with_auto_blink(p, b, rig, 0.1);
  CHECK(p.active_layers() == 1);
  // An interval under a blink's length is raised to kMinAutoBlinkInterval.
  b.interval = 0.0;
  b.next = -1.0;
  const double start = p.clock();
  advance_with_auto_blink(p, b, rig, 1.0);
  CHECK(b.next == Approx(start + 5 * kMinAutoBlinkInterval));

  const Model cylinder = make_cylinder({});
  const BlinkRig none = make_blink_rig(cylinder);
  REQUIRE(none.empty());
  Player q(cylinder);
  AutoBlink on;
  on.enabled = true;
  on.interval = 0.5;
  advance_with_auto_blink(q, on, none, 3.0);
  CHECK(q.clock() == Approx(3.0));
  CHECK(q.active_layers() == 0);
}

TEST_CASE("a script in the viewer shows core's Timeline pose at its clock, then starts over", "[animation][script]") {
  const Model& m = own_cat();
  const BlinkRig rig = make_blink_rig(m);
  const TimelineScript script = parse_timeline_text(kScript, "cat.script");
  ScriptPlayback s(m, script, rig);
  CHECK(s.duration() == 4.5);
  TimelineScript reference_script = script;
  bind_timeline(reference_script, m, &rig);
  Timeline reference(m, reference_script, &rig);
  Pose viewer, cli;
  for (const double t : {0.0, 1.25, 2.4, 2.9, 3.58, 4.25}) {
    INFO("t = " << t);
    s.seek(t);
    s.evaluate(viewer);
    reference.evaluate(t, cli);
    CHECK(same_bits(viewer, cli));
  }
  // During the crossfade (2.0 to 2.8) the player is between walk and sit.
  s.seek(2.4);
  s.evaluate(viewer);
  CHECK(s.player().in_transition());
  CHECK(s.player().transition_weight() == Approx(0.5f).margin(1e-6));  // smoothstep at t = 1/2
  CHECK(m.clips[static_cast<std::size_t>(s.player().clip())].name == "sit");
  // The clock moves by the frames' time and wraps at the end: 4.0 + 1.0 = 5.0 -> 0.5.
  s.seek(4.0);
  s.advance(1.0);
  CHECK(s.time() == 0.5);
  s.evaluate(viewer);
  reference.evaluate(0.5, cli);
  CHECK(same_bits(viewer, cli));
  s.seek(4.5);
  CHECK(s.time() == 0.0);
}

TEST_CASE("a script whose clip the model lacks is refused, naming the line", "[animation][script]") {
  const Model m = make_cylinder({});
  const BlinkRig none = make_blink_rig(m);
  try {
    ScriptPlayback s(m, parse_timeline_text("play bend\nat 1 crossfade walk 0.5\n", "t.script"), none);
    FAIL("accepted a clip the cylinder lacks");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).rfind("t.script:2:", 0) == 0);
  }
  CHECK_THROWS_AS(ScriptPlayback(m, parse_timeline_text("blink\n", "b.script"), none), Error);
}

TEST_CASE("the animation options of the command line", "[args][animation]") {
  const ViewerArgs a = parse_viewer_args(
      {"cat", "--script", "s.txt", "--fps", "30", "--auto-blink", "3.5", "--split", "--show", "mesh"});
  CHECK(a.script == "s.txt");
  CHECK(a.fps == 30.0);
  CHECK(a.auto_blink == 3.5);
  CHECK(a.view.split);  // --split holds whatever --show lists
  CHECK(parse_viewer_args({"--show", "mesh,split"}).view.split);
  CHECK_FALSE(parse_viewer_args({"--show", "mesh"}).view.split);
  CHECK_FALSE(parse_viewer_args({}).view.split);
  CHECK(parse_viewer_args({}).fps == 0.0);
  CHECK(parse_viewer_args({}).auto_blink == 0.0);
  CHECK_THROWS_AS(parse_viewer_args({"--fps", "0"}), UsageError);
  CHECK_THROWS_AS(parse_viewer_args({"--fps", "-30"}), UsageError);
  CHECK_THROWS_AS(parse_viewer_args({"--fps", "fast"}), UsageError);
  CHECK_THROWS_AS(parse_viewer_args({"--auto-blink", "0.1"}), UsageError);
  CHECK_THROWS_AS(parse_viewer_args({"--script", "s.txt", "--clip", "walk"}), UsageError);
  CHECK_THROWS_AS(parse_viewer_args({"--script", "s.txt", "--frame", "2"}), UsageError);
  CHECK_THROWS_AS(parse_viewer_args({"--script", "s.txt", "--bind"}), UsageError);
}
