// GPU linear blend skinning, read back by transform feedback from the renderer's
// own drawing program, held to the CPU reference vertex by vertex.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/io/image_file.hpp"
#include "core/model/cylinder.hpp"
#include "core/error.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "gpu/gl.hpp"
#include "gpu_fixture.hpp"

using namespace skinlab;

namespace {

using test::Agreement;

Agreement compare_gpu_cpu(gpu::RenderModel& gpu_model, const Model& model, const Pose& pose) {
  std::vector<glm::vec3> gpu_positions, gpu_normals, cpu_positions, cpu_normals;
  test::headless().renderer().skin_on_gpu(gpu_model, pose, gpu_positions, gpu_normals);
  skin_linear_blend(model, pose, cpu_positions, cpu_normals);
  return test::agreement(model, gpu_positions, gpu_normals, cpu_positions, cpu_normals);
}

}  // namespace

TEST_CASE("GPU skinning equals the CPU reference on the cylinder, every weight mode and clip", "[gpu][skinning]") {
  for (const CylinderWeights w : {CylinderWeights::rigid, CylinderWeights::linear, CylinderWeights::smooth}) {
    const Model model = test::cylinder(w);
    gpu::RenderModel gpu_model = test::upload(model);
    const float tolerance = 1e-4f * compute_bounds(model.mesh.positions).diagonal();
    Pose pose;
    for (std::size_t clip = 0; clip < model.clips.size(); ++clip)
      for (const double frame : {0.0, 0.5, 1.0, 1.25, 2.0, 2.75, 3.0}) {
        evaluate_pose(model, static_cast<int>(clip), frame, ClipEnd::clamp, pose);
        const Agreement a = compare_gpu_cpu(gpu_model, model, pose);
        INFO(to_string(w) << " clip " << model.clips[clip].name << " frame " << frame << ": max position error "
                          << a.max_position_error << " (tolerance " << tolerance << "), normal error "
                          << a.max_normal_error);
        CHECK(a.max_position_error < tolerance);
        CHECK(a.max_normal_error < 1e-4f);
        // From key 1 on, vertices move by at least the 4-unit chord of a 60 degree
        // twist of the radius-4 tube (2 r sin 30), and by far more in the bend:
        // the comparison is of real deformations, not of the rest mesh twice.
        if (frame >= 1.0) CHECK(a.max_displacement > 3.9f);
      }
  }
  gpu::check_gl("cylinder comparisons");
}

TEST_CASE("the GPU/CPU comparison tells different poses apart", "[gpu][skinning]") {
  // The control for the tests around it: GPU at frame 2 against CPU at frame 1.9
  // of the bend must disagree by far more than the tolerance.
  const Model model = make_cylinder(CylinderParams{});
  gpu::RenderModel gpu_model = test::upload(model);
  Pose gpu_pose, cpu_pose;
  evaluate_pose(model, 0, 2.0, ClipEnd::clamp, gpu_pose);
  evaluate_pose(model, 0, 1.9, ClipEnd::clamp, cpu_pose);
  std::vector<glm::vec3> gpu_positions, gpu_normals, cpu_positions, cpu_normals;
  test::headless().renderer().skin_on_gpu(gpu_model, gpu_pose, gpu_positions, gpu_normals);
  skin_linear_blend(model, cpu_pose, cpu_positions, cpu_normals);
  float worst = 0.0f;
  for (std::size_t v = 0; v < cpu_positions.size(); ++v)
    worst = std::max(worst, glm::length(gpu_positions[v] - cpu_positions[v]));
  // 3 degrees of the upper half's 25-unit arm, at its far end: 2 * 25 * sin(1.5 deg) = 1.31.
  CHECK(worst > 1.2f);
  CHECK(worst < 1.5f);
}

TEST_CASE("GPU skinning equals the CPU reference on every model the project loads", "[gpu][skinning]") {
  const auto cases = test::loadable_models();
  REQUIRE(cases.size() >= 3);
  for (const test::ModelCase& c : cases) {
    INFO("model: " << c.label);
    const Model model = load_model(c.request);
    gpu::RenderModel gpu_model = test::upload(model);
    const float tolerance = 1e-4f * compute_bounds(model.mesh.positions).diagonal();
    Pose pose;
    evaluate_bind_pose(model, pose);
    Agreement a = compare_gpu_cpu(gpu_model, model, pose);
    INFO("bind pose: max position error " << a.max_position_error);
    CHECK(a.max_position_error < tolerance);
    for (std::size_t clip = 0; clip < model.clips.size(); ++clip) {
      const int keys = model.clips[clip].key_count();
      for (int s = 0; s <= 6; ++s) {
        const double frame = (keys - 1) * s / 6.0;
        evaluate_pose(model, static_cast<int>(clip), frame, ClipEnd::clamp, pose);
        a = compare_gpu_cpu(gpu_model, model, pose);
        INFO("clip " << model.clips[clip].name << " frame " << frame << ": max position error " << a.max_position_error
                     << " (tolerance " << tolerance << "), normal error " << a.max_normal_error);
        CHECK(a.max_position_error < tolerance);
        CHECK(a.max_normal_error < 1e-3f);
      }
    }
  }
  gpu::check_gl("model comparisons");
}

using test::many_joint_model;
using test::scattered_pose;

TEST_CASE("the skinning uniform array is sized for the model up to the GL limit", "[gpu][limits]") {
  gpu::Renderer& renderer = test::headless().renderer();
  GLint components = 0;
  glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &components);
  const int limit = gpu::max_skinning_joints();
  INFO("GL_MAX_VERTEX_UNIFORM_COMPONENTS " << components << ", joint limit " << limit);
  // 16 components per mat4, and room left for the shader's other uniforms.
  REQUIRE(limit * 16 <= components - 32);
  REQUIRE(limit >= 39);  // the course's cat fits

  SECTION("a model at the limit is skinned right, to its last joint") {
    const Model model = many_joint_model(limit);
    REQUIRE_FALSE(validate(model).has_value());
    gpu::RenderModel gpu_model = renderer.upload(model, load_model_textures(model));
    const Pose pose = scattered_pose(limit);
    const Agreement a = compare_gpu_cpu(gpu_model, model, pose);
    INFO("max position error " << a.max_position_error);
    CHECK(a.max_position_error < 1e-4f * compute_bounds(model.mesh.positions).diagonal());
    CHECK(a.max_displacement > 1.0f);
  }
  SECTION("one joint more is refused with a message that says why") {
    // Uploaded (the dual quaternion array holds it), but GPU LBS refuses it.
    const Model model = many_joint_model(limit + 1);
    gpu::RenderModel gpu_model = renderer.upload(model, load_model_textures(model));
    const Pose pose = scattered_pose(limit + 1);
    std::vector<glm::vec3> positions, normals;
    try {
      renderer.skin_on_gpu(gpu_model, pose, positions, normals);
      FAIL("a model with " << limit + 1 << " joints was skinned by the matrix array");
    } catch (const Error& e) {
      const std::string message = e.what();
      INFO(message);
      CHECK(message.find(std::to_string(limit + 1) + " joints are too many for GPU skinning") != std::string::npos);
      CHECK(message.find("at most " + std::to_string(limit)) != std::string::npos);
      CHECK(message.find("GL_MAX_VERTEX_UNIFORM_COMPONENTS") != std::string::npos);
    }
  }
  gpu::check_gl("joint limits");
}
