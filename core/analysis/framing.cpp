#include "core/analysis/framing.hpp"

#include <algorithm>
#include <utility>

#include "core/anim/pose.hpp"

namespace skinlab {

void grow(Bounds& b, const glm::vec3& p) {
  b.min = glm::min(b.min, p);
  b.max = glm::max(b.max, p);
}

void grow(Bounds& b, const std::vector<glm::vec3>& points) {
  for (const glm::vec3& p : points) grow(b, p);
}

namespace {

class FramingBuilder {
 public:
  explicit FramingBuilder(const Model& model)
      : stride_(std::max<std::size_t>(1, model.mesh.vertex_count() / 1500)) {
    framing_.rest = compute_bounds(model.mesh.positions);
    framing_.motion = framing_.rest;
  }
  void keep_surface(const std::vector<glm::vec3>& points) {
    for (std::size_t v = 0; v < points.size(); v += stride_) framing_.points.push_back(points[v]);
  }
  // The skeleton is drawn too (and is all there is to see of a motion capture):
  // its joints count, at rest and in each sampled pose.
  void keep_joints(const std::vector<RigidFrame>& frames) {
    for (const RigidFrame& f : frames) {
      framing_.points.push_back(f.translation);
      grow(framing_.motion, f.translation);
    }
  }
  void keep_pose(const std::vector<glm::vec3>& positions, const Pose& pose) {
    grow(framing_.motion, positions);
    keep_surface(positions);
    keep_joints(pose.global);
  }
  Framing take() { return std::move(framing_); }

 private:
  std::size_t stride_;
  Framing framing_;
};

}  // namespace

Framing compute_framing(const Model& model) {
  FramingBuilder builder(model);
  builder.keep_surface(model.mesh.positions);
  builder.keep_joints(model.bind_global);
  // A sample of every clip, enough to keep the camera and ground still over all of them.
  std::vector<glm::vec3> positions(model.mesh.vertex_count()), normals(model.mesh.vertex_count());
  Pose pose;
  for (std::size_t clip = 0; clip < model.clips.size(); ++clip) {
    const int keys = model.clips[clip].key_count();
    const int samples = std::min(24, 4 * (keys - 1));
    for (int s = 0; s <= samples && keys > 1; ++s) {
      evaluate_pose(model, static_cast<int>(clip), static_cast<double>(keys - 1) * s / samples, ClipEnd::clamp, pose);
      skin_linear_blend(model, pose, positions, normals);
      builder.keep_pose(positions, pose);
    }
  }
  return builder.take();
}

}  // namespace skinlab
