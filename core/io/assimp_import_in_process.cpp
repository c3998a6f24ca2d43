// assimp's read, in this process: what the helper skinlab-import runs
// (importer_child.cpp) and what the tests compare the isolated import with. Apart
// from assimp_import.cpp so that the programs that only start the helper link no assimp.
#include "core/io/assimp_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <new>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/error.hpp"

namespace skinlab {

namespace {

glm::mat4 to_glm(const aiMatrix4x4& m) {
  glm::mat4 g;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) g[c][r] = m[static_cast<unsigned>(r)][c];
  return g;
}
glm::vec3 to_glm(const aiVector3D& v) { return {v.x, v.y, v.z}; }
glm::quat to_glm(const aiQuaternion& q) { return glm::normalize(glm::quat(q.w, q.x, q.y, q.z)); }

// Translation, rotation and scale: the matrix T R S (assimp's node transforms).
struct Trs {
  glm::vec3 t{0.0f};
  glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 s{1.0f};
};

glm::mat4 compose(const Trs& d) {
  glm::mat4 m = glm::mat4_cast(d.r);
  m[0] *= d.s.x;
  m[1] *= d.s.y;
  m[2] *= d.s.z;
  m[3] = glm::vec4(d.t, 1.0f);
  return m;
}

// `exact` is false when the matrix is not T R S (shear, projection, zero scale).
struct Decomposed {
  Trs trs;
  bool exact = true;
};

Decomposed decompose(const glm::mat4& m) {
  Decomposed d;
  d.trs.t = glm::vec3(m[3]);
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  d.trs.s = {glm::length(c0), glm::length(c1), glm::length(c2)};
  if (!(d.trs.s.x > 0.0f && d.trs.s.y > 0.0f && d.trs.s.z > 0.0f)) {
    d.trs.s = glm::vec3(1.0f);
    d.exact = false;
    return d;
  }
  if (glm::determinant(glm::mat3(m)) < 0.0f) d.trs.s.x = -d.trs.s.x;  // a mirror, carried by x
  d.trs.r = glm::normalize(glm::quat_cast(glm::mat3(c0 / d.trs.s.x, c1 / d.trs.s.y, c2 / d.trs.s.z)));
  const glm::mat4 back = compose(d.trs);
  float err = 0.0f, size = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r) {
      err = std::max(err, std::fabs(back[c][r] - m[c][r]));
      size = std::max(size, std::fabs(m[c][r]));
    }
  d.exact = err <= 1e-4f * size && m[3][3] == 1.0f;
  return d;
}

bool near_one(const glm::vec3& s) {
  return std::fabs(s.x - 1.0f) <= 1e-5f && std::fabs(s.y - 1.0f) <= 1e-5f && std::fabs(s.z - 1.0f) <= 1e-5f;
}

// The scene's nodes flattened depth-first (parents before children).
struct Nodes {
  std::vector<const aiNode*> node;
  std::vector<int> parent;
  std::vector<glm::mat4> world;
  std::unordered_map<std::string, std::vector<int>> by_name;  // every node of each name, depth-first
  std::unordered_map<const aiNode*, int> index;               // by identity
};

Nodes flatten(const aiNode* root) {
  Nodes n;
  std::vector<std::pair<const aiNode*, int>> stack{{root, -1}};
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    const int i = static_cast<int>(n.node.size());
    n.node.push_back(node);
    n.parent.push_back(parent);
    const glm::mat4 local = to_glm(node->mTransformation);
    n.world.push_back(parent < 0 ? local : n.world[static_cast<std::size_t>(parent)] * local);
    n.by_name[node->mName.C_Str()].push_back(i);
    n.index.emplace(node, i);
    for (unsigned c = node->mNumChildren; c-- > 0;) stack.push_back({node->mChildren[c], i});
  }
  return n;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

class Importer {
 public:
  Importer(const std::string& path, const aiScene& scene)
      : path_(path), scene_(scene), nodes_(flatten(scene.mRootNode)) {}

  Model run() {
    model_.name = path_;
    bind_bones();
    choose_skeleton();
    rest_pose();
    import_meshes();
    finish_bind_pose();
    import_clips();
    model_.has_scale = has_scale_;
    if (auto error = validate(model_)) throw Error(path_ + ": " + *error);
    return std::move(model_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw Error(path_ + ": " + message); }
  void warn(const std::string& message) { model_.import_warnings.push_back(message); }

  const std::vector<int>& nodes_named(const aiString& name) const {
    static const std::vector<int> none;
    const auto it = nodes_.by_name.find(name.C_Str());
    return it == nodes_.by_name.end() ? none : it->second;
  }
  // The node a bone moves with (bind_bones chose it), -1 when none.
  int node_of(const aiBone& bone) const {
    const auto it = bone_node_.find(&bone);
    return it == bone_node_.end() ? -1 : it->second;
  }
  // The node an animation channel drives: channels name nodes, so among nodes of one
  // name the one a bone moves with (a mesh and a bone may share a name).
  int channel_node(const aiString& name) const {
    const std::vector<int>& candidates = nodes_named(name);
    for (const int i : candidates)
      if (bone_nodes_.count(i)) return i;
    return candidates.empty() ? -1 : candidates.front();
  }
  std::string node_path(int i) const {
    std::string path = nodes_.node[static_cast<std::size_t>(i)]->mName.C_Str();
    for (int k = nodes_.parent[static_cast<std::size_t>(i)]; k >= 0; k = nodes_.parent[static_cast<std::size_t>(k)])
      path = std::string(nodes_.node[static_cast<std::size_t>(k)]->mName.C_Str()) + "/" + path;
    return path;
  }

  // Each bone's node by identity: assimp's armature data (aiBone::mNode) where the
  // format gives it, else the node of the bone's name. Where several nodes share that
  // name (Blender lets a mesh and a bone both be "Head"), the one whose world transform
  // times the bone's offset agrees best with where the mesh's other bones (or its own
  // node) put it in the bind pose; a collision is always reported.
  void bind_bones() {
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) {
      const aiMesh& am = *scene_.mMeshes[m];
      std::vector<const aiBone*> ambiguous;
      std::optional<glm::mat4> agreed;  // world(bone) * offset of the mesh's unambiguous bones
      for (unsigned b = 0; b < am.mNumBones; ++b) {
        const aiBone& bone = *am.mBones[b];
        int node = -1;
        if (bone.mNode) {
          const auto it = nodes_.index.find(bone.mNode);
          if (it != nodes_.index.end()) node = it->second;
        }
        const std::vector<int>& named = nodes_named(bone.mName);
        if (node < 0 && named.size() > 1) {
          ambiguous.push_back(&bone);
          continue;
        }
        if (node < 0 && named.size() == 1) node = named.front();
        if (node < 0) continue;
        bind(bone, node, named, "by assimp's armature data");
        if (!agreed) agreed = nodes_.world[static_cast<std::size_t>(node)] * to_glm(bone.mOffsetMatrix);
      }
      for (const aiBone* bone : ambiguous) {
        const glm::mat4 target = agreed ? *agreed : mesh_node_world(m);
        const std::vector<int>& named = nodes_named(bone->mName);
        int best = named.front();
        float best_err = INFINITY;
        for (const int c : named) {
          const float err =
              matrix_distance(nodes_.world[static_cast<std::size_t>(c)] * to_glm(bone->mOffsetMatrix), target);
          if (err < best_err) best_err = err, best = c;
        }
        bind(*bone, best, named, "by its bind pose");
      }
    }
  }
  void bind(const aiBone& bone, int node, const std::vector<int>& named, const char* how) {
    bone_node_[&bone] = node;
    bone_nodes_.insert(node);
    if (named.size() < 2 || !collisions_.insert(bone.mName.C_Str()).second) return;
    std::vector<std::string> candidates;
    for (const int c : named)
      candidates.push_back(node_path(c) + (nodes_.node[static_cast<std::size_t>(c)]->mNumMeshes ? " (a mesh)" : ""));
    warn("bone '" + std::string(bone.mName.C_Str()) + "' shares its name with " + std::to_string(named.size() - 1) +
         " other node" + (named.size() > 2 ? "s" : "") + " (" + join(candidates) + "): bound to " + node_path(node) +
         " " + how);
  }
  glm::mat4 mesh_node_world(unsigned mesh) const {
    for (std::size_t i = 0; i < nodes_.node.size(); ++i)
      for (unsigned k = 0; k < nodes_.node[i]->mNumMeshes; ++k)
        if (nodes_.node[i]->mMeshes[k] == mesh) return nodes_.world[i];
    return glm::mat4(1.0f);
  }
  static float matrix_distance(const glm::mat4& a, const glm::mat4& b) {
    float err = 0.0f;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) err = std::max(err, std::fabs(a[c][r] - b[c][r]));
    return err;
  }
  int depth(int i) const {
    int d = 0;
    for (; nodes_.parent[static_cast<std::size_t>(i)] >= 0; i = nodes_.parent[static_cast<std::size_t>(i)]) ++d;
    return d;
  }
  int common_ancestor(int a, int b) const {
    int da = depth(a), db = depth(b);
    for (; da > db; --da) a = nodes_.parent[static_cast<std::size_t>(a)];
    for (; db > da; --db) b = nodes_.parent[static_cast<std::size_t>(b)];
    while (a != b) {
      a = nodes_.parent[static_cast<std::size_t>(a)];
      b = nodes_.parent[static_cast<std::size_t>(b)];
    }
    return a;
  }
  // A transform that can be folded into the root joint's T R S: a uniform positive scale.
  static bool foldable(const glm::mat4& m) {
    const Decomposed d = decompose(m);
    const glm::vec3 s = d.trs.s;
    return d.exact && s.x > 0.0f && std::fabs(s.y - s.x) <= 1e-5f * s.x && std::fabs(s.z - s.x) <= 1e-5f * s.x;
  }

  void choose_skeleton() {
    const std::size_t n = nodes_.node.size();
    std::vector<char> included(n, 0), animated(n, 0);
    int lca = -1;
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m)
      for (unsigned b = 0; b < scene_.mMeshes[m]->mNumBones; ++b) {
        const int i = node_of(*scene_.mMeshes[m]->mBones[b]);
        if (i < 0) continue;  // reported with its weights
        lca = lca < 0 ? i : common_ancestor(lca, i);
        for (int k = i; k >= 0 && !included[static_cast<std::size_t>(k)];
             k = nodes_.parent[static_cast<std::size_t>(k)])
          included[static_cast<std::size_t>(k)] = 1;
      }
    if (lca < 0) fail("no bones (a skinned model needs a mesh with bone weights on nodes of its hierarchy)");
    // Marked up to the scene root above: keep only the lowest common ancestor and below.
    for (int k = nodes_.parent[static_cast<std::size_t>(lca)]; k >= 0; k = nodes_.parent[static_cast<std::size_t>(k)])
      included[static_cast<std::size_t>(k)] = 0;
    for (unsigned a = 0; a < scene_.mNumAnimations; ++a)
      for (unsigned c = 0; c < scene_.mAnimations[a]->mNumChannels; ++c) {
        const int i = channel_node(scene_.mAnimations[a]->mChannels[c]->mNodeName);
        if (i >= 0) animated[static_cast<std::size_t>(i)] = 1;
      }
    auto animated_above = [&](int r) {
      for (int k = nodes_.parent[static_cast<std::size_t>(r)]; k >= 0; k = nodes_.parent[static_cast<std::size_t>(k)])
        if (animated[static_cast<std::size_t>(k)]) return true;
      return false;
    };
    root_node_ = lca;
    while (nodes_.parent[static_cast<std::size_t>(root_node_)] >= 0 &&
           (animated_above(root_node_) ||
            !foldable(nodes_.world[static_cast<std::size_t>(nodes_.parent[static_cast<std::size_t>(root_node_)])]))) {
      root_node_ = nodes_.parent[static_cast<std::size_t>(root_node_)];
      included[static_cast<std::size_t>(root_node_)] = 1;
    }
    const int above = nodes_.parent[static_cast<std::size_t>(root_node_)];
    if (above >= 0) fold_ = decompose(nodes_.world[static_cast<std::size_t>(above)]).trs;

    // The joints' order: the file's own numbering of its bones, as its meshes list
    // them (a glTF skin's joints: what `convert` writes in the model's order, so a
    // round trip keeps every joint's index), each joint after its parent, and the
    // skeleton's nodes that are no bone in depth-first order where they fall.
    joint_of_node_.assign(n, -1);
    const auto place = [&](int i) {
      std::vector<int> chain;  // i and its ancestors not yet placed, up to the root joint
      for (int k = i;
           k >= 0 && included[static_cast<std::size_t>(k)] && joint_of_node_[static_cast<std::size_t>(k)] < 0;
           k = nodes_.parent[static_cast<std::size_t>(k)])
        chain.push_back(k);
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) add_joint(*it);
    };
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m)
      for (unsigned b = 0; b < scene_.mMeshes[m]->mNumBones; ++b)
        if (const int i = node_of(*scene_.mMeshes[m]->mBones[b]); i >= 0) place(i);
    for (std::size_t i = 0; i < n; ++i) place(static_cast<int>(i));
  }
  void add_joint(int i) {
    const auto k = static_cast<std::size_t>(i);
    joint_of_node_[k] = static_cast<int>(joint_node_.size());
    joint_node_.push_back(i);
    model_.skeleton.parents.push_back(i == root_node_ ? -1
                                                      : joint_of_node_[static_cast<std::size_t>(nodes_.parent[k])]);
    model_.skeleton.names.push_back(nodes_.node[k]->mName.C_Str());
  }

  // The root joint's local transform with the ancestors' world transform folded in:
  // P T R S = T(tp + s Rp t) (Rp R) (s S) for P = T(tp) Rp s.
  glm::vec3 fold_translation(const glm::vec3& t) const { return fold_.t + fold_.s.x * (fold_.r * t); }
  glm::quat fold_rotation(const glm::quat& r) const { return glm::normalize(fold_.r * r); }
  glm::vec3 fold_scale(const glm::vec3& s) const { return fold_.s.x * s; }

  void rest_pose() {
    const std::size_t joints = joint_node_.size();
    rest_.resize(joints);
    rest_world_.resize(joints);
    std::vector<std::string> sheared;
    for (std::size_t j = 0; j < joints; ++j) {
      const aiNode* node = nodes_.node[static_cast<std::size_t>(joint_node_[j])];
      const Decomposed d = decompose(to_glm(node->mTransformation));
      if (!d.exact) sheared.push_back(node->mName.C_Str());
      rest_[j] = d.trs;
      const int p = model_.skeleton.parents[j];
      if (p < 0) rest_[j] = {fold_translation(d.trs.t), fold_rotation(d.trs.r), fold_scale(d.trs.s)};
      if (!near_one(rest_[j].s)) has_scale_ = true;
      const glm::mat4 local = compose(rest_[j]);
      rest_world_[j] = p < 0 ? local : rest_world_[static_cast<std::size_t>(p)] * local;
    }
    if (!sheared.empty())
      warn(std::to_string(sheared.size()) + " joint transforms are not translation-rotation-scale (shear); " +
           "taken as their closest T R S: " + join(sheared));
  }

  // The joint whose motion a vertex of the mesh placed by `node` follows when it has no weight.
  int rigid_joint(int node) const {
    for (int k = node; k >= 0; k = nodes_.parent[static_cast<std::size_t>(k)])
      if (joint_of_node_[static_cast<std::size_t>(k)] >= 0) return joint_of_node_[static_cast<std::size_t>(k)];
    return 0;
  }

  // The model's copy of an embedded texture, once per name.
  int embedded_texture(const std::string& name, const aiTexture& t) {
    for (std::size_t i = 0; i < model_.embedded_textures.size(); ++i)
      if (model_.embedded_textures[i].name == name) return static_cast<int>(i);
    EmbeddedTexture e;
    e.name = name;
    if (t.mHeight == 0) {  // an encoded image of mWidth bytes
      const auto* bytes = reinterpret_cast<const unsigned char*>(t.pcData);
      e.data.assign(bytes, bytes + t.mWidth);
    } else {  // raw texels, b g r a each
      e.width = static_cast<int>(t.mWidth);
      e.height = static_cast<int>(t.mHeight);
      e.data.reserve(static_cast<std::size_t>(t.mWidth) * t.mHeight * 4);
      for (std::size_t i = 0; i < static_cast<std::size_t>(t.mWidth) * t.mHeight; ++i)
        e.data.insert(e.data.end(), {t.pcData[i].r, t.pcData[i].g, t.pcData[i].b, t.pcData[i].a});
    }
    model_.embedded_textures.push_back(std::move(e));
    return static_cast<int>(model_.embedded_textures.size() - 1);
  }

  void material(unsigned index, Submesh& sub) {
    if (index >= scene_.mNumMaterials) return;
    const aiMaterial& mat = *scene_.mMaterials[index];
    aiColor4D c;
    if (mat.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS || mat.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS)
      sub.base_color = {c.r, c.g, c.b, c.a};
    aiString tex;
    if (mat.GetTexture(aiTextureType_DIFFUSE, 0, &tex) != AI_SUCCESS &&
        mat.GetTexture(aiTextureType_BASE_COLOR, 0, &tex) != AI_SUCCESS)
      return;
    std::string name = tex.C_Str();
    if (name.empty()) return;
    // Inside the file ("*N", or an FBX's embedded media by its file name): kept as it is.
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(name.c_str())) {
      sub.embedded_texture = embedded_texture(name, *embedded);
      return;
    }
    if (name[0] == '*') {
      warn("mesh '" + sub.name + "': embedded texture " + name + " is not in the file");
      return;
    }
    std::replace(name.begin(), name.end(), '\\', '/');
    namespace fs = std::filesystem;
    const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : fs::path(path_).parent_path() / name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) sub.texture_path = p.string();
    else warn("mesh '" + sub.name + "': texture " + p.string() + " not found");
  }

  static bool close(const glm::mat4& a, const glm::mat4& b) {
    float err = 0.0f, size = 1.0f;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) {
        err = std::max(err, std::fabs(a[c][r] - b[c][r]));
        size = std::max(size, std::fabs(a[c][r]));
      }
    return err <= 1e-3f * size;
  }

  // Where the mesh placed by `node` lies in the scene. A skinned mesh lies where its
  // skin puts it in the scene's rest pose, world(bone) * offset, which is usually its
  // node's world transform; some formats' skins leave that transform out (glTF by its
  // specification, DirectX .x as Direct3D did): when every bone agrees on another
  // placement, that one is used. When the bones disagree (the rest pose is not the
  // bind pose), the node's transform.
  glm::mat4 placement(const aiMesh& am, int node) {
    const glm::mat4 world = node < 0 ? glm::mat4(1.0f) : nodes_.world[static_cast<std::size_t>(node)];
    bool agree = true, have = false;
    glm::mat4 first(1.0f);
    for (unsigned b = 0; b < am.mNumBones && agree; ++b) {
      const int i = node_of(*am.mBones[b]);
      if (i < 0) continue;
      const glm::mat4 skin = nodes_.world[static_cast<std::size_t>(i)] * to_glm(am.mBones[b]->mOffsetMatrix);
      if (!have) first = skin;
      agree = close(skin, first);
      have = true;
    }
    if (!have || !agree || close(first, world)) return world;
    placed_by_skin_.push_back(am.mName.C_Str());
    return first;
  }

  void import_meshes() {
    // The nodes that place each mesh, in depth-first order.
    std::vector<std::vector<int>> placed(scene_.mNumMeshes);
    for (std::size_t i = 0; i < nodes_.node.size(); ++i)
      for (unsigned k = 0; k < nodes_.node[i]->mNumMeshes; ++k)
        if (nodes_.node[i]->mMeshes[k] < scene_.mNumMeshes)
          placed[nodes_.node[i]->mMeshes[k]].push_back(static_cast<int>(i));
    bool any_uvs = false;
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) any_uvs = any_uvs || scene_.mMeshes[m]->HasTextureCoords(0);

    inverse_bind_.assign(joint_node_.size(), glm::mat4(1.0f));
    has_inverse_bind_.assign(joint_node_.size(), 0);
    std::vector<std::string> missing, mismatched;
    std::size_t skipped_primitives = 0;
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) {
      const aiMesh& am = *scene_.mMeshes[m];
      std::vector<int> instances = placed[m];
      if (instances.empty()) instances.push_back(-1);
      for (const int node : instances) append_instance(am, node, any_uvs, skipped_primitives, missing, mismatched);
    }
    if (model_.mesh.positions.empty()) fail("no mesh vertices");
    if (skipped_primitives)
      warn(std::to_string(skipped_primitives) + " point or line primitives left out (only triangles are drawn)");
    if (!missing.empty())
      warn(std::to_string(missing.size()) + " bones name no node of the hierarchy, so nothing can move them; " +
           "their weights were left out: " + join(missing));
    if (!placed_by_skin_.empty())
      warn(
          "meshes placed by their skin in the rest pose, not by their node's transform (which the skin leaves "
          "out): " +
          join(placed_by_skin_));
    if (!mismatched.empty())
      warn("bones whose inverse bind matrix differs from one mesh to another (the first mesh's is used): " +
           join(mismatched));
    finish_weights();
  }

  // One placement of mesh `am` (by `node`, -1 for none) appended to the model as a
  // submesh: its vertices, triangles (the faces that are not are counted in
  // skipped_primitives) and weights.
  void append_instance(const aiMesh& am, int node, bool any_uvs, std::size_t& skipped_primitives,
                       std::vector<std::string>& missing, std::vector<std::string>& mismatched) {
    Mesh& mesh = model_.mesh;
    const glm::mat4 world = placement(am, node);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    Submesh sub;
    sub.name = am.mName.C_Str();
    sub.first_vertex = static_cast<std::uint32_t>(mesh.positions.size());
    sub.vertex_count = am.mNumVertices;
    sub.first_index = static_cast<std::uint32_t>(mesh.indices.size());
    material(am.mMaterialIndex, sub);
    const std::uint32_t base = sub.first_vertex;
    for (unsigned v = 0; v < am.mNumVertices; ++v) {
      mesh.positions.push_back(glm::vec3(world * glm::vec4(to_glm(am.mVertices[v]), 1.0f)));
      if (am.HasNormals()) {
        const glm::vec3 n = normal_matrix * to_glm(am.mNormals[v]);
        const float len = glm::length(n);
        mesh.normals.push_back(len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f));
      }
      if (any_uvs)
        mesh.uvs.push_back(am.HasTextureCoords(0) ? glm::vec2(am.mTextureCoords[0][v].x, am.mTextureCoords[0][v].y)
                                                  : glm::vec2(0.0f));
    }
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      const aiFace& face = am.mFaces[f];
      if (face.mNumIndices != 3) {
        ++skipped_primitives;
        continue;
      }
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
    sub.index_count = static_cast<std::uint32_t>(mesh.indices.size()) - sub.first_index;
    if (!am.HasNormals()) {  // area-weighted normals of this mesh's own triangles
      const std::vector<glm::vec3> local(mesh.positions.begin() + base, mesh.positions.end());
      std::vector<std::uint32_t> tris(mesh.indices.begin() + sub.first_index, mesh.indices.end());
      for (std::uint32_t& i : tris) i -= base;
      const std::vector<glm::vec3> n = compute_vertex_normals(local, tris);
      mesh.normals.insert(mesh.normals.end(), n.begin(), n.end());
    }
    read_weights(am, node, world, base, missing, mismatched);
    model_.submeshes.push_back(std::move(sub));
  }

  void read_weights(const aiMesh& am, int node, const glm::mat4& world, std::uint32_t base,
                    std::vector<std::string>& missing, std::vector<std::string>& mismatched) {
    influences_.resize(model_.mesh.positions.size());
    rigid_joint_.resize(model_.mesh.positions.size(), rigid_joint(node));
    const glm::mat4 to_mesh = glm::inverse(world);
    for (unsigned b = 0; b < am.mNumBones; ++b) {
      const aiBone& bone = *am.mBones[b];
      const int i = node_of(bone);
      if (i < 0) {
        if (std::find(missing.begin(), missing.end(), bone.mName.C_Str()) == missing.end())
          missing.push_back(bone.mName.C_Str());
        continue;
      }
      const auto j = static_cast<std::size_t>(joint_of_node_[static_cast<std::size_t>(i)]);
      const glm::mat4 ib = to_glm(bone.mOffsetMatrix) * to_mesh;
      if (!has_inverse_bind_[j]) {
        inverse_bind_[j] = ib;
        has_inverse_bind_[j] = 1;
      } else {
        float err = 0.0f, size = 0.0f;
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) {
            err = std::max(err, std::fabs(ib[c][r] - inverse_bind_[j][c][r]));
            size = std::max(size, std::fabs(ib[c][r]));
          }
        if (err > 1e-4f * size &&
            std::find(mismatched.begin(), mismatched.end(), bone.mName.C_Str()) == mismatched.end())
          mismatched.push_back(bone.mName.C_Str());
      }
      for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        const aiVertexWeight& vw = bone.mWeights[w];
        if (vw.mVertexId >= am.mNumVertices)
          fail("bone '" + std::string(bone.mName.C_Str()) + "' weights vertex " + std::to_string(vw.mVertexId) +
               " of mesh '" + am.mName.C_Str() + "', which has " + std::to_string(am.mNumVertices));
        if (!std::isfinite(vw.mWeight) || vw.mWeight < 0.0f)
          fail("bone '" + std::string(bone.mName.C_Str()) + "' gives vertex " + std::to_string(vw.mVertexId) +
               " of mesh '" + am.mName.C_Str() + "' the weight " + std::to_string(vw.mWeight));
        if (vw.mWeight == 0.0f) continue;
        auto& list = influences_[base + vw.mVertexId];
        const int joint = static_cast<int>(j);
        auto same = std::find_if(list.begin(), list.end(), [&](const auto& p) { return p.first == joint; });
        if (same != list.end()) same->second += vw.mWeight;
        else list.push_back({joint, vw.mWeight});
      }
    }
  }

  void finish_weights() {
    const std::size_t n = model_.mesh.positions.size();
    SkinWeights& w = model_.weights;
    w.resize(n);
    std::size_t truncated = 0, unweighted = 0;
    float sum_min = INFINITY, sum_max = -INFINITY;
    for (std::size_t v = 0; v < n; ++v) {
      auto& list = influences_[v];
      std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      float loaded = 0.0f;
      for (const auto& p : list) loaded += p.second;
      sum_min = std::min(sum_min, loaded);
      sum_max = std::max(sum_max, loaded);
      if (list.size() > static_cast<std::size_t>(kMaxInfluences)) {
        list.resize(kMaxInfluences);
        ++truncated;
      }
      float kept = 0.0f;
      for (const auto& p : list) kept += p.second;
      if (!(kept > 0.0f)) {
        ++unweighted;
        w.set(v, 0, rigid_joint_[v], 1.0f);
        continue;
      }
      for (std::size_t k = 0; k < list.size(); ++k) w.set(v, static_cast<int>(k), list[k].first, list[k].second / kept);
    }
    model_.loaded_weight_sum_min = sum_min;
    model_.loaded_weight_sum_max = sum_max;
    if (truncated)
      warn(std::to_string(truncated) + " vertices had more than " + std::to_string(kMaxInfluences) +
           " influences: the " + std::to_string(kMaxInfluences) + " largest were kept, renormalized");
    if (unweighted)
      warn(std::to_string(unweighted) +
           " vertices have no weight: bound rigidly to their mesh node's joint (or its nearest ancestor in the "
           "skeleton, else the root)");
  }

  void finish_bind_pose() {
    const std::size_t joints = joint_node_.size();
    model_.inverse_bind.resize(joints);
    model_.bind_global.resize(joints);
    for (std::size_t j = 0; j < joints; ++j) {
      const glm::mat4 ib = has_inverse_bind_[j] ? inverse_bind_[j] : glm::inverse(rest_world_[j]);
      const float det = glm::determinant(glm::mat3(ib));
      if (!std::isfinite(det) || std::fabs(det) < 1e-30f)
        fail("joint '" + model_.skeleton.names[j] + "' has a singular inverse bind matrix");
      model_.inverse_bind[j] = ib;
      const Decomposed bind = decompose(glm::inverse(ib));
      model_.bind_global[j] = {bind.trs.r, bind.trs.t};
      if (!near_one(bind.trs.s)) has_scale_ = true;
    }
  }

  template <class T, class Key, class Convert>
  Keyframes<T> keys(const Key* k, unsigned count, double ticks_per_second, T rest, Convert convert,
                    const std::string& where) const {
    Keyframes<T> out;
    if (count == 0) {
      out.times.push_back(0.0f);
      out.values.push_back(rest);
      return out;
    }
    out.times.reserve(count);
    out.values.reserve(count);
    for (unsigned i = 0; i < count; ++i) {
      const auto t = static_cast<float>(k[i].mTime / ticks_per_second);
      if (!std::isfinite(t) || (!out.times.empty() && t < out.times.back()))
        fail(where + ": key " + std::to_string(i) + " at " + std::to_string(k[i].mTime) + " ticks is out of order");
      out.times.push_back(t);
      out.values.push_back(convert(k[i].mValue));
    }
    return out;
  }

  void import_clips() {
    const std::size_t joints = joint_node_.size();
    std::vector<int> ignored_mesh_channels;
    for (unsigned a = 0; a < scene_.mNumAnimations; ++a) {
      const aiAnimation& anim = *scene_.mAnimations[a];
      Clip clip;
      clip.name = anim.mName.length ? anim.mName.C_Str() : "animation " + std::to_string(a);
      if (model_.find_clip(clip.name) >= 0) clip.name += " (" + std::to_string(a) + ")";
      const double tps = anim.mTicksPerSecond > 0.0 ? anim.mTicksPerSecond : 25.0;
      clip.fps = (tps >= 1.0 && tps <= 120.0 && std::floor(tps) == tps) ? static_cast<float>(tps) : 30.0f;
      clip.joint_count = static_cast<int>(joints);
      clip.tracks.resize(joints);
      std::vector<const aiNodeAnim*> channel(joints, nullptr);
      for (unsigned c = 0; c < anim.mNumChannels; ++c) {
        const int i = channel_node(anim.mChannels[c]->mNodeName);
        if (i < 0) continue;
        const int j = joint_of_node_[static_cast<std::size_t>(i)];
        if (j >= 0 && !channel[static_cast<std::size_t>(j)]) channel[static_cast<std::size_t>(j)] = anim.mChannels[c];
      }
      float last_key = 0.0f;
      for (std::size_t j = 0; j < joints; ++j) {
        const aiNodeAnim* ch = channel[j];
        JointTrack& track = clip.tracks[j];
        const bool root = model_.skeleton.parents[j] < 0;
        // Channel values are the node's own local transform: the root's is folded as its rest is.
        const std::string where = "animation '" + clip.name + "', joint '" + model_.skeleton.names[j] + "'";
        auto tr = [&](const aiVector3D& v) { return root ? fold_translation(to_glm(v)) : to_glm(v); };
        auto ro = [&](const aiQuaternion& q) { return root ? fold_rotation(to_glm(q)) : to_glm(q); };
        auto sc = [&](const aiVector3D& v) { return root ? fold_scale(to_glm(v)) : to_glm(v); };
        track.translation =
            keys(ch ? ch->mPositionKeys : nullptr, ch ? ch->mNumPositionKeys : 0u, tps, rest_[j].t, tr, where);
        track.rotation =
            keys(ch ? ch->mRotationKeys : nullptr, ch ? ch->mNumRotationKeys : 0u, tps, rest_[j].r, ro, where);
        track.scale = keys(ch ? ch->mScalingKeys : nullptr, ch ? ch->mNumScalingKeys : 0u, tps, rest_[j].s, sc, where);
        for (const glm::vec3& s : track.scale.values)
          if (!near_one(s)) has_scale_ = true;
        last_key =
            std::max({last_key, track.translation.times.back(), track.rotation.times.back(), track.scale.times.back()});
      }
      clip.track_duration = anim.mDuration > 0.0 ? static_cast<float>(anim.mDuration / tps) : last_key;
      if (anim.mNumMeshChannels + anim.mNumMorphMeshChannels > 0)
        warn("animation '" + clip.name + "': " + std::to_string(anim.mNumMeshChannels + anim.mNumMorphMeshChannels) +
             " mesh or morph channels ignored (only skeletal animation is played)");
      model_.clips.push_back(std::move(clip));
    }
  }

  std::string path_;
  const aiScene& scene_;
  Nodes nodes_;
  Model model_;
  int root_node_ = -1;
  Trs fold_;                        // the world transform above the root joint
  std::vector<int> joint_of_node_;  // -1 for nodes outside the skeleton
  std::vector<int> joint_node_;     // the node of each joint
  std::vector<Trs> rest_;           // each joint's rest local transform
  std::vector<glm::mat4> rest_world_;
  std::vector<glm::mat4> inverse_bind_;
  std::vector<char> has_inverse_bind_;
  std::vector<std::vector<std::pair<int, float>>> influences_;  // per vertex, before the cut to six
  std::vector<int> rigid_joint_;                                // per vertex, for vertices without weight
  std::vector<std::string> placed_by_skin_;                     // meshes placed by placement()'s second rule
  std::unordered_map<const aiBone*, int> bone_node_;            // bind_bones' choice for each bone
  std::unordered_set<int> bone_nodes_;                          // the nodes some bone moves with
  std::unordered_set<std::string> collisions_;                  // bone names already reported
  bool has_scale_ = false;
};

}  // namespace

namespace {

// assimp's message as one printable line of at most 200 characters.
std::string one_line(const std::string& message) {
  std::string s;
  for (const char c : message) {
    if (s.size() >= 200) {
      s += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    s += u >= 0x20 && u < 0x7f ? c : ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// assimp's progress, as a percentage of its read (its file read, then its
// post-processing steps), to the caller's callback.
class CallbackProgress : public Assimp::ProgressHandler {
 public:
  explicit CallbackProgress(ImportProgress report) : report_(std::move(report)) {}
  bool Update(float share) override {
    if (share >= 0.0f) report_(static_cast<int>(100.0f * std::min(share, 1.0f)));
    return true;  // never abort the read
  }

 private:
  ImportProgress report_;
};

}  // namespace

Model import_with_assimp_in_process(const std::string& path, const ImportProgress& progress) {
  Assimp::Importer importer;
  // The importer deletes its handler (assimp 5.2's ~Importer): given on the heap.
  if (progress) importer.SetProgressHandler(new CallbackProgress(progress));
  // One node per FBX transform rather than a chain of pivot helpers.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  // Triangulation only splits faces; no step that joins or reorders vertices. The armature
  // data gives each bone its node by identity (aiBone::mNode).
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_ValidateDataStructure | aiProcess_PopulateArmatureData);
  if (!scene) {
    const std::string why = importer.GetErrorString();
    if (why.find("bad_alloc") != std::string::npos) throw std::bad_alloc();  // the memory limit, in the child
    throw Error(path + ": assimp cannot read it: " + one_line(why));
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    throw Error(path + ": assimp read it only in part (no complete scene)");
  return Importer(path, *scene).run();
}

}  // namespace skinlab
