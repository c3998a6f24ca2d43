#include "app/cli/deform.hpp"

#include "core/skin/dual_quaternion_skinning.hpp"
#include "gpu/headless.hpp"

namespace skinlab::cli {

DeformChoice choose_deform(const Options& options, const std::string& default_skinning) {
  DeformChoice c;
  c.skinning = options.get("--skinning", default_skinning);
  c.method = options.get("--method", "lbs");
  if (c.skinning != "cpu" && c.skinning != "gpu")
    throw UsageError("--skinning: '" + c.skinning + "' is not offered (expected cpu or gpu)");
  if (c.method != "lbs" && c.method != "dqs")
    throw UsageError("--method: '" + c.method + "' is not offered (expected lbs or dqs)");
  return c;
}

void deform(const Model& model, const Pose& pose, const DeformChoice& choice, std::vector<glm::vec3>& positions,
            std::vector<glm::vec3>& normals) {
  const bool dqs = choice.method == "dqs";
  // Both throw Error (one line, exit 2) for a model with scaled joints under dqs:
  // dual_quaternion_refusal's message, on the GPU as on the CPU.
  if (choice.skinning == "gpu") {
    // The renderer's own skinning program, read back by transform feedback (OSMesa).
    gpu::skin_on_gpu_headless(model, pose, positions, normals, dqs ? gpu::SkinningMethod::dqs : gpu::SkinningMethod::lbs);
    return;
  }
  if (dqs) {
    std::vector<DualQuaternion> dual_quaternions;
    skin_dual_quaternion(model, pose, dual_quaternions, positions, normals);
    return;
  }
  skin_linear_blend(model, pose, positions, normals);
}

}  // namespace skinlab::cli
