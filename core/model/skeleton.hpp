#pragma once
// A skeleton's hierarchy and the per-joint operations of the lab sheet:
// local_to_global (question 10) and back, extract_bones (11), inverse (17), multiply (18).
// Poses are flat arrays of frames, one per joint, in skeleton order.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

struct Skeleton {
  std::vector<int> parents;        // -1 for a root, otherwise an earlier index
  std::vector<std::string> names;  // one per joint

  int joint_count() const { return static_cast<int>(parents.size()); }
  // Index of the joint called `name`, or -1.
  int find(const std::string& name) const;
};

// Why `parents` is not a valid hierarchy (a parent that is not -1 or an earlier
// index), or nothing when it is.
std::optional<std::string> validate_parents(std::span<const int> parents);
// Also checks that the names agree in number with the parents.
std::optional<std::string> validate(const Skeleton& skeleton);

// G_j = G_parent(j) L_j, in one pass since parents come before their children.
void local_to_global(std::span<const int> parents, std::span<const RigidFrame> local, std::span<RigidFrame> global);
std::vector<RigidFrame> local_to_global(std::span<const int> parents, std::span<const RigidFrame> local);

// The other way: L_j = G_parent(j)^-1 G_j (L_j = G_j for a root), as the bind
// pose's local frames are recovered from B_j.
void global_to_local(std::span<const int> parents, std::span<const RigidFrame> global, std::span<RigidFrame> local);

// out[j] = inverse(in[j]).
void inverse(std::span<const RigidFrame> in, std::span<RigidFrame> out);
std::vector<RigidFrame> inverse(std::span<const RigidFrame> in);

// out[j] = a[j] * b[j].
void multiply(std::span<const RigidFrame> a, std::span<const RigidFrame> b, std::span<RigidFrame> out);
std::vector<RigidFrame> multiply(std::span<const RigidFrame> a, std::span<const RigidFrame> b);

// A bone: the segment from a joint's parent to the joint, in global space.
struct Bone {
  int joint;
  glm::vec3 from;
  glm::vec3 to;
};
// One bone per non-root joint.
std::vector<Bone> extract_bones(std::span<const int> parents, std::span<const RigidFrame> global);

}  // namespace skinlab
