#pragma once
// The bones that automatic weights bind to, one rule for every method: a joint owns
// a segment from its position to each of its children's (its frame moves them all);
// a joint without children is a point at its position. Positions are the bind
// pose's (B_j applied to the origin).
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

struct BoneSegment {
  int joint = 0;         // the joint whose frame moves it
  glm::dvec3 from{0.0};  // the joint's position
  glm::dvec3 to{0.0};    // a child's position, or `from` for a leaf's point
};

// In joint order, each joint's segments in its children's order.
std::vector<BoneSegment> bone_segments(std::span<const int> parents, std::span<const RigidFrame> bind_global);

// The point of `s` nearest `p`.
glm::dvec3 nearest_on_segment(const BoneSegment& s, const glm::dvec3& p);

}  // namespace skinlab
