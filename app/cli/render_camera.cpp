#include "app/cli/render_camera.hpp"

#include <algorithm>
#include <string>

#include "app/common/option_values.hpp"
#include "core/analysis/framing.hpp"
#include "core/skin/skin.hpp"
#include "gpu/view_preset.hpp"

namespace skinlab::cli {

CameraChoice choose_camera(const Model& model, const Options& options) {
  CameraChoice c;
  if (options.has("--view")) {
    const std::optional<gpu::ViewPreset> preset = gpu::parse_view_preset(options.get("--view"));
    if (!preset)
      throw UsageError("--view expects " + gpu::view_preset_names() + ", not '" + options.get("--view") + "'");
    c.direction = gpu::view_direction(*preset);
  }
  if (options.has("--focus")) c.focus_joint = require_joint(model, "--focus", options.get("--focus"));
  if (options.has("--zoom")) {
    c.zoom = static_cast<float>(options.number("--zoom", 1.0));
    if (!(c.zoom > 0.0f))
      throw UsageError("--zoom expects a factor > 0 (2 is twice as close), not '" + options.get("--zoom") + "'");
  }
  return c;
}

std::vector<glm::vec3> focus_points(const Model& model, int joint, SkinningMethod method, long pose_count,
                                    const std::function<void(long, Pose&)>& pose_at, const CentresSource& centres) {
  const std::vector<std::size_t> driven = vertices_weighted_to(model.weights, std::span<const int>(&joint, 1));
  std::vector<glm::vec3> points;
  if (driven.empty()) return points;
  // A script's frames can be thousands: 25 of them, spread evenly, say where the joint goes.
  const long samples = std::min<long>(pose_count, 25);
  Pose pose;
  std::vector<glm::vec3> positions, normals;
  for (long s = 0; s < samples; ++s) {
    pose_at(samples > 1 ? s * (pose_count - 1) / (samples - 1) : 0, pose);
    skin(model, pose, method, positions, normals, nullptr, skinning_centres(centres, model, pose, method).get());
    for (const std::size_t v : driven) points.push_back(positions[v]);
  }
  return points;
}

gpu::OrbitCamera choose_orbit(const CameraChoice& choice, const std::vector<glm::vec3>& points, float aspect) {
  gpu::ViewRegion region;  // the whole view, in normalized device coordinates (2 across)
  if (choice.focus_joint >= 0) {
    const float inset = 1.0f - 2.0f * kFocusMargin;
    region = {-inset, inset, -inset, inset};
  }
  gpu::OrbitCamera camera = gpu::frame_points(points, aspect, region, choice.direction);
  gpu::zoom(camera, choice.zoom);
  return camera;
}

}  // namespace skinlab::cli
