// The inspection report (core/analysis/inspection.hpp) of a model whose joints
// carry scale: Debian's FBX/huesitos.fbx (the centimetre scale 0.01) at frame 5.
// Its matrices must compose as the lab sheet writes them, G_j = G_parent L_j and
// S_j = G_j B_j^-1, and S_j's dual quaternion must move points as S_j does.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/analysis/inspection.hpp"
#include "core/anim/pose.hpp"
#include "core/io/model_loader.hpp"

using namespace skinlab;

namespace {

std::string huesitos_path() {
  const char* env = std::getenv("SKINLAB_ASSIMP_MODELS");
  return std::string(env && *env ? env : "/usr/share/assimp/models") + "/FBX/huesitos.fbx";
}

float largest_entry(const glm::mat4& m) {
  float s = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) s = std::max(s, std::fabs(m[c][r]));
  return s;
}

float difference(const glm::mat4& a, const glm::mat4& b) {
  float d = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::fabs(a[c][r] - b[c][r]));
  return d;
}

}  // namespace

TEST_CASE("inspection of a scaled model: G_j = G_parent L_j and S_j = G_j B_j^-1 for every joint",
          "[inspection][assimp]") {
  ModelRequest request;
  request.model = huesitos_path();
  const Model model = load_model(request);
  REQUIRE(model.has_scale);
  REQUIRE_FALSE(model.clips.empty());
  Pose pose;
  evaluate_pose(model, 0, 5.0, ClipEnd::clamp, pose);
  for (int j = 0; j < model.joint_count(); ++j) {
    const JointReport r = inspect_joint(model, pose, j);
    const glm::mat4 parent_global =
        r.parent >= 0 ? inspect_joint(model, pose, r.parent).global.matrix : glm::mat4(1.0f);
    const glm::mat4 composed = parent_global * r.local.matrix;
    const glm::mat4 skinning = r.global.matrix * r.inverse_bind.matrix;
    INFO("joint " << j << " " << r.name);
    CHECK(difference(composed, r.global.matrix) <= 1e-4f * std::max(1.0f, largest_entry(r.global.matrix)));
    CHECK(difference(skinning, r.skinning.matrix) <= 1e-4f * std::max(1.0f, largest_entry(r.skinning.matrix)));
    CHECK(difference(r.bind.matrix * r.inverse_bind.matrix, glm::mat4(1.0f)) <= 1e-4f);
    // The dual quaternion (its size the uniform scale) moves points as S_j does.
    const float size = std::max(1.0f, largest_entry(r.skinning.matrix));
    for (const glm::vec3 p : {glm::vec3(0.0f), glm::vec3(100, 0, 0), glm::vec3(0, -50, 200)}) {
      const glm::vec3 by_matrix(r.skinning.matrix * glm::vec4(p, 1.0f));
      const glm::vec3 by_dq =
          transform_point(without_scale(r.skinning_dual_quaternion), r.skinning_scale * p);
      CHECK(glm::length(by_matrix - by_dq) <= 1e-4f * size * std::max(1.0f, glm::length(p)));
    }
  }
}
