#pragma once
// Interpolation of frames and poses (questions 21-22): translations linearly,
// rotations by slerp along the shorter arc.
#include <span>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

// Slerp from a to b taking the short way: b is negated when a·b < 0, since q and
// -q are the same rotation. Falls back to normalized lerp when nearly parallel.
glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float t);

RigidFrame interpolate(const RigidFrame& a, const RigidFrame& b, float t);

// out[j] = interpolate(a[j], b[j], t); all three spans the same size.
void interpolate(std::span<const RigidFrame> a, std::span<const RigidFrame> b, float t, std::span<RigidFrame> out);

}  // namespace skinlab
