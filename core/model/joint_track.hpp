#pragma once
// Animation channels that keep their own key times (as imported files give
// them): translation and scale interpolated linearly, rotation by
// shortest-path slerp, each between its own two nearest keys.
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

template <class T>
struct Keyframes {
  std::vector<float> times;  // seconds, increasing
  std::vector<T> values;     // one per time
};

struct JointTrack {
  Keyframes<glm::vec3> translation;
  Keyframes<glm::quat> rotation;
  Keyframes<glm::vec3> scale;
};

// Each channel at `seconds` (held constant before its first and after its last key).
// An empty channel gives the identity (zero translation, no rotation, unit scale).
glm::vec3 sample_translation(const Keyframes<glm::vec3>& k, float seconds);
glm::quat sample_rotation(const Keyframes<glm::quat>& k, float seconds);
glm::vec3 sample_scale(const Keyframes<glm::vec3>& k, float seconds);

// Every joint's frame (and, when `scale` is not empty, its scale) at `seconds`.
void sample_tracks(std::span<const JointTrack> tracks, float seconds, std::span<RigidFrame> frames,
                   std::span<glm::vec3> scale);

}  // namespace skinlab
