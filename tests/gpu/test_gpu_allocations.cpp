// The per-frame path (uniform upload, dual quaternions, CPU skinning and buffer
// update, overlay, draw calls) allocates nothing once the model is uploaded, for
// every method; a split view's two passes neither. Nor does it look the centres of
// rotation up in the cache after the first frame (a lookup fingerprints the model).
#include <catch2/catch.hpp>

#include <atomic>
#include <vector>

#include "core/io/image_file.hpp"
#include "core/model/cylinder.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/centres_cache.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu_fixture.hpp"
#include "tests/alloc/counting_new.hpp"  // operator new counted (every form)

using namespace skinlab;

TEST_CASE("drawing a frame allocates nothing", "[gpu][allocations]") {
  gpu::Renderer& renderer = test::headless().renderer();
  const Model model = make_cylinder(CylinderParams{});
  const CentresCache centres;
  gpu::RenderModel gpu_model = renderer.upload(model, load_model_textures(model), {&centres, kDefaultCorSigma});
  gpu::Framebuffer target(320, 240, 4);
  Pose pose;
  evaluate_pose(model, 0, 1.5, ClipEnd::clamp, pose);

  // The control: the counter sees an allocation when there is one.
  alloc_test::allocations = 0;
  alloc_test::counting = true;
  delete new std::vector<int>(3);
  alloc_test::counting = false;
  REQUIRE(alloc_test::allocations == 2);

  for (const SkinningMethod method : kSkinningMethods)
    for (const gpu::Skinning skinning : {gpu::Skinning::gpu, gpu::Skinning::cpu}) {
      gpu::DisplayOptions d;
      d.method = method;
      d.skeleton = d.joint_axes = d.wireframe = d.ground = d.bind_ghost = true;
      d.colouring = gpu::Colouring::weights;
      d.skinning = skinning;
      gpu::FrameSettings settings = gpu::default_frame_settings(gpu_model, d, {320, 240});
      auto frame = [&] {
        target.bind();
        renderer.begin_frame(settings);
        renderer.draw_model(gpu_model, pose);
        renderer.end_frame();
      };
      frame();  // the first frame may size the shared overlay buffer, and finds cor's centres
      const std::size_t lookups = centres.lookups();
      alloc_test::allocations = 0;
      alloc_test::counting = true;
      for (int i = 0; i < 5; ++i) {
        settings.camera.yaw_degrees += 10.0f;
        frame();
      }
      alloc_test::counting = false;
      INFO((skinning == gpu::Skinning::gpu ? "GPU" : "CPU") << " skinning, " << skinning_method_name(method));
      CHECK(alloc_test::allocations == 0);
      CHECK(centres.lookups() == lookups);
    }
  CHECK(centres.lookups() == 1);  // cor's first frame found its centres in the cache the model was uploaded with

  // The split view: two passes with a different method each.
  gpu::FrameSettings whole = gpu::default_frame_settings(gpu_model, gpu::DisplayOptions{}, {320, 240});
  auto split_frame = [&] {
    target.bind();
    for (const gpu::FrameSettings& half : gpu::split_view(whole)) {
      renderer.begin_frame(half);
      renderer.draw_model(gpu_model, pose);
      renderer.end_frame();
    }
  };
  split_frame();
  alloc_test::allocations = 0;
  alloc_test::counting = true;
  for (int i = 0; i < 5; ++i) split_frame();
  alloc_test::counting = false;
  INFO("split view");
  CHECK(alloc_test::allocations == 0);
}
