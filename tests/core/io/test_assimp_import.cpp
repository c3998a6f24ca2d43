// Imported skinned models (core/io/assimp_import.hpp) on Debian's assimp test models.
// References are computed here from assimp's own scene (node matrices, offset
// matrices, raw vertices, keys interpolated by aiVector3D / aiQuaternion), never
// from the importer's output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/io/assimp_import.hpp"
#include "core/error.hpp"
#include "core/io/model_loader.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;

namespace {

std::string models_dir() {
  const char* env = std::getenv("SKINLAB_ASSIMP_MODELS");
  return env && *env ? env : "/usr/share/assimp/models";
}
std::string model_path(const std::string& rel) { return models_dir() + "/" + rel; }

const std::vector<std::string> kModels = {"X/BCN_Epileptic.X", "FBX/animation_with_skeleton.fbx", "FBX/huesitos.fbx",
                                          "X/anim_test.x", "glTF2/simple_skin/simple_skin.gltf"};

glm::vec3 to_vec(const aiVector3D& v) { return {v.x, v.y, v.z}; }

// assimp's scene, read as the importer reads it (triangulation only).
struct Reference {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  explicit Reference(const std::string& path) {
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    scene = importer.ReadFile(path, aiProcess_Triangulate);
    REQUIRE(scene != nullptr);
  }
  static const aiNode* placing_node(const aiNode* n, unsigned mesh) {
    for (unsigned i = 0; i < n->mNumMeshes; ++i)
      if (n->mMeshes[i] == mesh) return n;
    for (unsigned c = 0; c < n->mNumChildren; ++c)
      if (const aiNode* r = placing_node(n->mChildren[c], mesh)) return r;
    return nullptr;
  }
  // A node's local matrix in `anim` at `seconds` (its rest matrix without a channel).
  aiMatrix4x4 local(const aiNode* n, const aiAnimation* anim, double seconds) const {
    const aiNodeAnim* ch = nullptr;
    if (anim)
      for (unsigned c = 0; c < anim->mNumChannels && !ch; ++c)
        if (anim->mChannels[c]->mNodeName == n->mName) ch = anim->mChannels[c];
    if (!ch) return n->mTransformation;
    const double tps = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 25.0;
    const double ticks = seconds * tps;
    aiVector3D s, p;
    aiQuaternion q;
    n->mTransformation.Decompose(s, q, p);
    auto lerp3 = [&](const aiVectorKey* k, unsigned count, aiVector3D rest) {
      if (count == 0) return rest;
      if (ticks <= k[0].mTime) return k[0].mValue;
      for (unsigned i = 0; i + 1 < count; ++i)
        if (ticks < k[i + 1].mTime) {
          const auto a = static_cast<float>((ticks - k[i].mTime) / (k[i + 1].mTime - k[i].mTime));
          return k[i].mValue + (k[i + 1].mValue - k[i].mValue) * a;
        }
      return k[count - 1].mValue;
    };
    auto slerp = [&](const aiQuatKey* k, unsigned count, aiQuaternion rest) {
      if (count == 0) return rest;
      if (ticks <= k[0].mTime) return k[0].mValue;
      for (unsigned i = 0; i + 1 < count; ++i)
        if (ticks < k[i + 1].mTime) {
          const auto a = static_cast<float>((ticks - k[i].mTime) / (k[i + 1].mTime - k[i].mTime));
          aiQuaternion out;
          aiQuaternion::Interpolate(out, k[i].mValue, k[i + 1].mValue, a);  // shortest path
          return out.Normalize();
        }
      return k[count - 1].mValue;
    };
    const aiVector3D tp = lerp3(ch->mPositionKeys, ch->mNumPositionKeys, p);
    const aiQuaternion tq = slerp(ch->mRotationKeys, ch->mNumRotationKeys, q);
    const aiVector3D ts = lerp3(ch->mScalingKeys, ch->mNumScalingKeys, s);
    return aiMatrix4x4(ts, tq, tp);
  }
  aiMatrix4x4 world(const aiNode* n, const aiAnimation* anim, double seconds) const {
    aiMatrix4x4 m;
    for (; n; n = n->mParent) m = local(n, anim, seconds) * m;
    return m;
  }
  // The mesh as placed in the scene: each mesh's vertices by its node's world matrix.
  std::vector<glm::vec3> placed_mesh() const {
    std::vector<glm::vec3> out;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      const aiNode* node = placing_node(scene->mRootNode, m);
      const aiMatrix4x4 w = node ? world(node, nullptr, 0.0) : aiMatrix4x4();
      for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v)
        out.push_back(to_vec(w * scene->mMeshes[m]->mVertices[v]));
    }
    return out;
  }
  // assimp's skinning at `seconds` of animation `a`: sum_b w_b world(b, t) offset_b v,
  // weights over the bones that have a node, divided by their sum. A vertex left
  // without weight follows `rigid_bone` (the importer's documented rule, named
  // here by hand for the one file that needs it); NaN when none is given.
  // a < 0: the node hierarchy's rest pose, no animation.
  std::vector<glm::vec3> skinned(int a, double seconds, const char* rigid_bone = nullptr) const {
    const aiAnimation* anim = a < 0 ? nullptr : scene->mAnimations[a];
    std::vector<glm::vec3> out;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[m];
      std::vector<aiVector3D> sum(mesh->mNumVertices, aiVector3D(0, 0, 0));
      std::vector<float> total(mesh->mNumVertices, 0.0f);
      aiMatrix4x4 rigid;
      bool has_rigid = false;
      for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const aiBone* bone = mesh->mBones[b];
        const aiNode* node = scene->mRootNode->FindNode(bone->mName);
        if (!node) continue;
        const aiMatrix4x4 s = world(node, anim, seconds) * bone->mOffsetMatrix;
        if (rigid_bone && bone->mName == aiString(rigid_bone)) {
          rigid = s;
          has_rigid = true;
        }
        for (unsigned w = 0; w < bone->mNumWeights; ++w) {
          const aiVertexWeight& vw = bone->mWeights[w];
          sum[vw.mVertexId] += (s * mesh->mVertices[vw.mVertexId]) * vw.mWeight;
          total[vw.mVertexId] += vw.mWeight;
        }
      }
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        if (total[v] > 0.0f) out.push_back(to_vec(sum[v]) / total[v]);
        else if (has_rigid) out.push_back(to_vec(rigid * mesh->mVertices[v]));
        else out.push_back(glm::vec3(NAN));
      }
    }
    return out;
  }
};

float size_of(const std::vector<glm::vec3>& p) { return compute_bounds(p).diagonal(); }

float max_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  REQUIRE(a.size() == b.size());
  float d = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const float e = glm::length(a[i] - b[i]);
    if (!std::isfinite(e)) return INFINITY;  // never hidden by max()
    d = std::max(d, e);
  }
  return d;
}

std::vector<glm::vec3> skin(const Model& model, const Pose& pose) {
  std::vector<glm::vec3> p, n;
  skin_linear_blend(model, pose, p, n);
  return p;
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    if (i + 2 < in.size()) v |= static_cast<unsigned char>(in[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? t[v & 63] : '=';
  }
  return out;
}

// Tiny glTF files written by the tests: node 0 holds a one-triangle mesh; node 1,
// "wrapper", holds the transform `wrapper` and, below it, a chain of `joints`
// joints j0, j1, ... 0.1 apart along y. Vertex 0 is weighted by every joint with
// weights 1, 2, ..., joints (as written, not normalized); vertices 1 and 2 by j0
// alone. The inverse bind matrices are those of this rest pose. One clip, "wave",
// of two keys (0 s and 1 s): j0 turns 60 degrees about x and moves (0.3, 0, 0);
// j1 (when there is one) turns 45 degrees about z.
struct Wrapper {
  glm::vec3 t{0.0f};
  glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 s{1.0f};
};

// The files written here: one folder for the process, removed at its exit.
const std::filesystem::path& scratch_dir() {
  static const test::ScratchDir dir("assimp");
  return dir.path();
}

std::string write_chain_gltf(int joints, const Wrapper& wrapper = {}, const std::string& tag = "") {
  std::string buf;
  auto put = [&](const void* p, std::size_t n) { buf.append(static_cast<const char*>(p), n); };
  auto align = [&] {
    while (buf.size() % 4) buf += '\0';
  };
  std::vector<std::string> views;
  std::string accessors;
  int accessor = 0;
  // Appends what put() wrote since `begin` as one buffer view and one accessor.
  auto add = [&](std::size_t begin, int component, int count, const char* type) {
    views.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(begin) +
                    ",\"byteLength\":" + std::to_string(buf.size() - begin) + "}");
    align();
    if (!accessors.empty()) accessors += ',';
    accessors += "{\"bufferView\":" + std::to_string(views.size() - 1) +
                 ",\"componentType\":" + std::to_string(component) + ",\"count\":" + std::to_string(count) +
                 ",\"type\":\"" + type + "\"";
    if (std::string(type) == "VEC3" && count == 3) accessors += ",\"min\":[0,0,0],\"max\":[1,1,0]";
    if (std::string(type) == "SCALAR" && component == 5126) accessors += ",\"min\":[0],\"max\":[1]";
    accessors += "}";
    return accessor++;
  };
  std::size_t at = buf.size();
  const std::uint16_t idx[3] = {0, 1, 2};
  put(idx, sizeof idx);
  const int indices = add(at, 5123, 3, "SCALAR");
  at = buf.size();
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  put(pos, sizeof pos);
  std::string attributes = "\"POSITION\":" + std::to_string(add(at, 5126, 3, "VEC3"));
  for (int s = 0; s < (joints + 3) / 4; ++s) {
    at = buf.size();
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 4; ++k) {
        const int j = 4 * s + k;
        const auto joint = static_cast<std::uint16_t>(v == 0 && j < joints ? j : 0);
        put(&joint, 2);
      }
    attributes += ",\"JOINTS_" + std::to_string(s) + "\":" + std::to_string(add(at, 5123, 3, "VEC4"));
    at = buf.size();
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 4; ++k) {
        const int j = 4 * s + k;
        const float w = v == 0 ? (j < joints ? static_cast<float>(j + 1) : 0.0f) : (j == 0 ? 1.0f : 0.0f);
        put(&w, 4);
      }
    attributes += ",\"WEIGHTS_" + std::to_string(s) + "\":" + std::to_string(add(at, 5126, 3, "VEC4"));
  }
  glm::mat4 w =
      glm::translate(glm::mat4(1.0f), wrapper.t) * glm::mat4_cast(wrapper.r) * glm::scale(glm::mat4(1.0f), wrapper.s);
  at = buf.size();
  for (int j = 0; j < joints; ++j) {
    const glm::mat4 ib =
        glm::inverse(w * glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.1f * static_cast<float>(j), 0.0f)));
    put(&ib[0][0], 64);  // column-major, as glTF stores matrices
  }
  const int ibm = add(at, 5126, joints, "MAT4");
  at = buf.size();
  const float times[2] = {0.0f, 1.0f};
  put(times, sizeof times);
  const int key_times = add(at, 5126, 2, "SCALAR");
  at = buf.size();
  const float s30 = std::sin(glm::radians(30.0f)), c30 = std::cos(glm::radians(30.0f));
  const float turn_x[8] = {0, 0, 0, 1, s30, 0, 0, c30};  // x, y, z, w
  put(turn_x, sizeof turn_x);
  const int j0_rotation = add(at, 5126, 2, "VEC4");
  at = buf.size();
  const float move[6] = {0, 0, 0, 0.3f, 0, 0};
  put(move, sizeof move);
  const int j0_translation = add(at, 5126, 2, "VEC3");
  at = buf.size();
  const float s22 = std::sin(glm::radians(22.5f)), c22 = std::cos(glm::radians(22.5f));
  const float turn_z[8] = {0, 0, 0, 1, 0, 0, s22, c22};
  put(turn_z, sizeof turn_z);
  const int j1_rotation = add(at, 5126, 2, "VEC4");

  auto list = [](std::initializer_list<float> v) {
    std::string out;
    for (const float x : v) {
      if (!out.empty()) out += ',';
      out += std::to_string(x);
    }
    return "[" + out + "]";
  };
  std::string nodes = "{\"name\":\"mesh\",\"mesh\":0,\"skin\":0},{\"name\":\"wrapper\",\"translation\":" +
                      list({wrapper.t.x, wrapper.t.y, wrapper.t.z}) +
                      ",\"rotation\":" + list({wrapper.r.x, wrapper.r.y, wrapper.r.z, wrapper.r.w}) +
                      ",\"scale\":" + list({wrapper.s.x, wrapper.s.y, wrapper.s.z}) + ",\"children\":[2]}";
  std::string joint_list;
  for (int j = 0; j < joints; ++j) {
    nodes += ",{\"name\":\"j" + std::to_string(j) + "\",\"translation\":[0,";
    nodes += j ? "0.1" : "0";
    nodes += ",0]";
    if (j + 1 < joints) nodes += ",\"children\":[" + std::to_string(j + 3) + "]";
    nodes += "}";
    if (j) joint_list += ',';
    joint_list += std::to_string(j + 2);
  }
  std::string samplers = "{\"input\":" + std::to_string(key_times) + ",\"output\":" + std::to_string(j0_rotation) +
                         "},{\"input\":" + std::to_string(key_times) + ",\"output\":" + std::to_string(j0_translation) +
                         "}";
  std::string channels =
      "{\"sampler\":0,\"target\":{\"node\":2,\"path\":\"rotation\"}},{\"sampler\":1,\"target\":{\"node\":2,"
      "\"path\":\"translation\"}}";
  if (joints > 1) {
    samplers += ",{\"input\":" + std::to_string(key_times) + ",\"output\":" + std::to_string(j1_rotation) + "}";
    channels += ",{\"sampler\":2,\"target\":{\"node\":3,\"path\":\"rotation\"}}";
  }
  std::string all_views;
  for (const std::string& v : views) {
    if (!all_views.empty()) all_views += ',';
    all_views += v;
  }
  const std::string json =
      "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0,1]}],\"nodes\":[" + nodes +
      "],\"meshes\":[{\"primitives\":[{\"attributes\":{" + attributes + "},\"indices\":" + std::to_string(indices) +
      "}]}],\"skins\":[{\"inverseBindMatrices\":" + std::to_string(ibm) + ",\"joints\":[" + joint_list +
      "]}],\"animations\":[{\"name\":\"wave\",\"samplers\":[" + samplers + "],\"channels\":[" + channels +
      "]}],\"buffers\":[{\"byteLength\":" + std::to_string(buf.size()) +
      ",\"uri\":\"data:application/octet-stream;base64," + base64(buf) + "\"}],\"bufferViews\":[" + all_views +
      "],\"accessors\":[" + accessors + "]}";
  const auto& dir = scratch_dir();
  const std::string path = (dir / ("chain" + std::to_string(joints) + tag + ".gltf")).string();
  std::ofstream(path) << json;
  return path;
}

}  // namespace

TEST_CASE("each Debian test model loads with its skeleton, weights and clips", "[assimp]") {
  for (const std::string& rel : kModels) {
    INFO(rel);
    const Model m = import_with_assimp(model_path(rel));
    CHECK_FALSE(validate(m).has_value());
    CHECK(m.joint_count() > 1);
    CHECK(m.clips.size() >= 1);
    CHECK(m.submeshes.size() >= 1);
    // Loaded through the same entry point as every other model.
    ModelRequest r;
    r.model = model_path(rel);
    CHECK(load_model(r).joint_count() == m.joint_count());
  }
}

TEST_CASE("BCN_Epileptic: 54 bones, 3 meshes in file order, one clip", "[assimp]") {
  const Model m = import_with_assimp(model_path("X/BCN_Epileptic.X"));
  REQUIRE(m.joint_count() == 54);  // the bones' common ancestor is itself a bone
  CHECK(m.skeleton.names[0] == "B_Root_Pelvis_L");
  CHECK(m.skeleton.parents[0] == -1);
  REQUIRE(m.submeshes.size() == 3);
  CHECK(m.submeshes[0].name == "Torso");
  CHECK(m.submeshes[1].name == "Head");
  CHECK(m.submeshes[2].name == "Legs");
  CHECK(m.submeshes[1].first_vertex == m.submeshes[0].vertex_count);
  CHECK(m.mesh.vertex_count() == 5898 + 6108 + 3372);
  REQUIRE(m.clips.size() == 1);
  CHECK(m.clips[0].name == "Epileptisch");
  CHECK(m.clips[0].duration() == Approx(15840.0 / 4800.0));  // ticks / ticksPerSecond
  CHECK(m.clips[0].fps == 30.0f);                            // 4800 ticks per second is no frame rate
}

TEST_CASE("simple_skin: the skeleton is the two joints, the clip is unnamed in the file", "[assimp]") {
  const Model m = import_with_assimp(model_path("glTF2/simple_skin/simple_skin.gltf"));
  REQUIRE(m.joint_count() == 2);
  CHECK(m.skeleton.parents == std::vector<int>{-1, 0});
  REQUIRE(m.clips.size() == 1);
  CHECK(m.clips[0].name == "animation 0");
  CHECK(m.clips[0].duration() == Approx(5.5));  // the last key time of the file
  // The positions in the file's own order (read by hand from its base64 buffer 0),
  // where its skin puts them at rest: both joints at T(0, 1, 0) by the nodes, both
  // inverse bind matrices T(-0.5, -1, 0), so every vertex moves by (-0.5, 0, 0).
  const float expected[10][2] = {{0, 0}, {1, 0},    {0, 0.5f}, {1, 0.5f}, {0, 1},
                                 {1, 1}, {0, 1.5f}, {1, 1.5f}, {0, 2},    {1, 2}};
  REQUIRE(m.mesh.vertex_count() == 10);
  for (int v = 0; v < 10; ++v) {
    CHECK(m.mesh.positions[static_cast<std::size_t>(v)].x == Approx(expected[v][0] - 0.5f).margin(1e-6));
    CHECK(m.mesh.positions[static_cast<std::size_t>(v)].y == Approx(expected[v][1]).margin(1e-6));
  }
}

// Where each file shows its mesh at rest, computed from assimp's scene: by its
// skin in the node hierarchy's rest pose (no animation), or by each mesh's node.
// BCN_Epileptic.X and simple_skin: their skins leave the mesh nodes out (the X
// file's mesh frames would turn the body -90 degrees about x and lift the head off
// it; glTF ignores a skinned mesh's node by its specification), so "skin".
// huesitos.fbx: both agree. animation_with_skeleton.fbx and anim_test.x: their
// rest poses are not their bind poses (the skin at rest deforms the mesh), so "node".
TEST_CASE("the bind pose skinned by the inverse bind matrices is the file's mesh in world space", "[assimp]") {
  struct Case {
    std::string rel;
    bool by_skin, by_node;
  };
  const Case cases[] = {{kModels[0], true, false},
                        {kModels[1], false, true},
                        {kModels[2], true, true},
                        {kModels[3], false, true},
                        {kModels[4], true, false}};
  for (const Case& c : cases) {
    const std::string& rel = c.rel;
    INFO(rel);
    const Model m = import_with_assimp(model_path(rel));
    const Reference ref(model_path(rel));
    const std::vector<glm::vec3> by_skin = ref.skinned(-1, 0.0), by_node = ref.placed_mesh();
    const std::vector<glm::vec3>& placed = c.by_skin ? by_skin : by_node;
    if (c.by_skin) CHECK(max_distance(m.mesh.positions, by_skin) <= 1e-4f * size_of(placed));
    if (c.by_node) CHECK(max_distance(m.mesh.positions, by_node) <= 1e-4f * size_of(placed));
    if (c.by_skin != c.by_node) CHECK(max_distance(by_skin, by_node) > 1e-2f * size_of(placed));
    // Skin with S_j = B_j B_j^-1, B_j the bind frames shown for the skeleton
    // (with the scale of inverse_bind^-1 when joints carry scale).
    Pose pose;
    evaluate_bind_pose(m, pose);
    for (int j = 0; j < m.joint_count(); ++j) {
      const auto ju = static_cast<std::size_t>(j);
      const glm::mat4 bind = m.has_scale ? pose.global_matrix[ju] : to_mat4(m.bind_global[ju]);
      pose.skinning[ju] = bind * m.inverse_bind[ju];
    }
    CHECK(max_distance(skin(m, pose), placed) <= 1e-4f * size_of(placed));
  }
}

TEST_CASE("every clip follows assimp's own skinning of its node animation", "[assimp]") {
  for (const std::string& rel : kModels) {
    const Model m = import_with_assimp(model_path(rel));
    const Reference ref(model_path(rel));
    for (std::size_t c = 0; c < m.clips.size(); ++c) {
      const float size = size_of(m.mesh.positions);
      for (int k = 0; k < 5; ++k) {
        const double t = m.clips[c].duration() * (k + 0.37) / 5.0;
        INFO(rel << " clip " << m.clips[c].name << " at " << t << " s");
        Pose pose;
        evaluate_pose(m, static_cast<int>(c), t * m.clips[c].fps, ClipEnd::clamp, pose);
        // anim_test.x: 20 vertices weighted only by its two bones without a node follow
        // the skeleton's root, joint1 (see the next test case).
        const char* rigid = rel == "X/anim_test.x" ? "joint1" : nullptr;
        CHECK(max_distance(skin(m, pose), ref.skinned(static_cast<int>(c), t, rigid)) <= 1e-4f * size);
      }
    }
  }
}

// The mesh's edges (vertex pairs of its triangles, each once), degenerate ones left out.
std::set<std::pair<std::uint32_t, std::uint32_t>> unique_edges(const Model& m) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t i = 0; i + 2 < m.mesh.indices.size(); i += 3)
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = m.mesh.indices[i + static_cast<std::size_t>(e)];
      std::uint32_t b = m.mesh.indices[i + static_cast<std::size_t>((e + 1) % 3)];
      if (a > b) std::swap(a, b);
      if (glm::length(m.mesh.positions[a] - m.mesh.positions[b]) > 1e-6f * size_of(m.mesh.positions))
        edges.insert({a, b});
    }
  return edges;
}

// Mean over the edges of |length - rest length| / rest length.
template <class Points>
double mean_edge_change(const std::set<std::pair<std::uint32_t, std::uint32_t>>& edges, const Points& rest,
                        const Points& deformed) {
  double change = 0.0;
  for (const auto& [a, b] : edges) {
    const double l0 = glm::length(rest[a] - rest[b]);
    change += std::fabs(glm::length(deformed[a] - deformed[b]) - l0) / l0;
  }
  return change / static_cast<double>(edges.size());
}

// The characters. simple_skin is not among them: see the test after the next.
TEST_CASE("every clip keeps the mean relative edge-length change under 10%", "[assimp]") {
  for (const std::string& rel : {kModels[0], kModels[1], kModels[2], kModels[3]}) {
    const Model m = import_with_assimp(model_path(rel));
    const auto edges = unique_edges(m);
    REQUIRE(edges.size() > 0);
    for (std::size_t c = 0; c < m.clips.size(); ++c) {
      for (int k = 0; k < 20; ++k) {
        const double t = m.clips[c].duration() * (k + 0.5) / 20.0;
        INFO(rel << " clip " << m.clips[c].name << " at " << t << " s");
        Pose pose;
        evaluate_pose(m, static_cast<int>(c), t * m.clips[c].fps, ClipEnd::clamp, pose);
        CHECK(mean_edge_change(edges, m.mesh.positions, skin(m, pose)) < 0.10);
      }
    }
  }
}

// The glTF tutorial's simple skin, worked by hand from the file's data. Vertices
// (x, y) = (0|1, 0, 0.5, 1, 1.5, 2); joint 0 = node 1 at T(0, 1, 0), joint 1 =
// node 2, its child, at the same place, rotated about z by the keys
// (0, 0, sin(a/2), cos(a/2)): 0, 0.383/0.924 (about 45 degrees), 0.707/0.707
// (90), 0.707/0.707, 0.383/0.924, 0 at t = 0, 0.5, ..., 2.5 s, then the same
// with negative sines from 3 s. Both inverse bind matrices are T(-0.5, -1, 0), so
// joint 0 moves every vertex by (-0.5, 0, 0) and joint 1 maps v to
// Rz(a) (v - (0.5, 1, 0)) + (0, 1, 0). The top vertices (weight 1 on joint 1)
// are (0, 2) and (1, 2); vertex 4, (0, 1), is half on each joint.
TEST_CASE("simple_skin bends its top vertices as the glTF tutorial describes", "[assimp]") {
  const Model m = import_with_assimp(model_path("glTF2/simple_skin/simple_skin.gltf"));
  const double a45 = 2.0 * std::atan2(0.383, 0.924);  // the file's "45 degree" key
  const double a90 = 2.0 * std::atan2(0.707, 0.707);
  auto joint1 = [](double a, double x, double y) {
    const double dx = x - 0.5, dy = y - 1.0;
    return glm::dvec2(std::cos(a) * dx - std::sin(a) * dy, std::sin(a) * dx + std::cos(a) * dy + 1.0);
  };
  struct Case {
    double t, angle;
  };
  // Slerp between two rotations about z turns the angle linearly: at 0.75 s, halfway
  // from 45 to 90 degrees; at 1.25 s the two keys agree; at 3.5 s the sign is negative.
  const Case cases[] = {{0.0, 0.0}, {0.5, a45}, {0.75, 0.5 * (a45 + a90)}, {1.0, a90}, {1.25, a90}, {3.5, -a45}};
  for (const Case& c : cases) {
    INFO("t = " << c.t);
    Pose pose;
    evaluate_pose(m, 0, c.t * m.clips[0].fps, ClipEnd::clamp, pose);
    const std::vector<glm::vec3> p = skin(m, pose);
    for (const auto& [v, x] : {std::pair{8, 0.0}, std::pair{9, 1.0}}) {
      const glm::dvec2 e = joint1(c.angle, x, 2.0);
      CHECK(p[static_cast<std::size_t>(v)].x == Approx(e.x).margin(1e-5));
      CHECK(p[static_cast<std::size_t>(v)].y == Approx(e.y).margin(1e-5));
      CHECK(p[static_cast<std::size_t>(v)].z == Approx(0.0).margin(1e-6));
    }
    const glm::dvec2 half = 0.5 * glm::dvec2(-0.5, 1.0) + 0.5 * joint1(c.angle, 0.0, 1.0);
    CHECK(p[4].x == Approx(half.x).margin(1e-5));
    CHECK(p[4].y == Approx(half.y).margin(1e-5));
  }
  // At 1 s the top edge has turned a quarter: (-1, 0.5) and (-1, 1.5).
  Pose pose;
  evaluate_pose(m, 0, 1.0 * m.clips[0].fps, ClipEnd::clamp, pose);
  const std::vector<glm::vec3> p = skin(m, pose);
  CHECK(p[8].x == Approx(-1.0).margin(1e-3));
  CHECK(p[8].y == Approx(0.5).margin(1e-3));
  CHECK(p[9].x == Approx(-1.0).margin(1e-3));
  CHECK(p[9].y == Approx(1.5).margin(1e-3));
  // The middle edge, (0, 1)-(1, 1), half on each joint: (-0.25, 0.75)-(0.25, 1.25).
  CHECK(glm::length(p[5] - p[4]) == Approx(std::sqrt(0.5)).margin(1e-3));
  // Looping wraps at the clip's end (5.5 s): 6.5 s is 1 s.
  Pose wrapped;
  evaluate_pose(m, 0, 6.5 * m.clips[0].fps, ClipEnd::loop, wrapped);
  const std::vector<glm::vec3> q = skin(m, wrapped);
  CHECK(max_distance(p, q) < 1e-5f);
}

// Why simple_skin is held to no 10% bound: its strip, bent by up to 90 degrees
// about its middle with weights w1 = y / 2 on joint 1 (the rows y = 0, 0.5, ..., 2
// carry 0, 0.25, 0.5, 0.75, 1), shrinks under linear blending by the file's own
// numbers. Worked by hand (joint1() of the test above, each vertex
// (1 - w1) (v - (0.5, 0)) + w1 joint1(v)) at the 20 times the characters are
// sampled at: the mean change reaches 23.6% at 90 degrees (11.4% already at 45),
// and 12 of the 20 times are at 10% or more. The import gives the same values.
TEST_CASE("simple_skin's mean edge change is linear blending's, worked by hand: up to 24%", "[assimp]") {
  const Model m = import_with_assimp(model_path("glTF2/simple_skin/simple_skin.gltf"));
  const auto edges = unique_edges(m);
  REQUIRE(m.mesh.vertex_count() == 10);
  REQUIRE(edges.size() == 17);  // 5 across, 8 along, 4 diagonals
  const double a45 = 2.0 * std::atan2(0.383, 0.924), a90 = 2.0 * std::atan2(0.707, 0.707);
  const double keys[] = {0, a45, a90, a90, a45, 0, 0, -a45, -a90, -a90, -a45, 0};  // t = 0, 0.5, ..., 5.5 s
  // The file's vertex i at (i % 2, 0.5 (i / 2)), as in the tutorial.
  auto by_hand = [&](double angle) {
    std::vector<glm::dvec2> p;
    for (std::size_t i = 0; i < 10; ++i) {
      const glm::dvec2 v(static_cast<double>(i % 2), 0.5 * static_cast<double>(i / 2));
      const double w1 = v.y / 2.0, dx = v.x - 0.5, dy = v.y - 1.0;
      const glm::dvec2 on0(v.x - 0.5, v.y);
      const glm::dvec2 on1(std::cos(angle) * dx - std::sin(angle) * dy,
                           std::sin(angle) * dx + std::cos(angle) * dy + 1.0);
      p.push_back((1.0 - w1) * on0 + w1 * on1);
    }
    return p;
  };
  const std::vector<glm::dvec2> rest = by_hand(0.0);
  CHECK(mean_edge_change(edges, rest, by_hand(a45)) == Approx(0.1141).margin(1e-4));
  CHECK(mean_edge_change(edges, rest, by_hand(a90)) == Approx(0.2364).margin(1e-4));
  int at_least_10_percent = 0;
  double largest = 0.0;
  for (int k = 0; k < 20; ++k) {
    const double t = m.clips[0].duration() * (k + 0.5) / 20.0;
    const int key = std::min(static_cast<int>(t / 0.5), 10);
    const double angle = keys[key] + (keys[key + 1] - keys[key]) * (t - 0.5 * key) / 0.5;  // slerp about z
    Pose pose;
    evaluate_pose(m, 0, t * m.clips[0].fps, ClipEnd::clamp, pose);
    const double imported = mean_edge_change(edges, m.mesh.positions, skin(m, pose));
    const double hand = mean_edge_change(edges, rest, by_hand(angle));
    INFO("t = " << t << " s, " << angle * 180.0 / M_PI << " degrees");
    CHECK(imported == Approx(hand).margin(1e-4));
    at_least_10_percent += hand >= 0.0999;
    largest = std::max(largest, hand);
  }
  CHECK(m.clips[0].duration() == Approx(5.5));
  CHECK(at_least_10_percent == 12);
  CHECK(largest == Approx(0.2364).margin(1e-4));
}

TEST_CASE("anim_test.x: the two bones without a node are reported, not guessed", "[assimp]") {
  // The file's own notes (anim_test.txt): its mesh names four bones, its hierarchy
  // holds two of them.
  const Model m = import_with_assimp(model_path("X/anim_test.x"));
  CHECK(m.skeleton.names == std::vector<std::string>{"joint1", "joint2"});
  bool reported = false;
  for (const std::string& w : m.import_warnings)
    reported = reported || (w.find("joint3, joint4") != std::string::npos && w.find("2 bones") == 0);
  CHECK(reported);
  // The vertices weighted by those two alone (counted from the file here) are counted too.
  const Reference ref(model_path("X/anim_test.x"));
  const aiMesh* mesh = ref.scene->mMeshes[0];
  std::vector<float> by_nodes(mesh->mNumVertices, 0.0f);
  for (unsigned b = 0; b < mesh->mNumBones; ++b)
    if (ref.scene->mRootNode->FindNode(mesh->mBones[b]->mName))
      for (unsigned w = 0; w < mesh->mBones[b]->mNumWeights; ++w)
        by_nodes[mesh->mBones[b]->mWeights[w].mVertexId] += mesh->mBones[b]->mWeights[w].mWeight;
  const auto orphans = std::count(by_nodes.begin(), by_nodes.end(), 0.0f);
  CHECK(orphans == 20);
  bool counted = false;
  for (const std::string& w : m.import_warnings)
    counted = counted || w.find(std::to_string(orphans) + " vertices have no weight") == 0;
  CHECK(counted);
}

TEST_CASE("more than six influences keep the six largest, renormalized, and are counted", "[assimp]") {
  const Model m = import_with_assimp(write_chain_gltf(8));
  REQUIRE(m.joint_count() == 8);
  // Vertex 0: weights 1..8 on joints 0..7; kept: joints 7..2 with 8..3, over 33.
  float sum = 0.0f;
  for (int k = 0; k < kMaxInfluences; ++k) {
    const auto i = static_cast<std::size_t>(k);
    CHECK(m.weights.joints[i] == 7 - k);
    CHECK(m.weights.weights[i] == Approx((8.0 - k) / 33.0));
    sum += m.weights.weights[i];
  }
  CHECK(sum == Approx(1.0));
  CHECK(m.loaded_weight_sum_max == Approx(36.0));  // 1 + ... + 8 as the file gave them
  bool counted = false;
  for (const std::string& w : m.import_warnings) counted = counted || w.find("1 vertices had more than 6") == 0;
  CHECK(counted);
}

TEST_CASE("files assimp cannot use are refused with one line naming them", "[assimp]") {
  const auto& dir = scratch_dir();
  const std::string garbage = (dir / "garbage.fbx").string();
  std::ofstream(garbage) << "this is not an FBX file\n";
  for (const std::string& path : {garbage, model_path("FBX/box.fbx"), (dir / "missing.gltf").string()}) {
    INFO(path);
    try {
      import_with_assimp(path);
      FAIL("no error");
    } catch (const Error& e) {
      const std::string what = e.what();
      CHECK(what.rfind(path + ":", 0) == 0);
      CHECK(what.find('\n') == std::string::npos);
    }
  }
}

// The transform above the skeleton's root: folded into the root joint when its
// scale is uniform, the node kept as a joint otherwise; either way the bind pose
// and the clip follow assimp's own skinning of the file.
TEST_CASE("the transform above the skeleton is folded into its root or kept as a joint", "[assimp]") {
  struct Case {
    const char* tag;
    Wrapper wrapper;
    int joints;
  };
  const glm::quat turn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
  const Case cases[] = {{"-identity", {}, 3},
                        {"-uniform", {{1, 2, 3}, turn, glm::vec3(2.0f)}, 3},
                        {"-stretched", {{1, 2, 3}, turn, {1, 2, 3}}, 4}};
  for (const Case& c : cases) {
    INFO(c.tag);
    const std::string path = write_chain_gltf(3, c.wrapper, c.tag);
    const Model m = import_with_assimp(path);
    REQUIRE(m.joint_count() == c.joints);
    CHECK(m.skeleton.names[0] == (c.joints == 4 ? "wrapper" : "j0"));
    const Reference ref(path);
    const std::vector<glm::vec3> placed = ref.placed_mesh();
    CHECK(max_distance(m.mesh.positions, placed) <= 1e-5f);
    REQUIRE(m.clips.size() == 1);
    CHECK(m.clips[0].name == "wave");
    for (const double t : {0.0, 0.25, 0.5, 1.0}) {
      INFO("t = " << t);
      Pose pose;
      evaluate_pose(m, 0, t * m.clips[0].fps, ClipEnd::clamp, pose);
      const std::vector<glm::vec3> want = ref.skinned(0, t);
      CHECK(max_distance(skin(m, pose), want) <= 1e-5f * size_of(want));
    }
    // At 0 s the clip is the rest pose, which is the bind pose here: the mesh as placed.
    Pose rest;
    evaluate_pose(m, 0, 0.0, ClipEnd::clamp, rest);
    CHECK(max_distance(skin(m, rest), placed) <= 1e-5f * size_of(placed));
  }
}
