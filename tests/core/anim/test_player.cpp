// The clip player: loop modes, speed, seeking, crossfades without jumps,
// additive layers that leave the base pose bit for bit once they end, and no
// allocation per frame.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#include "core/model/clip.hpp"
#include "core/model/cylinder.hpp"
#include "core/math/easing.hpp"
#include "core/anim/player.hpp"
#include "tests/alloc/counting_new.hpp"  // operator new counted (every form)

using namespace skinlab;

namespace {

// Angle in degrees of the rotation taking a to b, via atan2 (precise for small angles).
double angle_between(const glm::quat& a, const glm::quat& b) {
  const glm::quat d = glm::conjugate(a) * b;
  const double v = std::sqrt(double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z);
  return glm::degrees(2.0 * std::atan2(v, std::abs(double(d.w))));
}

// Joint 1's bend angle about +x, signed.
double bend_angle(const Pose& pose) {
  const glm::quat q = pose.local[1].rotation;
  return glm::degrees(2.0 * std::atan2(double(q.x), double(q.w)));
}

Model cylinder() { return make_cylinder(CylinderParams{}); }

constexpr int kBend = 0;
constexpr int kTwist = 1;

}  // namespace

TEST_CASE("clip time maps to a frame by loop mode", "[player]") {
  const Clip bend = cylinder_bend_clip(50);  // 4 keys at 1 key per second
  REQUIRE(clip_period(bend, LoopMode::loop) == 4.0);
  REQUIRE(clip_period(bend, LoopMode::ping_pong) == 6.0);
  REQUIRE(clip_period(bend, LoopMode::clamp) == 3.0);
  // loop: [0, 4), the interval from key 3 back to key 0 included.
  REQUIRE(clip_frame(bend, 4.5, LoopMode::loop) == 0.5);
  REQUIRE(clip_frame(bend, -0.5, LoopMode::loop) == 3.5);
  // ping-pong: 0 -> 3 -> 0 over six seconds.
  REQUIRE(clip_frame(bend, 2.0, LoopMode::ping_pong) == 2.0);
  REQUIRE(clip_frame(bend, 4.0, LoopMode::ping_pong) == 2.0);
  REQUIRE(clip_frame(bend, 5.5, LoopMode::ping_pong) == 0.5);
  REQUIRE(clip_frame(bend, 6.25, LoopMode::ping_pong) == 0.25);
  REQUIRE(clip_frame(bend, -1.0, LoopMode::ping_pong) == 1.0);
  // clamp: held at the ends.
  REQUIRE(clip_frame(bend, 5.0, LoopMode::clamp) == 3.0);
  REQUIRE(clip_frame(bend, -1.0, LoopMode::clamp) == 0.0);
}

TEST_CASE("a clip whose last key repeats its first loops without a stall", "[player]") {
  // Bend with its last key set back to 0 degrees: 0, 30, 60, 0.
  Clip cycle = cylinder_bend_clip(50);
  cycle.key(3)[1].rotation = cycle.key(0)[1].rotation;
  REQUIRE(repeats_first_key(cycle));
  REQUIRE(!repeats_first_key(cylinder_bend_clip(50)));
  REQUIRE(clip_period(cycle, LoopMode::loop) == 3.0);  // not 4: key 3 = key 0 shows once
  REQUIRE(clip_frame(cycle, 3.5, LoopMode::loop) == 0.5);
  REQUIRE(clip_frame(cycle, 2.5, LoopMode::loop) == 2.5);  // 60 -> 0 over the last interval
  REQUIRE(clip_period(cycle, LoopMode::ping_pong) == 6.0);
  REQUIRE(clip_period(cycle, LoopMode::clamp) == 3.0);
}

TEST_CASE("easing curves run from 0 to 1 within their stated slopes", "[player][easing]") {
  for (const char* name :
       {"linear", "ease-in", "ease-out", "ease-in-out", "ease-in-cubic", "ease-out-cubic", "ease-in-out-cubic"}) {
    const auto e = parse_easing(name);
    REQUIRE(e);
    REQUIRE(std::string(to_string(*e)) == name);
    REQUIRE(ease(*e, 0.0f) == 0.0f);
    REQUIRE(ease(*e, 1.0f) == 1.0f);
    REQUIRE(ease(*e, -3.0f) == 0.0f);
    REQUIRE(ease(*e, 7.0f) == 1.0f);
    // Monotone, and the finite differences stay under the hand-derived max slope,
    // which they come close to (the slope is not a loose bound).
    const int n = 2000;
    double steepest = 0.0;
    for (int i = 0; i < n; ++i) {
      const float a = ease(*e, float(i) / n), b = ease(*e, float(i + 1) / n);
      REQUIRE(b >= a);
      steepest = std::max(steepest, double(b - a) * n);
    }
    CHECK(steepest <= max_slope(*e) * 1.0001);
    CHECK(steepest >= max_slope(*e) * 0.99);
  }
  REQUIRE(ease(Easing::ease_in_out, 0.5f) == 0.5f);
  REQUIRE(ease(Easing::ease_in, 0.5f) == 0.25f);
  REQUIRE(ease(Easing::ease_out, 0.5f) == 0.75f);
  REQUIRE(!parse_easing("bouncy"));
}

TEST_CASE("play, pause, seek", "[player]") {
  const Model model = cylinder();
  Player player(model);
  Pose pose;
  REQUIRE(player.clip() == kBend);  // the first clip, looping, speed 1
  player.advance(1.25);
  player.evaluate(pose);
  REQUIRE(bend_angle(pose) == Approx(37.5).margin(1e-4));
  player.set_playing(false);
  player.advance(1.0);
  player.evaluate(pose);
  REQUIRE(bend_angle(pose) == Approx(37.5).margin(1e-4));
  player.seek_frame(2.0);
  player.evaluate(pose);
  REQUIRE(bend_angle(pose) == Approx(60.0).margin(1e-4));
  player.seek(0.5);
  player.evaluate(pose);
  REQUIRE(bend_angle(pose) == Approx(15.0).margin(1e-4));
  player.play(-1);  // the bind pose
  player.evaluate(pose);
  REQUIRE(bend_angle(pose) == Approx(0.0).margin(1e-6));
  REQUIRE(pose.local[1].translation.z == Approx(25.0f));
}

TEST_CASE("ping-pong is symmetric about its turning points", "[player]") {
  const Model model = cylinder();
  Pose a, b;
  // Period 6 s; the pose at t equals the pose at 6 - t, and at 3 + s equals 3 - s.
  for (int k = 0; k <= 48; ++k) {
    const double t = k / 8.0;
    Player p(model), q(model);
    p.set_loop_mode(LoopMode::ping_pong);
    q.set_loop_mode(LoopMode::ping_pong);
    p.advance_to(t);
    q.advance_to(6.0 - t);
    p.evaluate(a);
    q.evaluate(b);
    for (int j = 0; j < 3; ++j) REQUIRE(angle_between(a.local[j].rotation, b.local[j].rotation) < 1e-4);
    // Hand-derived: the frame is t for t <= 3 and 6 - t after, 30 degrees per key.
    const double frame = t <= 3.0 ? t : 6.0 - t;
    REQUIRE(bend_angle(a) == Approx(30.0 * frame).margin(1e-3));
  }
}

TEST_CASE("speed 2 reaches a frame in half the time", "[player]") {
  const Model model = cylinder();
  Pose fast, slow;
  for (const LoopMode mode : {LoopMode::loop, LoopMode::ping_pong, LoopMode::clamp}) {
    for (int k = 1; k <= 20; ++k) {
      const double t = k * 0.15;
      Player p(model), q(model);
      p.set_loop_mode(mode);
      q.set_loop_mode(mode);
      p.set_speed(2.0);
      p.advance_to(t / 2.0);
      q.advance_to(t);
      p.evaluate(fast);
      q.evaluate(slow);
      REQUIRE(p.frame() == Approx(q.frame()).margin(1e-9));
      REQUIRE(bend_angle(fast) == Approx(bend_angle(slow)).margin(1e-4));
    }
  }
  // By hand: 0.75 s at speed 2 is frame 1.5, 45 degrees.
  Player p(model);
  p.set_speed(2.0);
  p.advance(0.75);
  p.evaluate(fast);
  REQUIRE(bend_angle(fast) == Approx(45.0).margin(1e-4));
}

TEST_CASE("negative speed plays backwards", "[player]") {
  const Model model = cylinder();
  Pose pose;
  {
    // Loop: from time 0 backwards into the interval from key 3 (90) to key 0.
    Player p(model);
    p.set_speed(-1.0);
    p.advance(0.5);
    REQUIRE(p.frame() == Approx(3.5));
    p.evaluate(pose);
    REQUIRE(bend_angle(pose) == Approx(45.0).margin(1e-4));
    p.advance(1.0);  // frame 2.5
    p.evaluate(pose);
    REQUIRE(bend_angle(pose) == Approx(75.0).margin(1e-4));
  }
  {
    // Clamp: past the end the time is held, so reversing moves back at once.
    Player p(model);
    p.set_loop_mode(LoopMode::clamp);
    p.advance(10.0);
    REQUIRE(p.frame() == 3.0);
    p.set_speed(-1.0);
    p.advance(0.5);
    p.evaluate(pose);
    REQUIRE(bend_angle(pose) == Approx(75.0).margin(1e-4));
    p.advance(5.0);
    REQUIRE(p.frame() == 0.0);
  }
  // Every frame at speed -1 from time 3 is the frame at speed 1 mirrored.
  for (int k = 0; k <= 30; ++k) {
    Player back(model), fwd(model);
    back.set_loop_mode(LoopMode::clamp);
    back.seek(3.0);
    back.set_speed(-1.0);
    back.advance_to(k * 0.1);
    fwd.set_loop_mode(LoopMode::clamp);
    fwd.advance_to(3.0 - k * 0.1);
    REQUIRE(back.frame() == Approx(fwd.frame()).margin(1e-9));
  }
}

namespace {

// The fastest a clip turns joint j, in degrees per second of clip time: the
// largest angle between consecutive keys (and, looping, from the last key back
// to the first) times the key rate. Sampling slerps between keys at constant
// angular speed, so no sample moves faster.
double max_joint_speed(const Clip& clip, int j, bool looping) {
  double fastest = 0.0;
  const int n = clip.key_count();
  for (int k = 0; k + 1 < n + (looping ? 1 : 0); ++k)
    fastest = std::max(fastest, angle_between(clip.key(k)[j].rotation, clip.key((k + 1) % n)[j].rotation));
  return fastest * clip.fps;
}

}  // namespace

TEST_CASE("a crossfade moves the pose no more per frame than the clips and the fade allow", "[player][crossfade]") {
  // Bend plays from 0; at t0 = 1 a fade to twist over 1 s (ease-in-out) starts;
  // frames at 30 fps from 0 to 3 s. For the blend R = slerp(a, b, w) of rotations
  // a (outgoing), b (incoming) and weight w, to first order (shortest path, so
  // a and b are at most 180 degrees apart, where slerp's endpoint factors
  // sin((1-w)theta)/sin(theta) and sin(w theta)/sin(theta) stay <= 1):
  //   |dR| <= |da| + |db| + |dw| * angle(a, b).
  // Over one frame of dt: |da| <= vA dt, |db| <= vB dt with vA, vB the clips' own
  // fastest joint speeds; |dw| <= max_slope * dt / fade; and angle(a, b) over
  // the frame is at most its value at the frame's start plus vA dt + vB dt.
  const Model model = cylinder();
  const Clip& bend = model.clips[kBend];
  const Clip& twist = model.clips[kTwist];
  const double dt = 1.0 / 30.0, t0 = 1.0, fade = 1.0;
  const Easing easing = Easing::ease_in_out;
  Player player(model);
  player.set_loop_mode(LoopMode::clamp);
  Pose previous, pose;
  std::vector<RigidFrame> a(3), b(3);
  player.evaluate(previous);
  double largest_bound_use = 0.0;  // over the fade's frames
  double largest_fade_bound = 0.0;
  double largest_cut = 0.0;
  for (int i = 1; i <= 90; ++i) {
    const double t = i * dt;
    if (i - 1 == 30) {
      REQUIRE(player.clock() == Approx(t0));
      Pose before;
      player.evaluate(before);
      player.crossfade(kTwist, fade, easing);
      Pose after;
      player.evaluate(after);
      // Starting a fade changes nothing at that instant.
      for (int j = 0; j < 3; ++j) REQUIRE(angle_between(before.local[j].rotation, after.local[j].rotation) < 1e-5);
    }
    player.advance_to(t);
    player.evaluate(pose);
    const double start = t - dt;  // the frame's start, on the clock
    const bool fading = start > t0 - 1e-9 && start < t0 + fade - 1e-9;
    // The clips at the frame's start, sampled independently of the player.
    sample(bend, std::clamp(start, 0.0, 3.0) * bend.fps, ClipEnd::clamp, a);
    sample(twist, std::clamp(start - t0, 0.0, 3.0) * twist.fps, ClipEnd::clamp, b);
    for (int j = 0; j < 3; ++j) {
      const double va = max_joint_speed(bend, j, false), vb = max_joint_speed(twist, j, false);
      double bound = start < t0 ? va * dt : vb * dt;
      if (fading) {
        const double arcs = (va + vb) * dt;
        const double dw = max_slope(easing) * dt / fade;
        bound = arcs + dw * (angle_between(a[j].rotation, b[j].rotation) + arcs);
      }
      const double moved = angle_between(previous.local[j].rotation, pose.local[j].rotation);
      INFO("frame " << i << " joint " << j << " moved " << moved << " bound " << bound);
      REQUIRE(moved <= bound + 1e-3);
      if (fading && bound > 0) largest_bound_use = std::max(largest_bound_use, moved / bound);
      if (fading) largest_fade_bound = std::max(largest_fade_bound, bound);
      if (fading) largest_cut = std::max(largest_cut, angle_between(a[j].rotation, b[j].rotation));
    }
    std::swap(previous, pose);
  }
  REQUIRE(!player.in_transition());
  // The bound is no formality: a cut at t0 would move joint 1 by 30 degrees
  // (bend at 30, twist at 0) in one frame, far beyond any frame's bound.
  REQUIRE(largest_cut >= 30.0 - 1e-3);
  REQUIRE(largest_fade_bound < 10.0);
  // And it is reasonably tight: some frame of the fade uses most of it.
  INFO("largest share of the bound used " << largest_bound_use);
  REQUIRE(largest_bound_use > 0.5);
}

TEST_CASE("a fade started during a fade starts from the pose showing", "[player][crossfade]") {
  const Model model = cylinder();
  Player player(model);
  Pose before, after;
  player.advance(0.5);
  player.crossfade(kTwist, 1.0, Easing::linear);
  player.advance(0.4);
  REQUIRE(player.in_transition());
  REQUIRE(player.transition_weight() == Approx(0.4f));
  player.evaluate(before);
  player.crossfade(kBend, 0.5, Easing::ease_out);
  player.evaluate(after);
  for (int j = 0; j < 3; ++j) REQUIRE(angle_between(before.local[j].rotation, after.local[j].rotation) < 1e-5);
  player.advance(0.5);
  REQUIRE(!player.in_transition());
  player.evaluate(after);
  REQUIRE(bend_angle(after) == Approx(15.0).margin(1e-4));  // bend at 0.5 s
}

TEST_CASE("a loop mode set during a fade is the incoming clip's, the outgoing keeps its own", "[player][crossfade]") {
  const Model model = cylinder();
  Player player(model);
  player.advance(3.5);  // bend looping, frame 3.5
  player.crossfade(kTwist, 2.0, Easing::linear);
  player.set_loop_mode(LoopMode::clamp);
  REQUIRE(player.loop_mode() == LoopMode::clamp);
  player.advance(1.0);  // bend at 4.5 s, looping: frame 0.5 (15 degrees), not held at 3
  Pose pose;
  player.evaluate(pose);
  // Halfway: slerp(Rx(15), Rz(60), 0.5), computed independently with glm::slerp.
  const glm::quat want = glm::slerp(axis_angle({1, 0, 0}, 15.0f), axis_angle({0, 0, 1}, 60.0f), 0.5f);
  REQUIRE(angle_between(pose.local[1].rotation, want) < 1e-3);
  player.advance(4.0);  // twist clamped at its end: 180 degrees
  player.evaluate(pose);
  REQUIRE(player.frame() == 3.0);
  REQUIRE(angle_between(pose.local[1].rotation, axis_angle({0, 0, 1}, 180.0f)) < 1e-3);
}

TEST_CASE("a crossfade of zero length is a cut, and pausing holds a fade", "[player][crossfade]") {
  const Model model = cylinder();
  Player player(model);
  player.crossfade(kTwist, 0.0, Easing::linear);
  REQUIRE(!player.in_transition());
  REQUIRE(player.clip() == kTwist);
  player.crossfade(kBend, 1.0, Easing::linear);
  player.advance(0.25);
  player.set_playing(false);
  player.advance(5.0);
  REQUIRE(player.transition_weight() == Approx(0.25f));
  player.set_playing(true);
  player.set_speed(-2.0);  // a fade runs at |speed|
  player.advance(0.25);
  REQUIRE(player.transition_weight() == Approx(0.75f));
}

namespace {

float bump(const void* /*context*/, double t) {
  // Up and down over 0.2 s, 0 at both ends.
  return static_cast<float>(std::sin(t / 0.2 * 3.14159265358979));
}

}  // namespace

TEST_CASE("an additive layer applies on top, then leaves the base pose bit for bit", "[player][additive]") {
  const Model model = cylinder();
  Player base(model), layered(model);
  base.play(kTwist);
  layered.play(kTwist);
  std::vector<RigidFrame> delta(3);
  delta[2].rotation = axis_angle({1, 0, 0}, 40.0f);
  Pose pb, pl;
  base.advance(0.3);
  layered.advance(0.3);
  layered.add_delta_layer(delta, 0.2, bump, nullptr);
  REQUIRE(layered.active_layers() == 1);
  base.advance(0.1);
  layered.advance(0.1);  // halfway: weight 1
  base.evaluate(pb);
  layered.evaluate(pl);
  REQUIRE(angle_between(pb.local[2].rotation, pl.local[2].rotation) == Approx(40.0).margin(1e-3));
  // Joints with an identity delta are not touched at all.
  REQUIRE(std::memcmp(&pb.local[1], &pl.local[1], sizeof(RigidFrame)) == 0);
  base.advance(0.05);
  layered.advance(0.05);  // 3/4 of the way: weight sin(3 pi / 4)
  base.evaluate(pb);
  layered.evaluate(pl);
  REQUIRE(angle_between(pb.local[2].rotation, pl.local[2].rotation) ==
          Approx(40.0 * std::sin(0.75 * 3.14159265358979)).margin(1e-3));
  base.advance(0.1);
  layered.advance(0.1);  // ended
  base.evaluate(pb);
  layered.evaluate(pl);
  REQUIRE(layered.active_layers() == 0);
  REQUIRE(std::memcmp(pb.local.data(), pl.local.data(), 3 * sizeof(RigidFrame)) == 0);
  REQUIRE(std::memcmp(pb.global.data(), pl.global.data(), 3 * sizeof(RigidFrame)) == 0);
  REQUIRE(std::memcmp(pb.skinning.data(), pl.skinning.data(), 3 * sizeof(glm::mat4)) == 0);
}

TEST_CASE("a clip layer adds its change from its first key, once", "[player][additive]") {
  // Twist as a layer on bend: joint 1 = bend rotation then the twist about z.
  const Model model = cylinder();
  Player base(model), layered(model);
  base.set_loop_mode(LoopMode::clamp);
  layered.set_loop_mode(LoopMode::clamp);
  layered.add_clip_layer(kTwist, 1.0f);
  Pose pb, pl;
  base.advance(1.5);
  layered.advance(1.5);
  base.evaluate(pb);
  layered.evaluate(pl);
  const glm::quat expected = axis_angle({1, 0, 0}, 45.0f) * axis_angle({0, 0, 1}, 90.0f);
  REQUIRE(angle_between(pl.local[1].rotation, expected) < 1e-3);
  REQUIRE(angle_between(pb.local[1].rotation, pl.local[1].rotation) == Approx(90.0).margin(1e-3));
  // Half weight: half the twist.
  Player half(model);
  half.set_loop_mode(LoopMode::clamp);
  half.add_clip_layer(kTwist, 0.5f);
  half.advance(1.5);
  half.evaluate(pl);
  REQUIRE(angle_between(pl.local[1].rotation, axis_angle({1, 0, 0}, 45.0f) * axis_angle({0, 0, 1}, 45.0f)) < 1e-3);
  // The twist clip lasts 3 s; after it the base shows bit for bit.
  base.advance(1.5);
  layered.advance(1.5);
  base.evaluate(pb);
  layered.evaluate(pl);
  REQUIRE(layered.active_layers() == 0);
  REQUIRE(std::memcmp(pb.local.data(), pl.local.data(), 3 * sizeof(RigidFrame)) == 0);
  REQUIRE(std::memcmp(pb.skinning.data(), pl.skinning.data(), 3 * sizeof(glm::mat4)) == 0);
}

TEST_CASE("more layers than slots replace the oldest", "[player][additive]") {
  const Model model = cylinder();
  Player player(model);
  std::vector<RigidFrame> delta(3);
  delta[1].rotation = axis_angle({0, 1, 0}, 10.0f);
  for (int i = 0; i < Player::kMaxLayers + 2; ++i) {
    player.add_delta_layer(delta, 10.0, bump, nullptr);
    player.advance(0.01);
  }
  REQUIRE(player.active_layers() == Player::kMaxLayers);
}

TEST_CASE("advancing and evaluating allocate nothing", "[player]") {
  const Model model = cylinder();
  Player player(model);
  Pose pose;
  std::vector<RigidFrame> delta(3);
  delta[2].rotation = axis_angle({1, 0, 0}, 40.0f);
  player.evaluate(pose);  // sizes the pose
  alloc_test::allocations = 0;
  alloc_test::counting = true;
  for (int i = 0; i < 300; ++i) {
    if (i == 30) player.crossfade(kTwist, 1.0, Easing::ease_in_out);
    if (i == 45) player.crossfade(kBend, 0.5, Easing::ease_in);  // a fade during a fade
    if (i == 50) player.add_delta_layer(delta, 0.2, bump, nullptr);
    if (i == 60) player.add_clip_layer(kTwist, 0.5f);
    if (i == 100) player.set_loop_mode(LoopMode::ping_pong);
    if (i == 150) player.set_speed(-1.5);
    player.advance(1.0 / 30.0);
    player.evaluate(pose);
  }
  alloc_test::counting = false;
  REQUIRE(alloc_test::allocations == 0);
}

TEST_CASE("a blink closes the rig's joints and leaves the pose bit for bit after 200 ms", "[player][additive][blink]") {
  // A hand-made rig on the cylinder: joint 2 is the "lid", shut at 50 degrees about x.
  const Model model = cylinder();
  BlinkRig rig;
  rig.joints = {2};
  rig.closed.assign(3, RigidFrame{});
  rig.closed[2].rotation = axis_angle({1, 0, 0}, 50.0f);
  Player base(model), blinking(model);
  REQUIRE(!blinking.blink(BlinkRig{}));  // an empty rig starts nothing
  REQUIRE(blinking.active_layers() == 0);
  base.advance(0.5);
  blinking.advance(0.5);
  REQUIRE(blinking.blink(rig));
  Pose pb, pl;
  // blink.hpp: shut (weight 1) at 40% of kBlinkSeconds.
  base.advance(kBlinkClosedAt * kBlinkSeconds);
  blinking.advance(kBlinkClosedAt * kBlinkSeconds);
  base.evaluate(pb);
  blinking.evaluate(pl);
  REQUIRE(angle_between(pb.local[2].rotation, pl.local[2].rotation) == Approx(50.0).margin(1e-3));
  REQUIRE(std::memcmp(&pb.local[1], &pl.local[1], sizeof(RigidFrame)) == 0);
  // Paused, the blink still runs on the wall clock.
  base.set_playing(false);
  blinking.set_playing(false);
  base.advance(kBlinkSeconds);
  blinking.advance(kBlinkSeconds);
  base.evaluate(pb);
  blinking.evaluate(pl);
  REQUIRE(blinking.active_layers() == 0);
  REQUIRE(std::memcmp(pb.local.data(), pl.local.data(), 3 * sizeof(RigidFrame)) == 0);
  REQUIRE(std::memcmp(pb.skinning.data(), pl.skinning.data(), 3 * sizeof(glm::mat4)) == 0);
}
