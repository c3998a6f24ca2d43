// The inspection report (core/analysis/inspection.hpp) of a model whose joints
// carry scale: Debian's FBX/huesitos.fbx (the centimetre scale 0.01) at frame 5.
// Its matrices must compose as the lab sheet writes them, G_j = G_parent L_j and
// S_j = G_j B_j^-1, and S_j's dual quaternion must move points as S_j does. And
// a vertex's report: a position per skinning method, and its text.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/analysis/inspection.hpp"
#include "core/anim/pose.hpp"
#include "core/io/model_loader.hpp"
#include "core/model/cylinder.hpp"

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
      const glm::vec3 by_dq = transform_point(without_scale(r.skinning_dual_quaternion), r.skinning_scale * p);
      CHECK(glm::length(by_matrix - by_dq) <= 1e-4f * size * std::max(1.0f, glm::length(p)));
    }
  }
}

TEST_CASE("a vertex's report: one position per method, and its text a block per method", "[inspection]") {
  // The cylinder in its bind pose: every S_j is the identity, so every method puts
  // the vertex at p0 exactly.
  const Model model = make_cylinder(CylinderParams{});
  Pose pose;
  evaluate_bind_pose(model, pose);
  const std::size_t v = 7;
  const glm::vec3 p0 = model.mesh.positions[v];
  const std::vector<glm::vec3> centres(model.mesh.vertex_count(), glm::vec3(0.0f, 0.0f, 12.5f));
  VertexReport r;
  inspect_vertex(model, pose, v, r, centres);
  for (const SkinningMethod m : kSkinningMethods) {
    INFO(skinning_method_name(m));
    REQUIRE(r.methods[m].valid);
    CHECK(glm::length(r.methods[m].cpu - p0) < 1e-5f);
    CHECK_FALSE(r.methods[m].has_gpu);
  }
  REQUIRE(r.has_centre);
  // What the GPU drew, as the viewer's inspector fills it in: 0.5 off along x for lbs.
  r.methods[SkinningMethod::linear_blend].has_gpu = true;
  r.methods[SkinningMethod::linear_blend].gpu =
      r.methods[SkinningMethod::linear_blend].cpu + glm::vec3(0.5f, 0.0f, 0.0f);
  // The text prints the report's values, four decimals each.
  const auto text_of = [](const glm::vec3& x) {
    char out[64];
    std::snprintf(out, sizeof out, "(%.4f, %.4f, %.4f)", x.x, x.y, x.z);
    return std::string(out);
  };
  const std::string lbs = text_of(r.methods[SkinningMethod::linear_blend].cpu);
  const std::string text = format_vertex(r);
  CHECK(text.substr(text.find("LBS")) ==
        "LBS  sum w_j S_j p0 " + lbs + "\n" + "LBS  GPU drew " + text_of(r.methods[SkinningMethod::linear_blend].gpu) +
            "\n" + "LBS  |GPU - CPU| 0.5\n" + "DQS  CPU " + text_of(r.methods[SkinningMethod::dual_quaternion].cpu) +
            "\n" + "CoR  centre p* (0.0000, 0.0000, 12.5000)\n" + "CoR  CPU " +
            text_of(r.methods[SkinningMethod::centres_of_rotation].cpu) + "\n");

  // A pose whose palette is not valid: the methods that blend it are not available,
  // linear blend stays and stands in for them.
  pose.dual_quaternions_valid = false;
  inspect_vertex(model, pose, v, r, centres);
  CHECK_FALSE(r.methods[SkinningMethod::dual_quaternion].valid);
  CHECK_FALSE(r.methods[SkinningMethod::centres_of_rotation].valid);
  CHECK(reported_position(r, SkinningMethod::dual_quaternion) == r.methods[SkinningMethod::linear_blend].cpu);
  const std::string refused = format_vertex(r);
  CHECK(refused.substr(refused.find("LBS")) == "LBS  sum w_j S_j p0 " + lbs + "\n" +
                                                   "DQS  not available: the joints are not rigid\n" +
                                                   "CoR  not available: the joints are not rigid\n");
  // Without centres (not computed yet), cor says nothing.
  pose.dual_quaternions_valid = true;
  inspect_vertex(model, pose, v, r);
  CHECK_FALSE(r.has_centre);
  const std::string no_centres = format_vertex(r);
  CHECK(no_centres.substr(no_centres.find("LBS")) == "LBS  sum w_j S_j p0 " + lbs + "\n" + "DQS  CPU " +
                                                         text_of(r.methods[SkinningMethod::dual_quaternion].cpu) +
                                                         "\n");
}

TEST_CASE("inspection: two pipelines' numbers side by side, and cleared by the next report", "[inspection]") {
  const Model model = make_cylinder(CylinderParams{});
  Pose pose;
  evaluate_bind_pose(model, pose);
  JointReport joint = inspect_joint(model, pose, 1);
  REQUIRE_FALSE(joint.compared);
  // Yours: a quarter turn about z at (1, 2, 3); the reference: the identity at (1, 2, 4).
  const RigidFrame yours{glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)), {1, 2, 3}};
  const RigidFrame reference{glm::quat(1, 0, 0, 0), {1, 2, 4}};
  compare_joint(joint, {yours, reference}, {reference, yours});
  REQUIRE(joint.compared);
  CHECK(joint.compared_global[0].angle_degrees == Approx(90.0f));
  CHECK(joint.compared_global[0].axis.z == Approx(1.0f));
  CHECK(joint.compared_global[1].translation.z == 4.0f);
  CHECK(joint.compared_skinning[0].translation.z == 4.0f);
  CHECK(joint.compared_skinning[1].angle_degrees == Approx(90.0f));
  const std::string joint_text = format_joint(joint);
  CHECK(joint_text.find("yours: global G_j\n  quaternion (x, y, z, w) (0.0000, 0.0000, 0.7071, 0.7071)") !=
        std::string::npos);
  CHECK(joint_text.find("reference: skinning S_j\n  quaternion (x, y, z, w) (0.0000, 0.0000, 0.7071, 0.7071)") !=
        std::string::npos);
  inspect_joint(model, pose, 1, joint);
  CHECK_FALSE(joint.compared);

  VertexReport vertex = inspect_vertex(model, pose, 0);
  compare_vertex(vertex, {glm::vec3(1, 2, 3), glm::vec3(4, 6, 3)});  // 3-4-5 apart
  CHECK(vertex.compared_distance == Approx(5.0f));
  const std::string vertex_text = format_vertex(vertex);
  CHECK(vertex_text.find("yours  skinned (1.0000, 2.0000, 3.0000)\nreference  skinned (4.0000, 6.0000, 3.0000)\n"
                         "|yours - reference| 5\n") != std::string::npos);
  inspect_vertex(model, pose, 0, vertex);
  CHECK_FALSE(vertex.compared);
}
