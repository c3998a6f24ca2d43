#pragma once
// Additive layers: a pose expressed as a change relative to a reference pose,
// applied on top of whatever base pose is playing (the blink is one).
//   delta_j = reference_j^-1 * key_j          (local to the joint)
//   out_j   = base_j * slerp(identity, delta_j, weight)
#include <span>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

RigidFrame additive_delta(const RigidFrame& reference, const RigidFrame& key);

// delta scaled by weight in [0, 1]: rotation slerped from identity, translation scaled.
RigidFrame scale_delta(const RigidFrame& delta, float weight);

// pose[j] = pose[j] * scale_delta(delta[j], weight) for every joint. A weight of
// exactly 0 leaves the pose untouched (bit for bit).
void apply_additive(std::span<const RigidFrame> delta, float weight, std::span<RigidFrame> pose);

}  // namespace skinlab
