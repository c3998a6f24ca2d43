// GPU dual quaternion skinning (shaders/skin_dqs.glsl), read back by transform
// feedback from the program that draws, held to the CPU's DualQuaternionSkinningJob
// on every model; the twist it keeps round where LBS collapses; its refusals; its
// pictures against the CPU path; and the split view that draws LBS | DQS.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/io/image_file.hpp"
#include "core/model/cylinder.hpp"
#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/error.hpp"
#include "core/anim/pose.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/gl.hpp"
#include "gpu_fixture.hpp"

using namespace skinlab;
using test::Agreement;
using test::covered_fraction;
using test::many_joint_model;
using test::render_picture;
using test::require_same_picture;
using test::scattered_pose;

namespace {

Agreement compare_dqs(gpu::RenderModel& gpu_model, const Model& model, const Pose& edited) {
  std::vector<glm::vec3> gpu_positions, gpu_normals, cpu_positions, cpu_normals;
  std::vector<DualQuaternion> dual_quaternions;
  // The poses here are edited by hand: their dual quaternion palette follows the matrices.
  Pose pose = edited;
  update_dual_quaternions(model, pose);
  test::headless().renderer().skin_on_gpu(gpu_model, pose, gpu_positions, gpu_normals, SkinningMethod::dual_quaternion);
  skin_dual_quaternion(model, pose, dual_quaternions, cpu_positions, cpu_normals);
  return test::agreement(model, gpu_positions, gpu_normals, cpu_positions, cpu_normals);
}

// Worked out independently of dual_quaternion_refusal, from the scales the
// project's models carry: a model whose joints carry scale is refused when a
// skinning matrix's axes differ in length (a uniform scale rides along); one
// without, when any inverse bind or skinning matrix has an axis whose length is not 1.
bool refused_by_hand(const Model& model, const Pose& pose) {
  auto lengths = [](const glm::mat4& m) {
    return glm::vec3(glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2])));
  };
  auto non_uniform = [&](const glm::mat4& m) {
    const glm::vec3 l = lengths(m);
    return std::max({l.x, l.y, l.z}) - std::min({l.x, l.y, l.z}) > 1e-3f * std::max({l.x, l.y, l.z});
  };
  auto not_unit = [&](const glm::mat4& m) { return glm::length(lengths(m) - glm::vec3(1.0f)) > 1e-3f; };
  if (model.has_scale) return std::any_of(pose.skinning.begin(), pose.skinning.end(), non_uniform);
  return std::any_of(model.inverse_bind.begin(), model.inverse_bind.end(), not_unit) ||
         std::any_of(pose.skinning.begin(), pose.skinning.end(), not_unit);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("GPU dual quaternion skinning equals the CPU's on every model the project loads", "[gpu][dqs]") {
  const auto cases = test::loadable_models();
  REQUIRE(cases.size() >= 5);
  int compared_models = 0, refused_models = 0;
  for (const test::ModelCase& c : cases) {
    INFO("model: " << c.label);
    const Model model = load_model(c.request);
    gpu::RenderModel gpu_model = test::upload(model);
    const float tolerance = 1e-4f * compute_bounds(model.mesh.positions).diagonal();
    bool refused = false, compared = false;
    auto check_pose = [&](const Pose& pose, const std::string& where) {
      INFO(where);
      const auto why =
          gpu::Renderer::skinning_refusal(gpu_model, pose, gpu::Skinning::gpu, SkinningMethod::dual_quaternion);
      CHECK(why.has_value() == refused_by_hand(model, pose));
      if (why) {
        // Refused on the GPU with the CPU's message: never skipped in silence.
        refused = true;
        const auto cpu_why = dual_quaternion_refusal(model, pose);
        REQUIRE(cpu_why.has_value());
        CHECK(*why == *cpu_why);
        CHECK_THAT(*why, Catch::Contains(model.name) && Catch::Contains("dual quaternion skinning needs"));
        std::vector<glm::vec3> p, n;
        CHECK(error_of([&] {
                test::headless().renderer().skin_on_gpu(gpu_model, pose, p, n, SkinningMethod::dual_quaternion);
              }) == *cpu_why);
        // And LBS still takes it.
        CHECK_FALSE(gpu::Renderer::skinning_refusal(gpu_model, pose, gpu::Skinning::gpu, SkinningMethod::linear_blend));
        return;
      }
      compared = true;
      const Agreement a = compare_dqs(gpu_model, model, pose);
      INFO("max position error " << a.max_position_error << " (tolerance " << tolerance << "), normal error "
                                 << a.max_normal_error << ", max displacement " << a.max_displacement);
      CHECK(a.max_position_error < tolerance);
      CHECK(a.max_normal_error < 1e-4f);  // unit normals: 1e-4 of their length
    };
    Pose pose;
    evaluate_bind_pose(model, pose);
    check_pose(pose, "bind pose");
    for (std::size_t clip = 0; clip < model.clips.size(); ++clip) {
      const int keys = model.clips[clip].key_count();
      for (int s = 0; s <= 6; ++s) {  // the cylinder's twist: 0 to 180 degrees by 30
        const double frame = (keys - 1) * s / 6.0;
        evaluate_pose(model, static_cast<int>(clip), frame, ClipEnd::clamp, pose);
        check_pose(pose, "clip " + model.clips[clip].name + " frame " + std::to_string(frame));
      }
    }
    compared_models += compared;
    refused_models += refused;
    // The FBX files' joints carry the centimetre scale 0.01 in T_j and B_j alike:
    // their S_j are rigid, so they are compared, not refused.
    if (model.has_scale) CHECK(compared);
  }
  // Three cylinders and the project's cat at least are compared, not refused.
  INFO(compared_models << " models compared, " << refused_models << " refused");
  CHECK(compared_models >= 4);
  gpu::check_gl("dual quaternion comparisons");
}

TEST_CASE("GPU DQS carries each joint's uniform scale as the CPU does", "[gpu][dqs]") {
  // The cylinder as a model with scale: each S_j scaled about the origin by its
  // own factor, so the scales differ across the blended joints.
  Model model = test::cylinder(CylinderWeights::smooth);
  model.has_scale = true;
  gpu::RenderModel gpu_model = test::upload(model);
  const float factors[3] = {2.5f, 1.5f, 0.75f};
  for (const double frame : {0.0, 1.5, 3.0}) {
    INFO("twist frame " << frame);
    Pose pose;
    evaluate_pose(model, model.find_clip("twist"), frame, ClipEnd::clamp, pose);
    for (std::size_t j = 0; j < 3; ++j)
      pose.skinning[j] = glm::scale(glm::mat4(1.0f), glm::vec3(factors[j])) * pose.skinning[j];
    REQUIRE_FALSE(dual_quaternion_refusal(model, pose));
    const Agreement a = compare_dqs(gpu_model, model, pose);
    INFO("max position error " << a.max_position_error << ", normal error " << a.max_normal_error);
    CHECK(a.max_position_error < 1e-4f * compute_bounds(model.mesh.positions).diagonal());
    CHECK(a.max_normal_error < 1e-4f);
    CHECK(a.max_displacement > 1.0f);
  }
  // One factor for every joint: R (s x) + s t = s (R x + t), so the GPU's result is
  // 2.5 times the rigid model's CPU dual quaternion skinning (an independent path:
  // no scale in it at all).
  Model rigid = model;
  rigid.has_scale = false;
  Pose pose;
  evaluate_pose(rigid, rigid.find_clip("twist"), 2.0, ClipEnd::clamp, pose);
  std::vector<DualQuaternion> dqs;
  std::vector<glm::vec3> want_p, want_n, got_p, got_n;
  skin_dual_quaternion(rigid, pose, dqs, want_p, want_n);
  for (glm::mat4& s : pose.skinning) s = glm::scale(glm::mat4(1.0f), glm::vec3(2.5f)) * s;
  update_dual_quaternions(model, pose);  // the palette follows the edited matrices
  test::headless().renderer().skin_on_gpu(gpu_model, pose, got_p, got_n, SkinningMethod::dual_quaternion);
  float worst = 0.0f;
  for (std::size_t v = 0; v < want_p.size(); ++v) worst = std::max(worst, glm::length(got_p[v] - 2.5f * want_p[v]));
  INFO("worst distance from 2.5 x the rigid DQS " << worst);
  CHECK(worst < 1e-4f * 2.5f * compute_bounds(model.mesh.positions).diagonal());
}

TEST_CASE("GPU DQS matches the CPU on the cylinder's clips frame by frame, and moves the vertices", "[gpu][dqs]") {
  for (const CylinderWeights w : {CylinderWeights::rigid, CylinderWeights::linear, CylinderWeights::smooth}) {
    const Model model = test::cylinder(w);
    REQUIRE(model.clips.size() == 2);
    gpu::RenderModel gpu_model = test::upload(model);
    const float tolerance = 1e-4f * compute_bounds(model.mesh.positions).diagonal();
    Pose pose;
    for (std::size_t clip = 0; clip < model.clips.size(); ++clip)
      for (const double frame : {0.0, 0.5, 1.0, 1.25, 1.5, 2.0, 2.75, 3.0}) {
        evaluate_pose(model, static_cast<int>(clip), frame, ClipEnd::clamp, pose);
        const Agreement a = compare_dqs(gpu_model, model, pose);
        INFO(to_string(w) << " clip " << model.clips[clip].name << " frame " << frame << ": max position error "
                          << a.max_position_error << " (tolerance " << tolerance << "), normal error "
                          << a.max_normal_error);
        CHECK(a.max_position_error < tolerance);
        CHECK(a.max_normal_error < 1e-4f);
        // From key 1 on, the 60 degree twist moves the upper rim by its 4-unit
        // chord (2 r sin 30) at least: real deformations are compared.
        if (frame >= 1.0) CHECK(a.max_displacement > 3.9f);
      }
  }
}

TEST_CASE("GPU DQS keeps the twisted tube round where GPU LBS collapses it", "[gpu][dqs]") {
  // Worked out by hand: the twist turns joint 1 about the tube's own axis (z), so
  // every joint's dual quaternion is a rotation about that axis, and so is any
  // sign-aligned blend of them: each vertex keeps its distance r = 4 from the
  // axis and its z. LBS averages the rotations' matrices instead: at 180 degrees
  // a vertex weighted 1/2, 1/2 lands on the axis.
  const Model model = test::cylinder(CylinderWeights::linear);
  gpu::RenderModel gpu_model = test::upload(model);
  const int twist = model.find_clip("twist");
  REQUIRE(twist >= 0);
  Pose pose;
  evaluate_pose(model, twist, 3.0, ClipEnd::clamp, pose);
  std::vector<glm::vec3> dqs_p, dqs_n, lbs_p, lbs_n;
  test::headless().renderer().skin_on_gpu(gpu_model, pose, dqs_p, dqs_n, SkinningMethod::dual_quaternion);
  test::headless().renderer().skin_on_gpu(gpu_model, pose, lbs_p, lbs_n, SkinningMethod::linear_blend);
  float dqs_radius_error = 0.0f, dqs_z_error = 0.0f, lbs_min_radius = 1e9f, dqs_normal_radial = 1.0f;
  for (std::size_t v = 0; v < dqs_p.size(); ++v) {
    const glm::vec3 rest = model.mesh.positions[v];
    const float rest_radius = glm::length(glm::vec2(rest));
    dqs_radius_error = std::max(dqs_radius_error, std::abs(glm::length(glm::vec2(dqs_p[v])) - rest_radius));
    dqs_z_error = std::max(dqs_z_error, std::abs(dqs_p[v].z - rest.z));
    lbs_min_radius = std::min(lbs_min_radius, glm::length(glm::vec2(lbs_p[v])));
    // The normal stays radial: along the vertex's own direction from the axis.
    dqs_normal_radial = std::min(dqs_normal_radial, glm::dot(glm::normalize(glm::vec2(dqs_p[v])), glm::vec2(dqs_n[v])));
  }
  INFO("DQS radius error " << dqs_radius_error << ", z error " << dqs_z_error << ", LBS smallest radius "
                           << lbs_min_radius << ", DQS normal radial within " << dqs_normal_radial);
  CHECK(dqs_radius_error < 1e-4f * 4.0f);
  CHECK(dqs_z_error < 1e-4f * 50.0f);
  CHECK(dqs_normal_radial > 0.9999f);
  // LBS at 180 degrees puts a vertex of weight w at |1 - 2w| r from the axis; the
  // rings nearest the joint, 0.64 from it, have w = 1/2 -+ 0.64/50: 2.6 % of r,
  // 0.1 units of the 4.
  CHECK(lbs_min_radius < 0.15f);
}

TEST_CASE("rigid weights: GPU DQS and GPU LBS move every vertex alike", "[gpu][dqs]") {
  // One joint at weight 1 is that joint's rigid transform under either method.
  const Model model = test::cylinder(CylinderWeights::rigid);
  gpu::RenderModel gpu_model = test::upload(model);
  Pose pose;
  for (int clip = 0; clip < 2; ++clip) {
    evaluate_pose(model, clip, 2.5, ClipEnd::clamp, pose);
    std::vector<glm::vec3> dqs_p, dqs_n, lbs_p, lbs_n;
    test::headless().renderer().skin_on_gpu(gpu_model, pose, dqs_p, dqs_n, SkinningMethod::dual_quaternion);
    test::headless().renderer().skin_on_gpu(gpu_model, pose, lbs_p, lbs_n, SkinningMethod::linear_blend);
    float worst = 0.0f;
    for (std::size_t v = 0; v < dqs_p.size(); ++v) worst = std::max(worst, glm::length(dqs_p[v] - lbs_p[v]));
    INFO("clip " << clip << ": DQS vs LBS " << worst);
    CHECK(worst < 1e-4f * compute_bounds(model.mesh.positions).diagonal());
  }
}

namespace {

// The columns [x0, x0 + width) of `image`.
gpu::Image crop_columns(const gpu::Image& image, int x0, int width) {
  gpu::Image out;
  out.width = width;
  out.height = image.height;
  out.rgba.resize(static_cast<std::size_t>(width) * image.height * 4);
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&image.rgba[(static_cast<std::size_t>(y) * image.width + x0) * 4], width * 4,
                &out.rgba[static_cast<std::size_t>(y) * width * 4]);
  return out;
}

}  // namespace

TEST_CASE("GPU DQS and the CPU DQS path draw the same picture", "[gpu][dqs][render]") {
  for (const test::ModelCase& c : test::loadable_models()) {
    INFO("model: " << c.label);
    const Model model = load_model(c.request);
    gpu::RenderModel gpu_model = test::upload(model);
    const Pose pose = test::picture_pose(model);
    gpu::DisplayOptions shaded;
    shaded.ground = true;
    gpu::DisplayOptions painted;
    painted.colouring = gpu::Colouring::weights;
    painted.skeleton = true;
    if (const auto why = dual_quaternion_refusal(model, pose)) {
      // Both paths refuse to draw it, with the message, and draw nothing half-way.
      for (const gpu::Skinning s : {gpu::Skinning::gpu, gpu::Skinning::cpu})
        CHECK(error_of([&] { (void)render_picture(gpu_model, pose, shaded, s, SkinningMethod::dual_quaternion); }) ==
              *why);
      gpu::check_gl("after a refused draw");
      continue;
    }
    for (const gpu::DisplayOptions& d : {shaded, painted}) {
      const gpu::Image on_gpu = render_picture(gpu_model, pose, d, gpu::Skinning::gpu, SkinningMethod::dual_quaternion);
      const gpu::Image on_cpu = render_picture(gpu_model, pose, d, gpu::Skinning::cpu, SkinningMethod::dual_quaternion);
      require_same_picture(on_gpu, on_cpu);
    }
  }
  gpu::check_gl("DQS pictures");
}

TEST_CASE("the twisted cylinder looks different under DQS and LBS (the picture test's control)", "[gpu][dqs][render]") {
  const Model model = test::cylinder(CylinderWeights::linear);
  gpu::RenderModel gpu_model = test::upload(model);
  Pose pose;
  evaluate_pose(model, model.find_clip("twist"), 3.0, ClipEnd::clamp, pose);
  const gpu::DisplayOptions d;
  const gpu::Image dqs = render_picture(gpu_model, pose, d, gpu::Skinning::gpu, SkinningMethod::dual_quaternion);
  const gpu::Image lbs = render_picture(gpu_model, pose, d, gpu::Skinning::gpu, SkinningMethod::linear_blend);
  const double differing = static_cast<double>(gpu::count_differing_pixels(dqs, lbs, 8)) / (dqs.width * dqs.height);
  INFO(100.0 * differing << "% of the pixels differ");
  CHECK(differing > 0.01);
  // The collapsed waist uncovers background: LBS covers less of the picture.
  CHECK(covered_fraction(lbs) < covered_fraction(dqs));
}

TEST_CASE("split view: LBS on the left half, DQS on the right, each as drawn alone", "[gpu][dqs][split]") {
  const Model model = test::cylinder(CylinderWeights::linear);
  gpu::RenderModel gpu_model = test::upload(model);
  Pose pose;
  evaluate_pose(model, model.find_clip("twist"), 3.0, ClipEnd::clamp, pose);
  gpu::DisplayOptions display;
  display.ground = true;
  display.skeleton = true;
  const glm::ivec2 whole_size{480, 300};
  gpu::FrameSettings whole = gpu::default_frame_settings(gpu_model, display, {240, 300});
  whole.size = whole_size;
  const auto halves = gpu::split_view(whole);
  CHECK(halves[0].origin == glm::ivec2(0, 0));
  CHECK(halves[0].size == glm::ivec2(240, 300));
  CHECK(halves[0].display.method == SkinningMethod::linear_blend);
  CHECK(halves[1].origin == glm::ivec2(240, 0));
  CHECK(halves[1].size == glm::ivec2(240, 300));
  CHECK(halves[1].display.method == SkinningMethod::dual_quaternion);
  const auto odd = gpu::split_view([&] {
    gpu::FrameSettings s = whole;
    s.size.x = 481;
    return s;
  }());
  CHECK(odd[0].size.x + odd[1].size.x == 481);
  CHECK(odd[1].origin.x == odd[0].size.x);

  gpu::Renderer& renderer = test::headless().renderer();
  gpu::Framebuffer target(whole_size.x, whole_size.y, 4);
  target.bind();
  for (const gpu::FrameSettings& half : halves) {
    renderer.begin_frame(half);
    renderer.draw_model(gpu_model, pose);
    renderer.end_frame();
  }
  gpu::Image split;
  target.read_back(split);
  if (const char* dump = std::getenv("SKINLAB_TEST_PICTURES"))  // a directory, to look at it
    write_png(std::string(dump) + "/split_view.png", split);
  CHECK_FALSE(glIsEnabled(GL_SCISSOR_TEST));  // end_frame leaves the scissor off

  // Each half alone, with the same camera, at the half's size.
  gpu::Image alone[2];
  for (int i = 0; i < 2; ++i) {
    gpu::FrameSettings s = halves[static_cast<std::size_t>(i)];
    s.origin = {0, 0};
    test::headless().render(gpu_model, pose, s, alone[i]);
  }
  const gpu::Image left = crop_columns(split, 0, 240), right = crop_columns(split, 240, 240);
  INFO("left half vs LBS alone: " << gpu::count_differing_pixels(left, alone[0], 8)
                                  << ", right half vs DQS alone: " << gpu::count_differing_pixels(right, alone[1], 8));
  CHECK(gpu::count_differing_pixels(left, alone[0], 8) <= 0.001 * 240 * 300);
  CHECK(gpu::count_differing_pixels(right, alone[1], 8) <= 0.001 * 240 * 300);
  // The control: the halves are not the same picture.
  CHECK(gpu::count_differing_pixels(left, right, 8) > 0.01 * 240 * 300);
  gpu::check_gl("split view");
}

TEST_CASE("the dual quaternion array holds twice the joints of the matrix array", "[gpu][dqs][limits]") {
  gpu::Renderer& renderer = test::headless().renderer();
  GLint components = 0;
  glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &components);
  const int lbs_limit = gpu::max_skinning_joints(SkinningMethod::linear_blend);
  const int dqs_limit = gpu::max_skinning_joints(SkinningMethod::dual_quaternion);
  INFO("GL_MAX_VERTEX_UNIFORM_COMPONENTS " << components << ", joint limits " << lbs_limit << " (lbs), " << dqs_limit
                                           << " (dqs)");
  REQUIRE(dqs_limit * 8 <= components - 32);  // 8 components a joint, room for the other uniforms
  REQUIRE(dqs_limit >= 2 * lbs_limit);
  REQUIRE(dqs_limit <= 2 * lbs_limit + 1);

  SECTION("beyond the matrix limit: DQS on the GPU, LBS refused on the GPU with why, LBS on the CPU") {
    const Model model = many_joint_model(lbs_limit + 1);
    gpu::RenderModel gpu_model = renderer.upload(model, load_model_textures(model));
    CHECK(gpu_model.has_gpu_program(SkinningMethod::dual_quaternion));
    CHECK_FALSE(gpu_model.has_gpu_program(SkinningMethod::linear_blend));
    const Pose pose = scattered_pose(lbs_limit + 1);
    const Agreement a = compare_dqs(gpu_model, model, pose);
    INFO("max position error " << a.max_position_error);
    CHECK(a.max_position_error < 1e-4f * compute_bounds(model.mesh.positions).diagonal());
    CHECK(a.max_displacement > 1.0f);
    const auto why = gpu::Renderer::skinning_refusal(gpu_model, pose, gpu::Skinning::gpu, SkinningMethod::linear_blend);
    REQUIRE(why.has_value());
    CHECK_THAT(*why, Catch::Contains(std::to_string(lbs_limit + 1) + " joints are too many for GPU skinning") &&
                         Catch::Contains("at most " + std::to_string(lbs_limit)) &&
                         Catch::Contains("GL_MAX_VERTEX_UNIFORM_COMPONENTS") && Catch::Contains("--method dqs"));
    std::vector<glm::vec3> p, n;
    CHECK(error_of([&] { renderer.skin_on_gpu(gpu_model, pose, p, n, SkinningMethod::linear_blend); }) == *why);
    CHECK_FALSE(gpu::Renderer::skinning_refusal(gpu_model, pose, gpu::Skinning::cpu, SkinningMethod::linear_blend));
  }
  SECTION("a model at the DQS limit is skinned right, to its last joint") {
    const Model model = many_joint_model(dqs_limit);
    gpu::RenderModel gpu_model = renderer.upload(model, load_model_textures(model));
    const Pose pose = scattered_pose(dqs_limit);
    const Agreement a = compare_dqs(gpu_model, model, pose);
    INFO("max position error " << a.max_position_error);
    CHECK(a.max_position_error < 1e-4f * compute_bounds(model.mesh.positions).diagonal());
    CHECK(a.max_displacement > 1.0f);
  }
  SECTION("one joint more than the DQS limit is refused at upload, saying why") {
    const Model model = many_joint_model(dqs_limit + 1);
    const std::string message = error_of([&] { (void)renderer.upload(model, load_model_textures(model)); });
    INFO(message);
    CHECK_THAT(message, Catch::Contains(std::to_string(dqs_limit + 1) + " joints are too many for GPU skinning") &&
                            Catch::Contains("dual quaternion array holds at most " + std::to_string(dqs_limit)) &&
                            Catch::Contains("8 per joint"));
  }
  gpu::check_gl("dual quaternion joint limits");
}
