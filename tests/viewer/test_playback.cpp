// The viewer's playback controls over core's Player, on the cylinder's bend clip
// (four keys, one key per second).
#include <catch2/catch.hpp>

#include "app/viewer/playback.hpp"
#include "core/model/cylinder.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("the slider's range is the clip's keys", "[playback]") {
  const Model m = make_cylinder({});
  Player p(m);
  CHECK(key_count(p) == 4);
  CHECK(last_frame(p) == Approx(3.0));
  p.play(-1);  // the bind pose: no keys
  CHECK(key_count(p) == 0);
  CHECK(last_frame(p) == 0.0);
}

TEST_CASE("step_key pauses and goes to the next or previous whole key", "[playback]") {
  const Model m = make_cylinder({});
  Player p(m);
  p.seek_frame(1.4);
  step_key(p, +1);
  CHECK_FALSE(p.playing());
  CHECK(p.frame() == Approx(2.0));
  step_key(p, +1);
  CHECK(p.frame() == Approx(3.0));
  step_key(p, +1);  // loop: after the last key comes key 0
  CHECK(p.frame() == Approx(0.0));
  step_key(p, -1);
  CHECK(p.frame() == Approx(3.0));
  p.seek_frame(1.4);
  step_key(p, -1);
  CHECK(p.frame() == Approx(1.0));
  step_key(p, -1);
  CHECK(p.frame() == Approx(0.0));
  p.advance(10.0);  // paused: stays
  CHECK(p.frame() == Approx(0.0));

  p.set_loop_mode(LoopMode::clamp);
  p.seek_frame(3.0);
  step_key(p, +1);
  CHECK(p.frame() == Approx(3.0));
  p.seek_frame(0.0);
  step_key(p, -1);
  CHECK(p.frame() == Approx(0.0));

  p.set_loop_mode(LoopMode::ping_pong);
  p.seek_frame(3.0);
  step_key(p, +1);  // wraps to the start, as loop does
  CHECK(p.frame() == Approx(0.0));
}

TEST_CASE("a frame a rounding error below a key steps to the next key", "[playback]") {
  const Model m = make_cylinder({});
  Player p(m);
  p.seek_frame(2.0 - 1e-9);
  step_key(p, +1);
  CHECK(p.frame() == Approx(3.0));
}

TEST_CASE("toggle_play pauses and resumes, at the end of a clamped clip it starts over", "[playback]") {
  const Model m = make_cylinder({});
  Player p(m);
  REQUIRE(p.playing());
  toggle_play(p);
  CHECK_FALSE(p.playing());
  toggle_play(p);
  CHECK(p.playing());
  p.set_loop_mode(LoopMode::clamp);
  p.advance(5.0);  // held on the last key
  CHECK(p.frame() == Approx(3.0));
  toggle_play(p);  // pause at the end
  CHECK_FALSE(p.playing());
  CHECK(p.frame() == Approx(3.0));
  toggle_play(p);  // play again: from the start
  CHECK(p.playing());
  CHECK(p.frame() == Approx(0.0));
  p.advance(0.5);
  CHECK(p.frame() == Approx(0.5));
}

TEST_CASE("the timeline reads the clip time shown and a frame within the clip", "[playback]") {
  char text[128];
  // The cylinder's bend: keys 0 to 3 at 1 key per second. Looping, the last key
  // eases back into the first over one more second: 3.4 s is 40 % of that wrap.
  const Model cylinder = make_cylinder({});
  Player p(cylinder);
  p.set_playing(false);
  p.seek(3.4);
  format_timeline(p, text, sizeof text);
  CHECK(std::string(text) == "bend   3.40 s   frame 3 → 0 (wrap 40 %) / 3");
  p.seek(4.25);  // one loop (4 s) on: 0.25 s
  format_timeline(p, text, sizeof text);
  CHECK(std::string(text) == "bend   0.25 s   frame 0.2 / 3");
  // Ping-pong: up to key 3 in 3 s, back down: at 4.6 s of play, frame 3 - 1.6 = 1.4,
  // shown at 1.40 s (not the 4.6 s the player has run).
  p.set_loop_mode(LoopMode::ping_pong);
  p.seek(0.0);
  p.set_playing(true);
  p.advance(4.6);
  format_timeline(p, text, sizeof text);
  CHECK(std::string(text) == "bend   1.40 s   frame 1.4 / 3");

  // A closed cycle (its last key repeats the first, as the project's cat's walk):
  // it wraps at the last key, so the frame stays below N and no wrap shows. Five keys
  // at 2 a second, key 4 = key 0: a loop of 2 s.
  Model cycle = make_cylinder({});
  Clip& c = cycle.clips[0];
  c.fps = 2.0f;
  const std::vector<RigidFrame> first(c.key(0).begin(), c.key(0).end());
  c.keys.insert(c.keys.end(), first.begin(), first.end());
  REQUIRE(c.key_count() == 5);
  REQUIRE(repeats_first_key(c));
  Player q(cycle);
  q.set_playing(false);
  q.seek(1.9);
  format_timeline(q, text, sizeof text);
  CHECK(std::string(text) == "bend   1.90 s   frame 3.8 / 4");
  q.seek(2.1);
  format_timeline(q, text, sizeof text);
  CHECK(std::string(text) == "bend   0.10 s   frame 0.2 / 4");
}
