#include "core/analysis/framing.hpp"

#include <algorithm>
#include <cmath>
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

// Joint j's box, in its bind frame: the bounds of B_j^-1 p over the rest
// vertices p it drives.
struct BindBox {
  Bounds bounds{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  bool any = false;
};

std::vector<BindBox> bind_boxes(const Model& model) {
  std::vector<BindBox> boxes(static_cast<std::size_t>(model.joint_count()));
  const std::vector<glm::vec3>& rest = model.mesh.positions;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    for (std::size_t i = 0; i < kMaxInfluences; ++i) {
      const std::size_t slot = v * kMaxInfluences + i;
      const std::int32_t j = model.weights.joints[slot];
      if (!(model.weights.weights[slot] > 0.0f) || j < 0 || j >= model.joint_count()) continue;
      BindBox& box = boxes[static_cast<std::size_t>(j)];
      grow(box.bounds, glm::vec3(model.inverse_bind[static_cast<std::size_t>(j)] * glm::vec4(rest[v], 1.0f)));
      box.any = true;
    }
  }
  return boxes;
}

// What the camera frames: the rest surface (a sample), the joints at rest, then
// each sampled pose's joints and joint boxes, all into `motion` as well.
class FramingBuilder {
 public:
  explicit FramingBuilder(const Model& model)
      : stride_(std::max<std::size_t>(1, model.mesh.vertex_count() / 1500)), boxes_(joint_boxes(model)) {
    framing_.rest = compute_bounds(model.mesh.positions);
    framing_.motion = framing_.rest;
    for (std::size_t v = 0; v < model.mesh.positions.size(); v += stride_)
      framing_.points.push_back(model.mesh.positions[v]);
    keep_joints(model.bind_global);
  }
  // The skeleton is drawn too (and is all there is to see of a motion capture):
  // its joints count, at rest and in each sampled pose.
  void keep_joints(const std::vector<RigidFrame>& frames) {
    for (const RigidFrame& f : frames) keep(f.translation);
  }
  void keep_pose(const Pose& pose) {
    keep_joints(pose.global);
    corners_.clear();
    posed_box_corners(boxes_, pose.skinning, corners_);
    for (const glm::vec3& c : corners_) keep(c);
  }
  Framing take() { return std::move(framing_); }

 private:
  void keep(const glm::vec3& p) {
    framing_.points.push_back(p);
    grow(framing_.motion, p);
  }
  std::size_t stride_;
  JointBoxes boxes_;
  std::vector<glm::vec3> corners_;
  Framing framing_;
};

}  // namespace

JointBoxes joint_boxes(const Model& model) {
  const std::vector<BindBox> boxes = bind_boxes(model);
  JointBoxes out;
  out.corners.resize(boxes.size());
  out.drives.resize(boxes.size());
  for (std::size_t j = 0; j < boxes.size(); ++j) {
    out.drives[j] = boxes[j].any;
    if (!boxes[j].any) continue;
    // Back to rest space by B_j (B_j^-1 is affine: its inverse is exact enough).
    const glm::mat4 bind = glm::inverse(model.inverse_bind[j]);
    const Bounds& b = boxes[j].bounds;
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
      out.corners[j][static_cast<std::size_t>(c)] = glm::vec3(bind * glm::vec4(corner, 1.0f));
    }
  }
  return out;
}

void posed_box_corners(const JointBoxes& boxes, const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out) {
  for (std::size_t j = 0; j < boxes.corners.size() && j < skinning.size(); ++j) {
    if (!boxes.drives[j]) continue;
    for (const glm::vec3& c : boxes.corners[j]) out.push_back(glm::vec3(skinning[j] * glm::vec4(c, 1.0f)));
  }
}

Framing compute_framing(const Model& model) {
  FramingBuilder builder(model);
  // A sample of every clip, enough to keep the camera and ground still over all of them.
  Pose pose;
  for (std::size_t clip = 0; clip < model.clips.size(); ++clip) {
    const int keys = model.clips[clip].key_count();
    const int samples = std::min(24, 4 * (keys - 1));
    for (int s = 0; s <= samples && keys > 1; ++s) {
      evaluate_pose(model, static_cast<int>(clip), static_cast<double>(keys - 1) * s / samples, ClipEnd::clamp, pose);
      builder.keep_pose(pose);
    }
  }
  return builder.take();
}

float focus_context_radius(const Model& model) { return compute_bounds(model.mesh.positions).diagonal() / 12.0f; }

std::vector<glm::vec3> joint_focus_points(const Model& model, std::vector<glm::vec3> skin) {
  if (skin.empty()) return skin;
  const glm::vec3 centre = compute_bounds(skin).center();
  const float r = focus_context_radius(model);
  for (int c = 0; c < 8; ++c)
    skin.push_back(centre + r * glm::vec3((c & 1) ? 1.0f : -1.0f, (c & 2) ? 1.0f : -1.0f, (c & 4) ? 1.0f : -1.0f));
  return skin;
}

}  // namespace skinlab
