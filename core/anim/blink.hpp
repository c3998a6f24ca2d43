#pragma once
// The blink of question 27: an additive layer (core/anim/additive.hpp) that turns the
// eyelid joints shut and opens them again over about 200 ms, on top of whatever
// pose is playing. A BlinkRig holds, per joint of the skeleton, the local delta
// at full closure (identity for the joints a blink leaves alone); a weight in
// [0, 1] scales it: 0 open, 1 closed.
#include <span>
#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace skinlab {

struct BlinkRig {
  std::vector<int> joints;         // the eyelid joints a blink moves
  std::vector<RigidFrame> closed;  // one delta per skeleton joint, at full closure
  std::string source;              // where the closure came from, for people
  std::string why_empty;           // when `joints` is empty: why there is no blink

  bool empty() const { return joints.empty(); }
};

// The joints whose names start with "eyelid" (the course's eyelid_upper_R, ...).
std::vector<int> find_eyelid_joints(const Skeleton& skeleton);

// A blink for `model`. With a clip named "blink", its most-closed key (the one
// turning the joints furthest from its first key) against its first key, on the
// joints that clip moves. Otherwise synthesized for `joints` (default: the
// eyelid joints) from the bind-pose geometry: see blink.cpp. An empty rig, with
// `why_empty` saying why, when neither is possible.
BlinkRig make_blink_rig(const Model& model);
BlinkRig make_blink_rig(const Model& model, std::span<const int> joints);

// pose[j] = pose[j] * scale_delta(closed[j], amount) on local frames; amount 0
// leaves the pose bit for bit. Allocates nothing.
void apply_blink(const BlinkRig& rig, float amount, std::span<RigidFrame> local_pose);

// One blink's length, and its closure `seconds` after it started: 0 before, a
// smoothstep up to 1 (shut) at 40% of the way, a smoothstep back down to 0 at the
// end, 0 after (lids close faster than they open).
inline constexpr double kBlinkSeconds = 0.2;
inline constexpr double kBlinkClosedAt = 0.4;  // fraction of kBlinkSeconds
float blink_weight(double seconds);
// The same with the signature of the player's layer curves (core/anim/player.hpp).
float blink_layer_curve(const void* context, double seconds);

}  // namespace skinlab
