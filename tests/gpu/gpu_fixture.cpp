#include "gpu_fixture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>

#include "core/io/image_file.hpp"
#include "gpu/camera.hpp"
#include "gpu/image.hpp"
#include "skinlab/course_cat_dir.hpp"

namespace skinlab::test {

gpu::HeadlessRenderer& headless() {
  static gpu::HeadlessRenderer instance;
  return instance;
}

std::vector<ModelCase> loadable_models() {
  std::vector<ModelCase> cases;
  for (const CylinderWeights w : {CylinderWeights::rigid, CylinderWeights::linear, CylinderWeights::smooth}) {
    ModelCase c{std::string("cylinder ") + to_string(w), {}};
    c.request.model = "cylinder";
    c.request.cylinder.weights = w;
    cases.push_back(c);
  }
  // The course's cat, read in place. The configuration fails when SKINLAB_TP_CAT is
  // given but missing, so an empty value here means "not on this machine".
  if (std::string(kBuildCourseCatDir).size() > 0) {
    ModelCase c{"course cat", {}};
    c.request.model = kBuildCourseCatDir;
    cases.push_back(c);
  }
  // The project's own cat (assets/cat).
  ModelCase own_cat{"own cat", {}};
  own_cat.request.model = "cat";
  cases.push_back(own_cat);
  // The assimp sample files the loader is held to (Debian's assimp-testmodels,
  // which scripts/bootstrap.sh installs).
  for (const char* file : {"X/BCN_Epileptic.X", "FBX/animation_with_skeleton.fbx", "FBX/huesitos.fbx", "X/anim_test.x",
                           "glTF2/simple_skin/simple_skin.gltf"}) {
    ModelCase c{file, {}};
    c.request.model = std::string("/usr/share/assimp/models/") + file;
    cases.push_back(c);
  }
  // Add new models here as the project learns to load them.
  return cases;
}

glm::ivec2 project(const gpu::FrameSettings& s, const glm::vec3& p) {
  const glm::mat4 vp = gpu::projection_matrix(s.camera, float(s.size.x) / float(s.size.y)) * gpu::view_matrix(s.camera);
  const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  // Image rows run top to bottom.
  return {static_cast<int>((ndc.x * 0.5f + 0.5f) * s.size.x), static_cast<int>((0.5f - ndc.y * 0.5f) * s.size.y)};
}

Model cylinder(CylinderWeights weights) {
  CylinderParams params;
  params.weights = weights;
  return make_cylinder(params);
}

gpu::RenderModel upload(const Model& model) { return headless().renderer().upload(model, load_model_textures(model)); }

Pose picture_pose(const Model& model) {
  Pose pose;
  if (model.clips.empty()) evaluate_bind_pose(model, pose);
  else evaluate_pose(model, 0, 0.6 * (model.clips[0].key_count() - 1), ClipEnd::clamp, pose);
  return pose;
}

Agreement agreement(const Model& model, const std::vector<glm::vec3>& gpu_positions,
                    const std::vector<glm::vec3>& gpu_normals, const std::vector<glm::vec3>& cpu_positions,
                    const std::vector<glm::vec3>& cpu_normals) {
  REQUIRE(gpu_positions.size() == model.mesh.vertex_count());
  REQUIRE(gpu_normals.size() == model.mesh.vertex_count());
  Agreement a;
  for (std::size_t v = 0; v < cpu_positions.size(); ++v) {
    a.max_position_error = std::max(a.max_position_error, glm::length(gpu_positions[v] - cpu_positions[v]));
    a.max_normal_error = std::max(a.max_normal_error, glm::length(gpu_normals[v] - cpu_normals[v]));
    a.max_displacement = std::max(a.max_displacement, glm::length(cpu_positions[v] - model.mesh.positions[v]));
  }
  return a;
}

Model many_joint_model(int joints) {
  Model m = make_cylinder(CylinderParams{});
  m.name = "test model of " + std::to_string(joints) + " joints";
  m.skeleton.parents.assign(static_cast<std::size_t>(joints), -1);
  m.skeleton.names.clear();
  for (int j = 0; j < joints; ++j) {
    std::string name = "j";  // not "j" + to_string: GCC 12's -Wrestrict false alarm
    name += std::to_string(j);
    m.skeleton.names.push_back(name);
  }
  m.bind_global.assign(static_cast<std::size_t>(joints), RigidFrame{});
  compute_inverse_bind(m);
  m.clips.clear();
  for (std::size_t v = 0; v < m.mesh.vertex_count(); ++v)
    for (int i = 0; i < kMaxInfluences; ++i) {
      const int joint =
          i == 0 ? joints - 1
                 : static_cast<int>((v * 7919 + static_cast<std::size_t>(i) * 131) % static_cast<std::size_t>(joints));
      m.weights.set(v, i, joint, static_cast<float>(i + 1) / 21.0f);  // 1 + ... + 6 = 21
    }
  return m;
}

Pose scattered_pose(int joints) {
  Pose pose;
  pose.resize(joints);
  for (int j = 0; j < joints; ++j) {
    RigidFrame f{axis_angle(glm::vec3(1.0f, 0.3f * j, 0.1f), 7.0f * static_cast<float>(j % 50)),
                 glm::vec3(0.01f * j, -0.02f * (j % 13), 0.5f * (j % 7))};
    pose.global[static_cast<std::size_t>(j)] = f;
    pose.skinning[static_cast<std::size_t>(j)] = to_mat4(f);
  }
  return pose;
}

gpu::Image render_picture(gpu::RenderModel& model, const Pose& pose, gpu::DisplayOptions display,
                          gpu::Skinning skinning, SkinningMethod method, glm::ivec2 size) {
  display.skinning = skinning;
  display.method = method;
  gpu::Image image;
  headless().render(model, pose, gpu::default_frame_settings(model, display, size), image);
  return image;
}

bool is_background(const gpu::Image& image, glm::ivec2 p) {
  const std::size_t i = (static_cast<std::size_t>(p.y) * image.width + p.x) * 4;
  for (std::size_t c = 0; c < 3; ++c)
    if (std::abs(int(image.rgba[i + c]) - int(image.rgba[c])) > 8) return false;
  return true;
}

double covered_fraction(const gpu::Image& image) {
  std::size_t covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) covered += !is_background(image, {x, y});
  return static_cast<double>(covered) / (image.width * image.height);
}

void require_same_picture(const gpu::Image& a, const gpu::Image& b) {
  const std::size_t differing = gpu::count_differing_pixels(a, b, 8);
  const double pixels = a.width * a.height;
  const double fraction = static_cast<double>(differing) / pixels;
  const double covered = covered_fraction(a);
  INFO(differing << " of " << a.width * a.height << " pixels differ by more than 8/255 (" << 100.0 * fraction
                 << "%); the model covers " << 100.0 * covered << "%");
  CHECK(covered > 0.003);
  CHECK(fraction <= 0.005);
  CHECK(fraction <= 0.1 * covered);
}

}  // namespace skinlab::test
