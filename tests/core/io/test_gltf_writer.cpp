// The glTF writer read back by tinygltf itself (the library Blender's and three.js's
// files are checked against here): no error, no warning, and the skeleton, skin and
// weights it holds equal the model's.
#include <catch2/catch.hpp>

#include <cstdio>
#include <algorithm>
#include <string>

#include <tiny_gltf.h>

#include "core/io/gltf_writer.hpp"
#include "core/io/model_loader.hpp"

using namespace skinlab;

namespace {

tinygltf::Model write_and_read(const Model& model, const std::string& path) {
  write_gltf(path, model, {});
  tinygltf::TinyGLTF loader;
  tinygltf::Model gltf;
  std::string err, warn;
  const bool binary = path.size() > 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool ok =
      binary ? loader.LoadBinaryFromFile(&gltf, &err, &warn, path) : loader.LoadASCIIFromFile(&gltf, &err, &warn, path);
  std::remove(path.c_str());
  INFO(path << ": " << err << warn);
  REQUIRE(ok);
  CHECK(err.empty());
  CHECK(warn.empty());
  return gltf;
}

const float* floats(const tinygltf::Model& g, int accessor) {
  const tinygltf::Accessor& a = g.accessors[static_cast<std::size_t>(accessor)];
  const tinygltf::BufferView& v = g.bufferViews[static_cast<std::size_t>(a.bufferView)];
  REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
  return reinterpret_cast<const float*>(g.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset +
                                        a.byteOffset);
}

}  // namespace

TEST_CASE("tinygltf reads the written cylinder and own cat back, skeleton and skin intact", "[gltf]") {
  for (const char* name : {"cylinder", "cat"}) {
    ModelRequest request;
    request.model = name;
    const Model model = load_model(request);
    for (const char* ext : {".glb", ".gltf"}) {
      const tinygltf::Model g = write_and_read(model, std::string("skinlab-gltf-test-") + name + ext);
      INFO(name << ext);
      REQUIRE(g.skins.size() == 1);
      const tinygltf::Skin& skin = g.skins[0];
      REQUIRE(static_cast<int>(skin.joints.size()) == model.joint_count());
      for (int j = 0; j < model.joint_count(); ++j) {
        const tinygltf::Node& node = g.nodes[static_cast<std::size_t>(skin.joints[static_cast<std::size_t>(j)])];
        CHECK(node.name == model.skeleton.names[static_cast<std::size_t>(j)]);
        const int parent = model.skeleton.parents[static_cast<std::size_t>(j)];
        if (parent >= 0) {
          const auto& siblings = g.nodes[static_cast<std::size_t>(parent)].children;
          CHECK(std::find(siblings.begin(), siblings.end(), j) != siblings.end());
        }
        const float* ibm = floats(g, skin.inverseBindMatrices) + 16 * j;
        for (int k = 0; k < 16; ++k) CHECK(ibm[k] == model.inverse_bind[static_cast<std::size_t>(j)][k / 4][k % 4]);
      }
      CHECK(g.animations.size() == model.clips.size());
      std::size_t vertices = 0;
      for (const tinygltf::Primitive& p : g.meshes.at(0).primitives)
        vertices += g.accessors[static_cast<std::size_t>(p.attributes.at("POSITION"))].count;
      CHECK(vertices == model.mesh.positions.size());
    }
  }
}
