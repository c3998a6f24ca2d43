#include "core/rig/rig_surface.hpp"

#include <algorithm>

#include "core/analysis/deformation_measures.hpp"
#include "core/model/skin_weights.hpp"

namespace skinlab {

RigSurface make_rig_surface(const Mesh& mesh, std::span<const int> parents, std::span<const RigidFrame> bind_global) {
  RigSurface s;
  s.joint_count = static_cast<int>(parents.size());
  const std::vector<std::uint32_t> weld = weld_by_position(mesh.positions);
  // Points in the order of their first vertex.
  std::vector<std::uint32_t> point_of_first(mesh.vertex_count(), UINT32_MAX);
  s.point_of.resize(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const std::uint32_t first = weld[v];
    if (point_of_first[first] == UINT32_MAX) {
      point_of_first[first] = static_cast<std::uint32_t>(s.points.size());
      s.points.push_back(glm::dvec3(mesh.positions[v]));
    }
    s.point_of[v] = point_of_first[first];
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> tri = {s.point_of[mesh.indices[t]], s.point_of[mesh.indices[t + 1]],
                                              s.point_of[mesh.indices[t + 2]]};
    if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) s.triangles.push_back(tri);
  }
  s.bones = bone_segments(parents, bind_global);

  // The box of the points, else of the joints.
  const auto box_of = [](const auto& visit) {
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    visit([&](const glm::dvec3& p) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    });
    return std::pair{lo, hi};
  };
  auto [lo, hi] = box_of([&](const auto& add) {
    for (const glm::dvec3& p : s.points) add(p);
  });
  if (s.points.empty() || !(glm::length(hi - lo) > 0.0)) {
    auto joints = box_of([&](const auto& add) {
      for (const BoneSegment& b : s.bones) add(b.from);
    });
    if (!s.bones.empty() && glm::length(joints.second - joints.first) > 0.0) std::tie(lo, hi) = joints;
  }
  const double diagonal = s.points.empty() && s.bones.empty() ? 0.0 : glm::length(hi - lo);
  s.centre = diagonal > 0.0 ? 0.5 * (lo + hi) : (s.points.empty() ? glm::dvec3(0.0) : s.points.front());
  s.scale = diagonal > 0.0 ? 1.0 / diagonal : 1.0;
  for (glm::dvec3& p : s.points) p = (p - s.centre) * s.scale;
  for (BoneSegment& b : s.bones) {
    b.from = (b.from - s.centre) * s.scale;
    b.to = (b.to - s.centre) * s.scale;
  }
  return s;
}

void keep_largest(std::vector<JointWeight>& row) {
  double sum0 = 0.0;
  for (const JointWeight& w : row) sum0 += w.weight > 0.0 ? w.weight : 0.0;
  if (sum0 > 0.0)
    for (JointWeight& w : row) {
      const double x = w.weight / sum0;
      if (x < kWeightFadeEnd)
        w.weight = x <= kWeightFadeStart
                       ? 0.0
                       : kWeightFadeEnd * (x - kWeightFadeStart) / (kWeightFadeEnd - kWeightFadeStart) * sum0;
    }
  std::erase_if(row, [&](const JointWeight& w) { return !(w.weight > 0.0); });
  std::sort(row.begin(), row.end(), [](const JointWeight& a, const JointWeight& b) {
    return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
  });
  if (row.size() > static_cast<std::size_t>(kMaxInfluences)) row.resize(kMaxInfluences);
  double sum = 0.0;
  for (const JointWeight& w : row) sum += w.weight;
  for (JointWeight& w : row) w.weight /= sum;
}

}  // namespace skinlab
