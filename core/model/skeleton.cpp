#include "core/model/skeleton.hpp"

#include <cassert>

namespace skinlab {

int Skeleton::find(const std::string& name) const {
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return static_cast<int>(j);
  return -1;
}

std::optional<std::string> validate_parents(std::span<const int> parents) {
  for (std::size_t j = 0; j < parents.size(); ++j) {
    const int p = parents[j];
    if (p < -1 || p >= static_cast<int>(j))
      return "joint " + std::to_string(j) + " has parent " + std::to_string(p) +
             ", which is neither -1 nor an earlier joint";
  }
  return std::nullopt;
}

std::optional<std::string> validate(const Skeleton& skeleton) {
  if (skeleton.names.size() != skeleton.parents.size())
    return std::to_string(skeleton.names.size()) + " joint names for " + std::to_string(skeleton.parents.size()) +
           " joints";
  return validate_parents(skeleton.parents);
}

void local_to_global(std::span<const int> parents, std::span<const RigidFrame> local, std::span<RigidFrame> global) {
  assert(parents.size() == local.size() && local.size() == global.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    const int p = parents[j];
    global[j] = p < 0 ? local[j] : global[static_cast<std::size_t>(p)] * local[j];
  }
}

std::vector<RigidFrame> local_to_global(std::span<const int> parents, std::span<const RigidFrame> local) {
  std::vector<RigidFrame> global(local.size());
  local_to_global(parents, local, global);
  return global;
}

void global_to_local(std::span<const int> parents, std::span<const RigidFrame> global, std::span<RigidFrame> local) {
  assert(parents.size() == global.size() && global.size() == local.size());
  for (std::size_t j = 0; j < global.size(); ++j) {
    const int p = parents[j];
    local[j] = p < 0 ? global[j] : inverse(global[static_cast<std::size_t>(p)]) * global[j];
  }
}

void inverse(std::span<const RigidFrame> in, std::span<RigidFrame> out) {
  assert(in.size() == out.size());
  for (std::size_t j = 0; j < in.size(); ++j) out[j] = inverse(in[j]);
}

std::vector<RigidFrame> inverse(std::span<const RigidFrame> in) {
  std::vector<RigidFrame> out(in.size());
  inverse(in, out);
  return out;
}

void multiply(std::span<const RigidFrame> a, std::span<const RigidFrame> b, std::span<RigidFrame> out) {
  assert(a.size() == b.size() && a.size() == out.size());
  for (std::size_t j = 0; j < a.size(); ++j) out[j] = a[j] * b[j];
}

std::vector<RigidFrame> multiply(std::span<const RigidFrame> a, std::span<const RigidFrame> b) {
  std::vector<RigidFrame> out(a.size());
  multiply(a, b, out);
  return out;
}

std::vector<Bone> extract_bones(std::span<const int> parents, std::span<const RigidFrame> global) {
  std::vector<Bone> bones;
  for (std::size_t j = 0; j < parents.size(); ++j) {
    const int p = parents[j];
    if (p < 0) continue;
    bones.push_back({static_cast<int>(j), global[static_cast<std::size_t>(p)].translation, global[j].translation});
  }
  return bones;
}

}  // namespace skinlab
