// Timeline scripts: parsing, errors naming their line, duration, and a pose at
// time T that depends on T alone.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstring>
#include <string>

#include "core/model/cylinder.hpp"
#include "core/error.hpp"
#include "core/io/timeline_script_reader.hpp"
#include "tests/alloc/counting_new.hpp"  // operator new counted (every form)

using namespace skinlab;

namespace {

Model cylinder() { return make_cylinder(CylinderParams{}); }

TimelineScript bound(const std::string& text, const Model& model) {
  TimelineScript s = parse_timeline_text(text, "walk.txt");
  const BlinkRig none = make_blink_rig(model);  // the cylinder has no eyelids
  bind_timeline(s, model, &none);
  return s;
}

double bend_angle(const Pose& pose) {
  const glm::quat q = pose.local[1].rotation;
  return glm::degrees(2.0 * std::atan2(double(q.x), double(q.w)));
}

// The message of the Error that parsing (and binding to the cylinder) throws.
std::string error_of(const std::string& text) {
  const Model model = cylinder();
  try {
    bound(text, model);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a script parses into timed events", "[timeline]") {
  const TimelineScript s = parse_timeline_text(
      "# a comment line\n"
      "play bend   # trailing comment\n"
      "\n"
      "at 1.0 crossfade twist 0.5 ease-in-out\n"
      "speed -2\n"  // no `at`: with the line before
      "at 1.5 loop ping-pong\n"
      "at 2 seek frame 1.5\n"
      "at 2.25 seek 0.5\n"
      "at 3 pause\n"
      "at 3.5 resume\n"
      "at 4 layer twist 0.25\n"
      "at 4\tcrossfade bend 1\r\n"
      "end 6\n",
      "s.txt");
  REQUIRE(s.file == "s.txt");
  REQUIRE(s.events.size() == 10);
  REQUIRE(s.end);
  REQUIRE(*s.end == 6.0);
  REQUIRE(s.end_line == 13);
  const auto& e = s.events;
  REQUIRE(e[0].command == TimelineCommand::play);
  REQUIRE(e[0].time == 0.0);
  REQUIRE(e[0].line == 2);
  REQUIRE(e[0].clip == "bend");
  REQUIRE(e[1].command == TimelineCommand::crossfade);
  REQUIRE(e[1].time == 1.0);
  REQUIRE(e[1].line == 4);
  REQUIRE(e[1].value == 0.5);
  REQUIRE(e[1].easing == Easing::ease_in_out);
  REQUIRE(e[2].command == TimelineCommand::speed);
  REQUIRE(e[2].time == 1.0);
  REQUIRE(e[2].value == -2.0);
  REQUIRE(e[3].command == TimelineCommand::loop);
  REQUIRE(e[3].mode == LoopMode::ping_pong);
  REQUIRE(e[4].command == TimelineCommand::seek_frame);
  REQUIRE(e[4].value == 1.5);
  REQUIRE(e[5].command == TimelineCommand::seek);
  REQUIRE(e[5].value == 0.5);
  REQUIRE(e[6].command == TimelineCommand::pause);
  REQUIRE(e[7].command == TimelineCommand::resume);
  REQUIRE(e[8].command == TimelineCommand::layer);
  REQUIRE(e[8].value == 0.25);
  REQUIRE(e[9].command == TimelineCommand::crossfade);
  REQUIRE(e[9].easing == Easing::linear);  // the default
  REQUIRE(e[9].line == 12);
}

TEST_CASE("a malformed line is reported with its file and number", "[timeline]") {
  const std::pair<const char*, const char*> cases[] = {
      {"play bend\njump twist\n", "walk.txt:2: unknown command 'jump'"},
      {"play bend\n\n# c\nat x play twist\n", "walk.txt:4: time 'x' is not a finite number"},
      {"at 2 play bend\nat 1 play twist\n", "walk.txt:2: time 1 is before the time of line 1"},
      {"at -1 play bend\n", "walk.txt:1: time -1 is negative"},
      {"at nan play bend\n", "walk.txt:1: time 'nan' is not a finite number"},
      {"at 1\n", "walk.txt:1: expected 'at SECONDS COMMAND"},
      {"play\n", "walk.txt:1: expected 'play CLIP'"},
      {"play bend twist\n", "walk.txt:1: expected 'play CLIP'"},
      {"play bend\nat 1 crossfade twist\n", "walk.txt:2: expected 'crossfade CLIP SECONDS [EASING]'"},
      {"at 1 crossfade twist 0.5 bouncy\n", "walk.txt:1: unknown easing 'bouncy'"},
      {"at 1 crossfade twist -0.5\n", "walk.txt:1: crossfade duration -0.5 is negative"},
      {"loop forever\n", "walk.txt:1: unknown loop mode 'forever'"},
      {"speed fast\n", "walk.txt:1: speed 'fast' is not a finite number"},
      {"speed 1e999\n", "walk.txt:1: speed '1e999' is not a finite number"},
      {"seek time 2\n", "walk.txt:1: expected 'seek SECONDS' or 'seek frame FRAME'"},
      {"layer twist 2\n", "walk.txt:1: layer weight 2 is outside [0, 1]"},
      {"pause now\n", "walk.txt:1: expected 'pause'"},
      {"end 2\nend 3\n", "walk.txt:2: a second 'end' (the first is on line 1)"},
      {"end 2\nat 3 play bend\n", "walk.txt:2: this event comes after the script's end (line 1)"},
      {"play bend\nat 1 crossfade sit 0.5\n", "walk.txt:2: cylinder has no clip 'sit' (it has bend, twist)"},
      {"play bend\nat 1.2 blink\n", "walk.txt:2: cylinder cannot blink ("},
      {"play be\x01nd\n", "walk.txt:1: control character"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = error_of(text);
    INFO("script: " << text << "message: " << message);
    REQUIRE(message.rfind(expected, 0) == 0);
    REQUIRE(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("a script file that cannot be opened names the file", "[timeline]") {
  try {
    parse_timeline_file("/nonexistent/dir/walk.txt");
    FAIL("no error");
  } catch (const Error& e) {
    REQUIRE(std::string(e.what()) == "/nonexistent/dir/walk.txt: cannot open the script: No such file or directory");
  }
}

TEST_CASE("a script's duration", "[timeline]") {
  const Model model = cylinder();
  // Without `end`: the last event's time plus one period of the clip then playing.
  REQUIRE(timeline_duration(bound("play bend\n", model), model) == 4.0);  // loop: 4 keys / 1 fps
  REQUIRE(timeline_duration(bound("", model), model) == 4.0);             // the first clip
  REQUIRE(timeline_duration(bound("loop clamp\nat 1 crossfade twist 0.5\n", model), model) == 4.0);
  REQUIRE(timeline_duration(bound("loop ping-pong\nat 1 play twist\n", model), model) == 7.0);
  REQUIRE(timeline_duration(bound("at 1 speed 2\n", model), model) == 3.0);
  REQUIRE(timeline_duration(bound("at 1 speed -0.5\n", model), model) == 9.0);
  REQUIRE(timeline_duration(bound("at 1 pause\n", model), model) == 1.0);
  // A fade or layer still running at that point extends it.
  REQUIRE(timeline_duration(bound("loop clamp\nat 1 crossfade twist 5\n", model), model) == 6.0);
  REQUIRE(timeline_duration(bound("at 1 pause\nat 1 layer twist\n", model), model) == 4.0);
  // `end` wins.
  REQUIRE(timeline_duration(bound("play bend\nend 2.5\n", model), model) == 2.5);
}

TEST_CASE("the pose at T follows the script's events", "[timeline]") {
  const Model model = cylinder();
  const TimelineScript s = bound(
      "play bend\n"
      "at 1 speed 2\n"  // from 1 s on, two keys per second
      "at 1.5 loop clamp\n"
      "at 2 speed -1\n"
      "at 2.5 pause\n"
      "at 3 seek frame 0.5\n"
      "at 3.5 resume\n",
      model);
  Timeline timeline(model, s, nullptr);
  Pose pose;
  const std::pair<double, double> expected[] = {
      {0.5, 15.0},   // frame 0.5
      {1.0, 30.0},   // frame 1
      {1.25, 45.0},  // 1 + 2 * 0.25
      {1.75, 75.0},  // frame 2 at 1.5, then 2 * 0.25 more
      {2.0, 90.0},   // frame 3, the end of the clamped clip
      {2.25, 82.5},  // back 0.25 keys
      {2.75, 75.0},  // paused at 2.5 at frame 2.5
      {3.25, 15.0},  // seek to frame 0.5, paused
      {4.0, 0.0},    // resumed at speed -1 from 0.5 at 3.5: 0.5 - 0.5 = 0
      {5.0, 0.0},    // held at 0 (clamp)
  };
  for (const auto& [t, angle] : expected) {
    timeline.evaluate(t, pose);
    INFO("t = " << t);
    REQUIRE(bend_angle(pose) == Approx(angle).margin(1e-3));
  }
}

TEST_CASE("the pose at T is the same whether frames are stepped, skipped or revisited", "[timeline]") {
  const Model model = cylinder();
  const TimelineScript s = bound(
      "play bend\n"
      "at 0.4 crossfade twist 0.7 ease-in-out\n"
      "at 0.6 layer bend 0.5\n"
      "at 0.8 crossfade bend 0.3 ease-out-cubic\n"  // during the first fade
      "at 1.3 speed -1.5\n"
      "at 2 loop ping-pong\n"
      "at 2.1 speed 0.7\n"
      "end 3.5\n",
      model);
  Timeline stepped(model, s, nullptr);
  Pose a, b;
  // 0 .. 3.5 s at 30 fps; the layer would end at 3.6, where a clock stepped by
  // 1/30 and one jumping there exactly may disagree on which side it falls.
  const int frames = 106;
  std::vector<RigidFrame> sequence(static_cast<std::size_t>(frames) * 3);
  for (int i = 0; i < frames; ++i) {
    stepped.evaluate(i / 30.0, a);
    std::copy(a.local.begin(), a.local.end(), sequence.begin() + i * 3);
  }
  // Jumping straight to each T, in reverse order, on a fresh timeline each time or not.
  Timeline jumping(model, s, nullptr);
  for (int i = frames - 1; i >= 0; --i) {
    jumping.evaluate(i / 30.0, b);
    REQUIRE(std::memcmp(b.local.data(), sequence.data() + i * 3, 3 * sizeof(RigidFrame)) == 0);
    Timeline fresh(model, s, nullptr);
    fresh.evaluate(i / 30.0, b);
    REQUIRE(std::memcmp(b.local.data(), sequence.data() + i * 3, 3 * sizeof(RigidFrame)) == 0);
  }
  // And a player stepped by hand at 30 fps through the same commands (all on
  // frame boundaries here) lands close to it: only the rounding of a clock
  // accumulated in steps of 1/30 s differs.
  Player player(model);
  Pose c;
  for (int i = 0; i < frames; ++i) {
    if (i > 0) player.advance(1.0 / 30.0);
    for (const TimelineEvent& e : s.events) {
      if (std::lround(e.time * 30.0) != i) continue;
      REQUIRE(std::abs(e.time * 30.0 - i) < 1e-9);
      switch (e.command) {
        case TimelineCommand::play: player.play(e.clip_index); break;
        case TimelineCommand::crossfade: player.crossfade(e.clip_index, e.value, e.easing); break;
        case TimelineCommand::layer: player.add_clip_layer(e.clip_index, float(e.value)); break;
        case TimelineCommand::speed: player.set_speed(e.value); break;
        case TimelineCommand::loop: player.set_loop_mode(e.mode); break;
        default: FAIL("not used in this script"); break;
      }
    }
    player.evaluate(c);
    for (int j = 0; j < 3; ++j) {
      const glm::quat d = glm::conjugate(c.local[j].rotation) * sequence[static_cast<std::size_t>(i * 3 + j)].rotation;
      const double angle = glm::degrees(2.0 * std::atan2(glm::length(glm::vec3(d.x, d.y, d.z)), std::abs(d.w)));
      INFO("frame " << i << " joint " << j);
      REQUIRE(angle < 1e-3);
    }
  }
}

TEST_CASE("rendered frames cover the script's duration, named in time order", "[timeline]") {
  REQUIRE(timeline_frame_count(3.0, 30.0) == 91);  // 0, 1/30, ..., 3
  REQUIRE(timeline_frame_count(0.0, 30.0) == 1);
  REQUIRE(timeline_frame_count(1.0 / 3.0, 30.0) == 11);  // 10/30 despite rounding
  REQUIRE(timeline_frame_count(0.99, 10.0) == 10);
  // Past the cap, in double, never an overflowed cast (1e300 s at 30 fps).
  REQUIRE(timeline_frame_count(1e300, 30.0) == kMaxTimelineFrames + 1);
  REQUIRE(timeline_frame_count(kMaxTimelineFrames - 1, 1.0) == kMaxTimelineFrames);
  REQUIRE(timeline_frame_name(0, 91) == "frame_0000.png");
  REQUIRE(timeline_frame_name(90, 91) == "frame_0090.png");
  REQUIRE(timeline_frame_name(7, 12345) == "frame_00007.png");
  REQUIRE(timeline_frame_name(12344, 12345) == "frame_12344.png");
}

TEST_CASE("evaluating a timeline allocates nothing", "[timeline]") {
  const Model model = cylinder();
  const TimelineScript s = bound(
      "play bend\nat 0.4 crossfade twist 0.7 ease-in-out\nat 0.6 layer bend 0.5\n"
      "at 0.8 crossfade bend 0.3\nat 1.3 speed -1.5\nat 2 loop ping-pong\nat 2.5 seek frame 1\n",
      model);
  Timeline timeline(model, s, nullptr);
  Pose pose;
  timeline.evaluate(0.0, pose);  // sizes the pose
  alloc_test::allocations = 0;
  alloc_test::counting = true;
  for (int i = 0; i < 150; ++i) timeline.evaluate(i / 30.0, pose);
  alloc_test::counting = false;
  REQUIRE(alloc_test::allocations == 0);
}
