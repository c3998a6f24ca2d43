#include "core/anim/additive.hpp"

#include <cassert>

#include "core/math/interpolation.hpp"

namespace skinlab {

RigidFrame additive_delta(const RigidFrame& reference, const RigidFrame& key) {
  RigidFrame d = inverse(reference) * key;
  d.rotation = glm::normalize(d.rotation);
  return d;
}

RigidFrame scale_delta(const RigidFrame& delta, float weight) {
  return {slerp_shortest(glm::quat(1.0f, 0.0f, 0.0f, 0.0f), delta.rotation, weight), delta.translation * weight};
}

void apply_additive(std::span<const RigidFrame> delta, float weight, std::span<RigidFrame> pose) {
  assert(delta.size() == pose.size());
  if (weight == 0.0f) return;
  for (std::size_t j = 0; j < pose.size(); ++j) pose[j] = pose[j] * scale_delta(delta[j], weight);
}

}  // namespace skinlab
