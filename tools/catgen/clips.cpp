// The clips: walk (a loop in place), sit (settling into a sitting idle) and blink
// (the eyelids only). Joint frames local to their parents; all bind frames are
// axis-aligned, so a local rotation turns about world axes at bind.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "tools/catgen/asset.hpp"

namespace catgen {

namespace {

constexpr double kPi = std::numbers::pi;

glm::dquat turn(dvec3 axis, double degrees) { return glm::angleAxis(degrees * kPi / 180.0, glm::normalize(axis)); }
const dvec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// A pose under construction: every joint at its bind offset, unrotated.
struct PoseBuilder {
  const Design& d;
  std::vector<LocalFrame> local;
  explicit PoseBuilder(const Design& design) : d(design), local(design.joints.size()) {
    for (std::size_t j = 0; j < d.joints.size(); ++j) {
      const Joint& joint = d.joints[j];
      local[j].translation = joint.parent < 0
                                 ? joint.position
                                 : joint.position - d.joints[static_cast<std::size_t>(joint.parent)].position;
    }
  }
  LocalFrame& operator[](const std::string& name) { return local[static_cast<std::size_t>(d.find(name))]; }
  void rotate(const std::string& name, const glm::dquat& q) {
    LocalFrame& f = (*this)[name];
    f.rotation = q * f.rotation;
  }
};

ClipKeys walk(const Design& d) {
  // One stride in 32 frames; key 32 repeats key 0 so that the loop closes.
  const int period = 32;
  ClipKeys clip{"walk", {}};
  for (int k = 0; k <= period; ++k) {
    const double phase = double(k % period) / period;
    const double a = 2.0 * kPi * phase;
    PoseBuilder pose(d);
    // Lateral-sequence walk: left hind, left fore, right hind, right fore.
    const struct {
      const char* suffix;
      double hind_offset, front_offset;
    } sides[] = {{"_L", 0.0, 0.25}, {"_R", 0.5, 0.75}};
    for (const auto& side : sides) {
      const std::string s = side.suffix;
      {
        const double c = 2.0 * kPi * (phase + side.hind_offset);
        const double lift = std::max(0.0, -std::sin(c));  // the paw swings forwards in the air
        pose.rotate("hind_hip" + s, turn(kX, -17.0 * std::cos(c)));
        pose.rotate("hind_knee" + s, turn(kX, 4.0 + 22.0 * lift));
        pose.rotate("hind_ankle" + s, turn(kX, -3.0 - 24.0 * lift));
        pose.rotate("hind_paw" + s, turn(kX, 10.0 * lift));
      }
      {
        const double c = 2.0 * kPi * (phase + side.front_offset);
        // The fore paw lifts late in its swing, as it reaches forwards.
        const double swing = std::fmod(c / (2.0 * kPi), 1.0) * 2.0 - 1.0;  // 0..1 through the swing
        const double lift = swing > 0.0 ? std::sin(kPi * std::pow(swing, 1.4)) : 0.0;
        pose.rotate("front_shoulder" + s, turn(kX, -16.0 * std::cos(c) - 12.0 * lift));
        pose.rotate("front_elbow" + s, turn(kX, 50.0 * lift));
        pose.rotate("front_wrist" + s, turn(kX, 45.0 * lift));
        pose.rotate("front_paw" + s, turn(kX, 15.0 * lift));
      }
    }
    // The trunk rises twice per stride and rolls with the legs; the head steadies.
    pose["spine_root"].translation.y += -0.25 * std::cos(2.0 * a);
    pose.rotate("spine_root", turn(kZ, 1.5 * std::sin(a)));
    pose.rotate("spine_mid", turn(kY, 2.0 * std::sin(a)));
    pose.rotate("chest", turn(kZ, -1.5 * std::sin(a)));
    pose.rotate("neck", turn(kY, -1.5 * std::sin(a)));
    pose.rotate("head", turn(kX, 2.0 * std::cos(2.0 * a)));
    // The tail sways with a wave running down it.
    for (int i = 1; i <= 6; ++i) {
      const std::string name = "tail_" + std::to_string(i);
      pose.rotate(name, turn(kY, 6.0 * std::sin(a - 0.6 * i)) * turn(kX, (i == 1 ? 4.0 : 1.5) * std::sin(2.0 * a)));
    }
    pose.rotate("ear_L", turn(kZ, 2.0 * std::sin(a)));
    pose.rotate("ear_R", turn(kZ, 2.0 * std::sin(a)));
    clip.keys.push_back(pose.local);
  }
  return clip;
}

ClipKeys sit(const Design& d) {
  // Two seconds settling down, then a second of idle: breathing, a flick of the tail.
  const int settle = 60, idle = 30;
  ClipKeys clip{"sit", {}};
  const dvec3 root_bind = d.joints[static_cast<std::size_t>(d.find("spine_root"))].position;
  const dvec3 shoulder = d.joints[static_cast<std::size_t>(d.find("front_shoulder_L"))].position;
  for (int k = 0; k <= settle + idle; ++k) {
    const double s = smoothstep01(double(k) / settle);
    const double t = k > settle ? double(k - settle) / idle : 0.0;
    PoseBuilder pose(d);
    // The trunk tips back about the shoulders: the haunches go down.
    const double pitch = -30.0 * s;
    const glm::dquat tilt = turn(kX, pitch);
    const dvec3 pivot{0.0, shoulder.y, shoulder.z};
    pose["spine_root"].rotation = tilt;
    pose["spine_root"].translation = pivot + tilt * (root_bind - pivot) + dvec3(0.0, 0.6 * s, 0.0);
    pose.rotate("pelvis", turn(kX, -6.0 * s));
    // Hind legs fold: thigh forwards, shin back down to the hock on the ground, foot
    // flat (angles from the bones' directions at bind and where they should point).
    for (const char* side : {"_L", "_R"}) {
      const std::string x = side;
      pose.rotate("hind_hip" + x, turn(kX, -32.0 * s));
      pose.rotate("hind_knee" + x, turn(kX, 76.0 * s));
      pose.rotate("hind_ankle" + x, turn(kX, -60.0 * s));
      pose.rotate("hind_paw" + x, turn(kX, 60.0 * s));
      // Front legs stay upright under the raised chest.
      pose.rotate("front_shoulder" + x, turn(kX, 24.0 * s));
      pose.rotate("front_elbow" + x, turn(kX, -1.0 * s));
    }
    // Chest and head come back level.
    pose.rotate("spine_mid", turn(kX, 3.0 * s + 0.6 * std::sin(2.0 * kPi * t)));
    pose.rotate("chest", turn(kX, 4.0 * s));
    pose.rotate("neck", turn(kX, 12.0 * s));
    pose.rotate("head", turn(kX, 9.0 * s));
    // The tail lies down behind, straightens and curls round to the cat's left; its
    // tip flicks in the idle.
    const double flick = k > settle ? std::sin(2.0 * kPi * t) : 0.0;
    pose.rotate("tail_1", turn(kX, 16.0 * s) * turn(kY, -10.0 * s));
    pose.rotate("tail_2", turn(kY, -26.0 * s) * turn(kX, -8.0 * s));
    pose.rotate("tail_3", turn(kY, -32.0 * s) * turn(kX, -14.0 * s));
    pose.rotate("tail_4", turn(kY, -36.0 * s) * turn(kX, -18.0 * s));
    pose.rotate("tail_5", turn(kY, -36.0 * s + 10.0 * flick) * turn(kX, -18.0 * s));
    pose.rotate("tail_6", turn(kY, -30.0 * s + 16.0 * flick) * turn(kX, -22.0 * s));
    pose.rotate("ear_L", turn(kZ, 6.0 * flick));
    clip.keys.push_back(pose.local);
  }
  return clip;
}

ClipKeys blink(const Design& d) {
  // 200 ms at 30 fps: open, closing, shut at key 3, opening, open.
  const double closure[] = {0.0, 0.55, 0.92, 1.0, 0.92, 0.55, 0.0};
  ClipKeys clip{"blink", {}};
  for (double c : closure) {
    PoseBuilder pose(d);
    for (const Eye& eye : d.eyes) {
      const dvec3 right = eye.frame()[0];
      pose.local[static_cast<std::size_t>(eye.upper_lid_joint)].rotation = turn(right, c * kUpperLid.closed_rotation);
      pose.local[static_cast<std::size_t>(eye.lower_lid_joint)].rotation = turn(right, c * kLowerLid.closed_rotation);
    }
    clip.keys.push_back(pose.local);
  }
  return clip;
}

}  // namespace

std::vector<ClipKeys> make_clips(const Design& design) { return {walk(design), sit(design), blink(design)}; }

}  // namespace catgen
