#pragma once
// An animation clip: key poses of joint frames local to their parents, taken at a
// fixed rate, sampled at any real-valued frame (question 23).
#include <span>
#include <string>
#include <vector>

#include "core/rigid_frame.hpp"

namespace skinlab {

struct Clip {
  std::string name;
  float fps = 30.0f;
  int joint_count = 0;
  std::vector<RigidFrame> keys;  // key-major: keys[k * joint_count + j]

  int key_count() const { return joint_count > 0 ? static_cast<int>(keys.size()) / joint_count : 0; }
  std::span<const RigidFrame> key(int k) const {
    return {keys.data() + static_cast<std::size_t>(k) * joint_count, static_cast<std::size_t>(joint_count)};
  }
  std::span<RigidFrame> key(int k) {
    return {keys.data() + static_cast<std::size_t>(k) * joint_count, static_cast<std::size_t>(joint_count)};
  }
  // Seconds from the first key to the last.
  float duration() const { return key_count() > 1 ? (key_count() - 1) / fps : 0.0f; }
};

// What happens past the last key. Loop: the key after the last is the first
// again, so frames live in [0, key_count). Clamp: frames live in [0, key_count - 1].
enum class ClipEnd { loop, clamp };

// The local pose at `frame`: the integer part picks key k, the fraction
// interpolates towards key k + 1. `out` has clip.joint_count frames.
// Allocates nothing.
void sample(const Clip& clip, double frame, ClipEnd end, std::span<RigidFrame> out);

// The key index and the fraction towards the next key that sample() uses.
struct KeyPosition {
  int key;
  int next;
  float alpha;
};
KeyPosition locate(int key_count, double frame, ClipEnd end);

}  // namespace skinlab
