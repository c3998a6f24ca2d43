#include "app/cli/deform.hpp"

namespace skinlab::cli {

DeformChoice choose_deform(const Options& options, const std::string& default_skinning) {
  DeformChoice c;
  c.skinning = options.get("--skinning", default_skinning);
  c.method = options.get("--method", "lbs");
  if (c.skinning != "cpu") throw UsageError("--skinning: '" + c.skinning + "' is not offered (expected cpu)");
  if (c.method != "lbs") throw UsageError("--method: '" + c.method + "' is not offered (expected lbs)");
  return c;
}

void deform(const Model& model, const Pose& pose, const DeformChoice& /*choice*/, std::vector<glm::vec3>& positions,
            std::vector<glm::vec3>& normals) {
  skin_linear_blend(model, pose, positions, normals);
}

}  // namespace skinlab::cli
