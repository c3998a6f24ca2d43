#pragma once
// An animation clip: key poses of joint frames local to their parents, taken at a
// fixed rate, sampled at any real-valued frame (question 23).
#include <span>
#include <string>
#include <vector>

#include "core/model/joint_track.hpp"
#include "core/math/rigid_frame.hpp"

namespace skinlab {

// Two kinds share this type. A keyed clip (the course's formats, the cylinder)
// holds whole poses at a fixed rate in `keys`. A tracked clip (imported files)
// holds one JointTrack per joint with its own key times in seconds; `keys` is
// then empty, frame f means time f / fps, and key_count() counts the frames at
// fps that cover `track_duration`.
struct Clip {
  std::string name;
  float fps = 30.0f;
  int joint_count = 0;
  std::vector<RigidFrame> keys;    // key-major: keys[k * joint_count + j]
  std::vector<JointTrack> tracks;  // tracked clips only: one per joint
  float track_duration = 0.0f;     // tracked clips only: seconds

  bool tracked() const { return !tracks.empty(); }
  int key_count() const {
    if (tracked()) return static_cast<int>(track_duration * fps + 0.5f) + 1;
    return joint_count > 0 ? static_cast<int>(keys.size()) / joint_count : 0;
  }
  std::span<const RigidFrame> key(int k) const {
    return {keys.data() + static_cast<std::size_t>(k) * joint_count, static_cast<std::size_t>(joint_count)};
  }
  std::span<RigidFrame> key(int k) {
    return {keys.data() + static_cast<std::size_t>(k) * joint_count, static_cast<std::size_t>(joint_count)};
  }
  // Seconds from the first key to the last (key(k) is for keyed clips only).
  float duration() const {
    if (tracked()) return track_duration;
    return key_count() > 1 ? static_cast<float>(key_count() - 1) / fps : 0.0f;
  }
};

// What happens past the last key. Clamp: frames live in [0, key_count - 1]. Loop:
// the clip repeats with one period, loop_period(), on every path that plays it (the
// player, --time, measure --over-clip, timeline scripts, and convert's closing key).
enum class ClipEnd { loop, clamp };

// Whether a keyed clip's last key repeats its first (to 1e-6, every joint): a closed
// cycle, as the project's cat's walk is authored. Tracked clips: false.
bool repeats_first_key(const Clip& clip);

// One loop of the clip. A keyed clip eases from its last key back into its first over
// one more key interval: key_count / fps, frames in [0, key_count); but a closed cycle
// wraps at its last key, (key_count - 1) / fps, so the repeated pose shows once and the
// cycle does not stall. A tracked clip: its duration. 0 for a clip of one key.
double loop_period(const Clip& clip);
// The frames at k / fps in one loop, k = 0 .. loop_frame_count - 1 (at least 1).
int loop_frame_count(const Clip& clip);
// `frame` wrapped into one loop: [0, key_count), or [0, key_count - 1) for a closed
// cycle, [0, duration * fps) for a tracked clip. A keyed clip's frame inside
// [0, key_count - 1) needs no wrap: it is returned without repeats_first_key's look
// at the keys (the hot path).
double loop_frame(const Clip& clip, double frame);

// The local pose at `frame`: the integer part picks key k, the fraction
// interpolates towards key k + 1. `out` has clip.joint_count frames.
// A tracked clip is evaluated at time frame / fps, wrapping at its duration
// (loop) or held at its ends (clamp). Allocates nothing.
void sample(const Clip& clip, double frame, ClipEnd end, std::span<RigidFrame> out);

// The joints' local scales at `frame`: all 1 for keyed clips.
void sample_scales(const Clip& clip, double frame, ClipEnd end, std::span<glm::vec3> out);

// The time in seconds at which a tracked clip is evaluated for `frame`.
float track_time(const Clip& clip, double frame, ClipEnd end);

// The key index and the fraction towards the next key that sample() uses.
struct KeyPosition {
  int key;
  int next;
  float alpha;
};
KeyPosition locate(int key_count, double frame, ClipEnd end);

}  // namespace skinlab
