// Per-mesh materials: each mesh of an imported model drawn in its own colour or
// texture, the whole-mesh material of the course's formats, and a texture that
// cannot be read leaving its mesh in its colour with a warning.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/io/image_file.hpp"
#include "core/model/model.hpp"
#include "core/anim/pose.hpp"
#include "gpu/image.hpp"
#include "gpu_fixture.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;

namespace {

namespace fs = std::filesystem;

// Three 2 x 2 quads side by side in the plane z = 0, centred at x = -3, 0, 3, one
// submesh each, all on one joint at the origin (bind pose = rest mesh).
Model three_quads(const std::string& texture_png, const std::string& unreadable_png) {
  Model m;
  m.name = "three quads";
  for (int q = 0; q < 3; ++q) {
    const float cx = 3.0f * static_cast<float>(q - 1);
    const auto first = static_cast<std::uint32_t>(m.mesh.positions.size());
    for (const glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      m.mesh.positions.push_back({cx + corner.x, 1.0f + corner.y, 0.0f});
      m.mesh.normals.push_back({0.0f, 0.0f, 1.0f});
      m.mesh.uvs.push_back(0.5f * (corner + 1.0f));
    }
    Submesh sub;
    sub.name = "quad " + std::to_string(q);
    sub.first_vertex = first;
    sub.vertex_count = 4;
    sub.first_index = static_cast<std::uint32_t>(m.mesh.indices.size());
    sub.index_count = 6;
    for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.mesh.indices.push_back(first + i);
    m.submeshes.push_back(sub);
  }
  m.submeshes[0].base_color = {0.9f, 0.1f, 0.1f, 1.0f};  // red, no texture
  // Yellow, tinting a magenta texture: red where both are drawn (255 0 255 x 1 1 0.1),
  // which neither gives alone.
  m.submeshes[1].base_color = {1.0f, 1.0f, 0.1f, 1.0f};
  m.submeshes[1].texture_path = texture_png;
  m.submeshes[2].base_color = {0.1f, 0.2f, 0.9f, 1.0f};  // blue, its texture unreadable
  m.submeshes[2].texture_path = unreadable_png;
  m.weights.resize(m.mesh.vertex_count());
  for (std::size_t v = 0; v < m.mesh.vertex_count(); ++v) m.weights.weights[v * kMaxInfluences] = 1.0f;
  m.skeleton.parents = {-1};
  m.skeleton.names = {"root"};
  m.bind_global = {RigidFrame{}};
  compute_inverse_bind(m);
  return m;
}

glm::ivec3 pixel(const gpu::Image& image, glm::ivec2 p) {
  const std::size_t i =
      (static_cast<std::size_t>(p.y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(p.x)) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

// Channel c at least twice each other channel: the hue of a lit, saturated colour.
bool dominated_by(glm::ivec3 rgb, int c) {
  for (int k = 0; k < 3; ++k)
    if (k != c && !(rgb[c] > 2 * rgb[k])) return false;
  return rgb[c] > 40;
}

}  // namespace

TEST_CASE("each mesh is drawn with its own material colour or texture", "[gpu][materials]") {
  const test::ScratchDir scratch("materials");
  const fs::path& dir = scratch.path();
  const std::string magenta = (dir / "magenta.png").string(), unreadable = (dir / "not_a.png").string();
  gpu::Image texture;
  texture.width = texture.height = 4;
  for (int i = 0; i < 16; ++i) texture.rgba.insert(texture.rgba.end(), {255, 0, 255, 255});
  write_png(magenta, texture);
  std::ofstream(unreadable) << "this is no image\n";

  const Model model = three_quads(magenta, unreadable);
  gpu::RenderModel rm = test::headless().renderer().upload(model, load_model_textures(model));

  // One material a mesh, over its own index range; only the readable texture kept.
  const auto& mats = rm.materials();
  REQUIRE(mats.size() == 3);
  for (std::size_t q = 0; q < 3; ++q) {
    CHECK(mats[q].first_index == 6 * q);
    CHECK(mats[q].index_count == 6);
  }
  CHECK(mats[0].texture == -1);
  CHECK(mats[1].texture == 0);
  CHECK(mats[2].texture == -1);
  CHECK(mats[1].tint == glm::vec3(1.0f, 1.0f, 0.1f));
  CHECK(mats[2].colour == glm::vec3(0.1f, 0.2f, 0.9f));
  CHECK(rm.has_texture());
  REQUIRE(rm.warnings().size() == 1);
  CHECK(rm.warnings()[0].find(unreadable) != std::string::npos);
  CHECK(rm.warnings()[0].find("quad 2") != std::string::npos);

  Pose pose;
  evaluate_bind_pose(model, pose);
  gpu::DisplayOptions display;  // the mesh alone, textures on
  for (const gpu::Skinning skinning : {gpu::Skinning::gpu, gpu::Skinning::cpu}) {
    display.skinning = skinning;
    display.texture = true;
    const gpu::FrameSettings s = gpu::default_frame_settings(rm, display, {400, 300});
    gpu::Image image;
    test::headless().render(rm, pose, s, image);
    const glm::ivec3 left = pixel(image, test::project(s, {-3.0f, 1.0f, 0.0f}));
    const glm::ivec3 middle = pixel(image, test::project(s, {0.0f, 1.0f, 0.0f}));
    const glm::ivec3 right = pixel(image, test::project(s, {3.0f, 1.0f, 0.0f}));
    INFO("skinning " << (skinning == gpu::Skinning::gpu ? "gpu" : "cpu") << "; centres: (" << left.r << ", " << left.g
                     << ", " << left.b << ") (" << middle.r << ", " << middle.g << ", " << middle.b << ") (" << right.r
                     << ", " << right.g << ", " << right.b << ")");
    CHECK(dominated_by(left, 0));    // its colour, red
    CHECK(dominated_by(middle, 0));  // its magenta texture tinted yellow: red
    CHECK(dominated_by(right, 2));   // its colour, blue (the texture could not be read)

    // Textures off: the textured quad in its own colour, yellow (red = green, no blue).
    display.texture = false;
    test::headless().render(rm, pose, gpu::default_frame_settings(rm, display, {400, 300}), image);
    const glm::ivec3 untextured = pixel(image, test::project(s, {0.0f, 1.0f, 0.0f}));
    INFO("middle quad untextured: (" << untextured.r << ", " << untextured.g << ", " << untextured.b << ")");
    CHECK(std::abs(untextured.r - untextured.g) <= 4);
    CHECK(untextured.r > 2 * untextured.b);
    CHECK(untextured.r > 60);
    CHECK(dominated_by(pixel(image, test::project(s, {-3.0f, 1.0f, 0.0f})), 0));
  }
  fs::remove_all(dir);
}

TEST_CASE("a model in the course's formats is one material: its texture, else clay", "[gpu][materials]") {
  for (const test::ModelCase& c : test::loadable_models()) {
    const Model model = load_model(c.request);
    if (!model.submeshes.empty()) continue;  // imported: one material a mesh (above)
    INFO(c.label);
    gpu::RenderModel rm = test::headless().renderer().upload(model, load_model_textures(model));
    REQUIRE(rm.materials().size() == 1);
    const gpu::RenderModel::Material& m = rm.materials()[0];
    CHECK(m.first_index == 0);
    CHECK(m.index_count == model.mesh.indices.size());
    CHECK(m.texture == (model.texture_path.empty() ? -1 : 0));
    CHECK(m.colour == glm::vec3(0.78f, 0.74f, 0.68f));
    CHECK(rm.warnings().empty());
  }
}

TEST_CASE("an imported file's meshes keep their own materials", "[gpu][materials]") {
  // Debian's huesitos.fbx: one mesh, colour (0.411, 0.485, 0.713) in the file;
  // BCN_Epileptic.X: three meshes, in file order, each over its own index range.
  for (const char* file : {"FBX/huesitos.fbx", "X/BCN_Epileptic.X"}) {
    ModelRequest request;
    request.model = std::string("/usr/share/assimp/models/") + file;
    const Model model = load_model(request);
    INFO(file);
    gpu::RenderModel rm = test::headless().renderer().upload(model, load_model_textures(model));
    REQUIRE(rm.materials().size() == model.submeshes.size());
    std::size_t next = 0;
    for (std::size_t i = 0; i < model.submeshes.size(); ++i) {
      CHECK(rm.materials()[i].first_index == next);
      CHECK(rm.materials()[i].index_count == model.submeshes[i].index_count);
      CHECK(rm.materials()[i].colour == glm::vec3(model.submeshes[i].base_color));
      next += model.submeshes[i].index_count;
    }
    CHECK(next == model.mesh.indices.size());
  }
}
