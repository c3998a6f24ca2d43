// GPU skinning with centres of rotation (shaders/skin_cor.glsl, the centres as
// attribute A_CENTRE), read back by transform feedback from the program that
// draws, held to the CPU's CentresOfRotationSkinningJob (skin()) on every model
// the project loads, over each clip; its refusals carry the CPU's message.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "core/anim/pose.hpp"
#include "core/error.hpp"
#include "core/io/image_file.hpp"
#include "core/skin/centres_cache.hpp"
#include "core/skin/centres_of_rotation_skinning.hpp"
#include "core/skin/skin.hpp"
#include "gpu/gl.hpp"
#include "gpu_fixture.hpp"

using namespace skinlab;

TEST_CASE("GPU skinning with centres of rotation equals the CPU's on every model the project loads", "[gpu][cor]") {
  const auto cases = test::loadable_models();
  REQUIRE(cases.size() >= 5);
  int compared_models = 0;
  for (const test::ModelCase& c : cases) {
    INFO("model: " << c.label);
    const Model model = load_model(c.request);
    // The GPU's and the CPU's centres from one cache, as the viewer has them.
    const CentresCache cache;
    const CentresSource centres{&cache, kDefaultCorSigma};
    gpu::RenderModel gpu_model = test::headless().renderer().upload(model, load_model_textures(model), centres);
    const float tolerance = 1e-4f * compute_bounds(model.mesh.positions).diagonal();
    bool compared = false;
    std::vector<glm::vec3> gpu_p, gpu_n, cpu_p, cpu_n;
    auto check_pose = [&](const Pose& pose, const std::string& where) {
      INFO(where);
      const auto why =
          gpu::Renderer::skinning_refusal(gpu_model, pose, gpu::Skinning::gpu, SkinningMethod::centres_of_rotation);
      if (why) {
        const auto cpu_why = centres_of_rotation_refusal(model, pose);
        REQUIRE(cpu_why.has_value());
        CHECK(*why == *cpu_why);
        const auto none = skinning_centres(centres, model, pose, SkinningMethod::centres_of_rotation);
        CHECK_FALSE(none);  // no centres computed for a pose cor refuses
        CHECK_THROWS_WITH(skin(model, pose, SkinningMethod::centres_of_rotation, cpu_p, cpu_n, nullptr, none.get()),
                          *cpu_why);
        return;
      }
      REQUIRE(gpu_model.has_gpu_program(SkinningMethod::centres_of_rotation));
      test::headless().renderer().skin_on_gpu(gpu_model, pose, gpu_p, gpu_n, SkinningMethod::centres_of_rotation);
      skin(model, pose, SkinningMethod::centres_of_rotation, cpu_p, cpu_n, nullptr,
           skinning_centres(centres, model, pose, SkinningMethod::centres_of_rotation).get());
      REQUIRE(gpu_p.size() == cpu_p.size());
      float position = 0.0f, normal = 0.0f;
      for (std::size_t v = 0; v < cpu_p.size(); ++v) {
        position = std::max(position, glm::length(gpu_p[v] - cpu_p[v]));
        normal = std::max(normal, glm::length(gpu_n[v] - cpu_n[v]));
      }
      INFO("max position error " << position << " (tolerance " << tolerance << "), normal error " << normal);
      CHECK(position < tolerance);
      CHECK(normal < 1e-4f);
      compared = true;
    };
    Pose pose;
    evaluate_bind_pose(model, pose);
    check_pose(pose, "bind pose");
    for (std::size_t clip = 0; clip < model.clips.size(); ++clip) {
      const int keys = model.clips[clip].key_count();
      for (int s = 0; s <= 6; ++s) {
        const double frame = (keys - 1) * s / 6.0;
        evaluate_pose(model, static_cast<int>(clip), frame, ClipEnd::clamp, pose);
        check_pose(pose, "clip " + model.clips[clip].name + " frame " + std::to_string(frame));
      }
    }
    compared_models += compared;
  }
  // Three cylinders and the project's cat at least.
  CHECK(compared_models >= 4);
  gpu::check_gl("centres of rotation comparisons");
}
