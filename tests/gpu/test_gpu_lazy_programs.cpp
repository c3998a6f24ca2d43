// A model's GPU skinning programs are built on their first draw, not at upload
// (gpu/skinning_programs.hpp): the viewer's first frame builds only the one it draws.
#include <catch2/catch.hpp>

#include "core/anim/pose.hpp"
#include "core/io/model_loader.hpp"
#include "gpu/shader_program.hpp"
#include "gpu_fixture.hpp"

using namespace skinlab;

TEST_CASE("skinning programs: none built at upload, each on its method's first draw", "[gpu][programs]") {
  gpu::HeadlessRenderer& headless = test::headless();
  const Model model = load_model(ModelRequest{});  // the cylinder
  const std::size_t before_upload = gpu::linked_program_count();
  gpu::RenderModel rm = headless.renderer().upload(model, {});
  CHECK(gpu::linked_program_count() == before_upload);
  CHECK(rm.has_gpu_program(SkinningMethod::linear_blend));
  CHECK(rm.has_gpu_program(SkinningMethod::dual_quaternion));
  CHECK_FALSE(rm.gpu_program_built(SkinningMethod::linear_blend));
  CHECK_FALSE(rm.gpu_program_built(SkinningMethod::dual_quaternion));

  Pose pose;
  evaluate_pose(model, 0, 1.0, ClipEnd::clamp, pose);
  gpu::DisplayOptions display;  // the GPU path, linear blend; no ground, no skeleton
  gpu::FrameSettings settings = gpu::default_frame_settings(rm, display, {64, 48});
  gpu::Image image;
  headless.render(rm, pose, settings, image);
  CHECK(gpu::linked_program_count() == before_upload + 1);  // the linear blend program alone
  CHECK(rm.gpu_program_built(SkinningMethod::linear_blend));
  CHECK_FALSE(rm.gpu_program_built(SkinningMethod::dual_quaternion));

  headless.render(rm, pose, settings, image);  // built once
  CHECK(gpu::linked_program_count() == before_upload + 1);

  settings.display.method = SkinningMethod::dual_quaternion;
  headless.render(rm, pose, settings, image);
  CHECK(gpu::linked_program_count() == before_upload + 2);
  CHECK(rm.gpu_program_built(SkinningMethod::dual_quaternion));
}
