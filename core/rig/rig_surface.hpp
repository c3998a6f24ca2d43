#pragma once
// What the automatic weights work on: the mesh welded by position (vertices that
// share a position are one point, so a seam's two sides get one row of weights) and
// moved and scaled so that its box is centred on the origin with a diagonal of 1
// (every threshold is then a fraction of the model's size, and the weights do not
// depend on its scale), with the bones moved the same way.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/mesh.hpp"
#include "core/rig/bone_segments.hpp"

namespace skinlab {

struct RigSurface {
  std::vector<glm::dvec3> points;                       // one per distinct position, normalized
  std::vector<std::array<std::uint32_t, 3>> triangles;  // into points; those with a repeated point dropped
  std::vector<std::uint32_t> point_of;                  // per mesh vertex, its point
  std::vector<BoneSegment> bones;                       // normalized like the points
  int joint_count = 0;
  glm::dvec3 centre{0.0};  // normalized = (position - centre) * scale
  double scale = 1.0;
};

// `bind_global` one frame per joint of `parents`. The size is the mesh's box
// diagonal (the joints' when the mesh has no extent, 1 when neither has).
RigSurface make_rig_surface(const Mesh& mesh, std::span<const int> parents, std::span<const RigidFrame> bind_global);

// One point's (weight, joint) pairs made a row: negatives dropped; a weight w below
// kWeightFadeEnd of the row's sum faded to 0 at kWeightFadeStart, continuously
// (Blender's bone heat limits, which keep a far bone's tail of heat from pulling the
// surface); the kMaxInfluences largest kept (ties: the lower joint); scaled to sum 1.
inline constexpr double kWeightFadeStart = 0.025, kWeightFadeEnd = 0.05;
struct JointWeight {
  double weight;
  int joint;
};
void keep_largest(std::vector<JointWeight>& row);

}  // namespace skinlab
