#include "core/io/gltf_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "core/error.hpp"
#include "core/io/atomic_write.hpp"
#include "core/io/read_file.hpp"

extern "C" {
// libstb's PNG writer, for an embedded texture that arrives as raw texels.
int stbi_write_png_to_func(void (*func)(void* context, void* data, int size), void* context, int w, int h, int comp,
                           const void* data, int stride_in_bytes);
}

namespace skinlab {

namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// The glTF document being built: one buffer that every accessor's data is appended to.
class Document {
 public:
  Document() {
    gltf_.asset.version = "2.0";
    gltf_.asset.generator = "skinlab";
    gltf_.buffers.emplace_back();
  }

  int view(const void* data, std::size_t bytes, int target = 0) {
    std::vector<unsigned char>& b = gltf_.buffers[0].data;
    b.resize((b.size() + 3) / 4 * 4, 0);  // every view starts 4-byte aligned
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = b.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    b.insert(b.end(), p, p + bytes);
    gltf_.bufferViews.push_back(v);
    return static_cast<int>(gltf_.bufferViews.size() - 1);
  }

  // An accessor of `count` elements of `type` (TINYGLTF_TYPE_*) over `values`.
  template <class T>
  int accessor(const std::vector<T>& values, int component, int type, std::size_t count, int target = 0) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(T), target);
    a.componentType = component;
    a.type = type;
    a.count = count;
    gltf_.accessors.push_back(a);
    return static_cast<int>(gltf_.accessors.size() - 1);
  }

  // Float vectors of `n` components with the min and max glTF asks of POSITION and
  // of animation inputs.
  int floats(const std::vector<float>& values, int n, int type, bool bounds) {
    const int index = accessor(values, kFloat, type, values.size() / static_cast<std::size_t>(n));
    if (bounds && !values.empty()) {
      tinygltf::Accessor& a = gltf_.accessors[static_cast<std::size_t>(index)];
      a.minValues.assign(static_cast<std::size_t>(n), INFINITY);
      a.maxValues.assign(static_cast<std::size_t>(n), -INFINITY);
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(n);
        a.minValues[c] = std::min(a.minValues[c], double(values[i]));
        a.maxValues[c] = std::max(a.maxValues[c], double(values[i]));
      }
    }
    return index;
  }

  tinygltf::Model& gltf() { return gltf_; }

 private:
  tinygltf::Model gltf_;
};

std::vector<unsigned char> read_bytes(const std::string& path) {
  const std::string bytes = read_file(path, "texture");
  return {bytes.begin(), bytes.end()};
}

const char* image_mime_type(const std::vector<unsigned char>& b) {
  if (b.size() >= 8 && std::memcmp(b.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
  return nullptr;
}

std::vector<unsigned char> encode_png(const EmbeddedTexture& t) {
  std::vector<unsigned char> out;
  auto append = [](void* context, void* data, int size) {
    auto* o = static_cast<std::vector<unsigned char>*>(context);
    const auto* p = static_cast<const unsigned char*>(data);
    o->insert(o->end(), p, p + size);
  };
  if (!stbi_write_png_to_func(append, &out, t.width, t.height, 4, t.data.data(), t.width * 4))
    throw Error("embedded texture " + t.name + ": cannot encode it as PNG");
  return out;
}

// A joint's transform split into glTF's translation, rotation and scale.
struct Trs {
  glm::vec3 t{0.0f};
  glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 s{1.0f};
};

Trs decompose(const glm::mat4& m) {
  Trs d;
  d.t = glm::vec3(m[3]);
  d.s = {glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))};
  if (glm::determinant(glm::mat3(m)) < 0.0f) d.s.x = -d.s.x;
  d.r = glm::normalize(
      glm::quat_cast(glm::mat3(glm::vec3(m[0]) / d.s.x, glm::vec3(m[1]) / d.s.y, glm::vec3(m[2]) / d.s.z)));
  return d;
}

std::vector<double> to_doubles(const glm::vec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> to_doubles(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

// Rotations signed into the hemisphere of the one before: q and -q are one rotation,
// and a plain slerp between them takes the short way only when their dot is >= 0.
std::vector<float> quaternion_floats(const std::vector<glm::quat>& rotations) {
  std::vector<float> out;
  out.reserve(rotations.size() * 4);
  glm::quat previous(1.0f, 0.0f, 0.0f, 0.0f);
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    glm::quat q = glm::normalize(rotations[i]);
    if (i > 0 && glm::dot(previous, q) < 0.0f) q = -q;
    out.insert(out.end(), {q.x, q.y, q.z, q.w});
    previous = q;
  }
  return out;
}

std::vector<float> vector_floats(const std::vector<glm::vec3>& values) {
  std::vector<float> out;
  out.reserve(values.size() * 3);
  for (const glm::vec3& v : values) out.insert(out.end(), {v.x, v.y, v.z});
  return out;
}

class Writer {
 public:
  explicit Writer(const Model& model) : model_(model) {}

  tinygltf::Model& run(const std::vector<int>& clips) {
    skeleton();
    mesh();
    for (const int c : clips) animation(model_.clips[static_cast<std::size_t>(c)]);
    return doc_.gltf();
  }

 private:
  // The bind pose's local transforms: B_parent^-1 B_j (with scale for scaled models).
  void skeleton() {
    tinygltf::Model& g = doc_.gltf();
    const int joints = model_.joint_count();
    std::vector<glm::mat4> bind(static_cast<std::size_t>(joints));
    for (int j = 0; j < joints; ++j)
      bind[static_cast<std::size_t>(j)] = glm::inverse(model_.inverse_bind[static_cast<std::size_t>(j)]);
    g.nodes.resize(static_cast<std::size_t>(joints) + 1);
    tinygltf::Scene scene;
    for (int j = 0; j < joints; ++j) {
      tinygltf::Node& n = g.nodes[static_cast<std::size_t>(j)];
      n.name = model_.skeleton.names[static_cast<std::size_t>(j)];
      const int p = model_.skeleton.parents[static_cast<std::size_t>(j)];
      const glm::mat4 local = p < 0
                                  ? bind[static_cast<std::size_t>(j)]
                                  : glm::inverse(bind[static_cast<std::size_t>(p)]) * bind[static_cast<std::size_t>(j)];
      const Trs trs = decompose(local);
      n.translation = to_doubles(trs.t);
      n.rotation = to_doubles(trs.r);
      if (model_.has_scale) n.scale = to_doubles(trs.s);
      if (p < 0) scene.nodes.push_back(j);
      else g.nodes[static_cast<std::size_t>(p)].children.push_back(j);
    }
    tinygltf::Skin skin;
    skin.name = "skeleton";
    for (int j = 0; j < joints; ++j) skin.joints.push_back(j);
    std::vector<float> ibm;
    for (const glm::mat4& m : model_.inverse_bind)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) ibm.push_back(m[c][r]);  // column-major, as glTF stores MAT4
    skin.inverseBindMatrices = doc_.accessor(ibm, kFloat, TINYGLTF_TYPE_MAT4, model_.inverse_bind.size());
    g.skins.push_back(skin);
    // The skinned mesh's node at the scene's root, untransformed (glTF ignores it anyway).
    tinygltf::Node& mesh_node = g.nodes.back();
    mesh_node.name = model_.name.empty() ? "mesh" : std::filesystem::path(model_.name).filename().string();
    mesh_node.mesh = 0;
    mesh_node.skin = 0;
    scene.nodes.push_back(joints);
    g.scenes.push_back(scene);
    g.defaultScene = 0;
  }

  void mesh() {
    tinygltf::Mesh m;
    m.name = doc_.gltf().nodes.back().name;
    if (model_.submeshes.empty()) {
      Submesh whole;
      whole.name = m.name;
      whole.vertex_count = static_cast<std::uint32_t>(model_.mesh.positions.size());
      whole.index_count = static_cast<std::uint32_t>(model_.mesh.indices.size());
      whole.texture_path = model_.texture_path;
      m.primitives.push_back(primitive(whole));
    } else {
      for (const Submesh& sub : model_.submeshes) m.primitives.push_back(primitive(sub));
    }
    doc_.gltf().meshes.push_back(m);
  }

  // One submesh: its own slice of the vertices (a glTF reader copies every vertex an
  // accessor holds into each primitive's mesh), indices rebased onto it.
  tinygltf::Primitive primitive(const Submesh& sub) {
    const Mesh& mesh = model_.mesh;
    const std::size_t first = sub.first_vertex, n = sub.vertex_count;
    if (first + n > mesh.positions.size() || sub.first_index + sub.index_count > mesh.indices.size())
      throw Error(model_.name + ": submesh '" + sub.name + "' lies outside the mesh");
    std::vector<float> positions, normals, uvs, weights[2];
    std::vector<std::uint16_t> joints[2];
    bool second_set = false;
    for (std::size_t v = first; v < first + n; ++v) {
      positions.insert(positions.end(), {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z});
      if (!mesh.normals.empty()) {
        const glm::vec3 nv = glm::normalize(mesh.normals[v]);
        normals.insert(normals.end(), {nv.x, nv.y, nv.z});
      }
      if (!mesh.uvs.empty()) uvs.insert(uvs.end(), {mesh.uvs[v].x, 1.0f - mesh.uvs[v].y});
      static_assert(kMaxInfluences <= 8, "glTF's two sets, JOINTS_0/1 and WEIGHTS_0/1, hold eight influences");
      for (int i = 0; i < 8; ++i) {
        const bool used =
            i < kMaxInfluences && model_.weights.weights[v * kMaxInfluences + static_cast<std::size_t>(i)] > 0.0f;
        const float w = used ? model_.weights.weights[v * kMaxInfluences + static_cast<std::size_t>(i)] : 0.0f;
        const int j = used ? model_.weights.joints[v * kMaxInfluences + static_cast<std::size_t>(i)] : 0;
        weights[i / 4].push_back(w);
        joints[i / 4].push_back(static_cast<std::uint16_t>(j));
        second_set = second_set || (i >= 4 && used);
      }
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(sub.index_count);
    for (std::size_t i = sub.first_index; i < sub.first_index + sub.index_count; ++i) {
      if (mesh.indices[i] < first || mesh.indices[i] >= first + n)
        throw Error(model_.name + ": submesh '" + sub.name + "' has a triangle outside its vertices");
      indices.push_back(mesh.indices[i] - static_cast<std::uint32_t>(first));
    }
    if (model_.joint_count() > 65535) throw Error(model_.name + ": more joints than glTF's 16-bit joint indices hold");
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.attributes["POSITION"] = doc_.floats(positions, 3, TINYGLTF_TYPE_VEC3, true);
    if (!normals.empty()) p.attributes["NORMAL"] = doc_.floats(normals, 3, TINYGLTF_TYPE_VEC3, false);
    if (!uvs.empty()) p.attributes["TEXCOORD_0"] = doc_.floats(uvs, 2, TINYGLTF_TYPE_VEC2, false);
    for (int set = 0; set < (second_set ? 2 : 1); ++set) {
      p.attributes["JOINTS_" + std::to_string(set)] =
          doc_.accessor(joints[set], TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, n);
      p.attributes["WEIGHTS_" + std::to_string(set)] = doc_.floats(weights[set], 4, TINYGLTF_TYPE_VEC4, false);
    }
    p.indices = doc_.accessor(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
    p.material = material(sub);
    return p;
  }

  int material(const Submesh& sub) {
    tinygltf::Model& g = doc_.gltf();
    tinygltf::Material m;
    m.name = sub.name;
    m.pbrMetallicRoughness.baseColorFactor = {sub.base_color.r, sub.base_color.g, sub.base_color.b, sub.base_color.a};
    m.pbrMetallicRoughness.metallicFactor = 0.0;  // Skinlab shades as a matte dielectric
    m.pbrMetallicRoughness.roughnessFactor = 1.0;
    const int texture = sub.embedded_texture >= 0  ? embedded_texture(sub.embedded_texture)
                        : sub.texture_path.empty() ? -1
                                                   : texture_file(sub.texture_path);
    m.pbrMetallicRoughness.baseColorTexture.index = texture;
    g.materials.push_back(m);
    return static_cast<int>(g.materials.size() - 1);
  }

  int texture_file(const std::string& path) {
    const auto it = textures_.find(path);
    if (it != textures_.end()) return it->second;
    std::vector<unsigned char> bytes = read_bytes(path);
    if (!image_mime_type(bytes)) throw Error(path + ": the texture is neither PNG nor JPEG, which glTF requires");
    return textures_[path] = texture(bytes, std::filesystem::path(path).filename().string());
  }

  int embedded_texture(int index) {
    const std::string key = "*" + std::to_string(index);
    const auto it = textures_.find(key);
    if (it != textures_.end()) return it->second;
    const EmbeddedTexture& t = model_.embedded_textures.at(static_cast<std::size_t>(index));
    std::vector<unsigned char> bytes = t.width > 0 ? encode_png(t) : t.data;
    if (!image_mime_type(bytes))
      throw Error("embedded texture " + t.name + " is neither PNG nor JPEG, which glTF requires");
    return textures_[key] = texture(bytes, t.name);
  }

  int texture(const std::vector<unsigned char>& bytes, const std::string& name) {
    tinygltf::Model& g = doc_.gltf();
    tinygltf::Image image;
    image.name = name;
    image.mimeType = image_mime_type(bytes);
    image.bufferView = doc_.view(bytes.data(), bytes.size());
    g.images.push_back(image);
    if (g.samplers.empty()) {
      tinygltf::Sampler s;
      s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
      s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
      g.samplers.push_back(s);
    }
    tinygltf::Texture t;
    t.source = static_cast<int>(g.images.size() - 1);
    t.sampler = 0;
    g.textures.push_back(t);
    return static_cast<int>(g.textures.size() - 1);
  }

  void channel(tinygltf::Animation& a, int input, int output, int joint, const char* path) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = "LINEAR";
    a.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(a.samplers.size() - 1);
    c.target_node = joint;
    c.target_path = path;
    a.channels.push_back(c);
  }

  void animation(const Clip& clip) {
    tinygltf::Animation a;
    a.name = clip.name;
    if (clip.tracked()) tracked_channels(clip, a);
    else keyed_channels(clip, a);
    doc_.gltf().animations.push_back(a);
  }

  // A keyed clip: key k at k / fps, every joint's frame; then, unless the clip is a
  // closed cycle, its loop's closing key (key 0 again at key_count / fps), since a glTF
  // player wraps from an animation's last key straight to its first, and Skinlab's
  // loop eases back over one more interval (clip.hpp's loop_period).
  void keyed_channels(const Clip& clip, tinygltf::Animation& a) {
    const int keys = clip.key_count();
    const int written = keys > 1 && !repeats_first_key(clip) ? keys + 1 : keys;
    std::vector<float> times;
    for (int k = 0; k < written; ++k) times.push_back(static_cast<float>(k) / clip.fps);
    const int input = doc_.floats(times, 1, TINYGLTF_TYPE_SCALAR, true);
    for (int j = 0; j < clip.joint_count; ++j) {
      std::vector<glm::vec3> translations;
      std::vector<glm::quat> rotations;
      for (int k = 0; k < written; ++k) {
        const RigidFrame& f = clip.key(k % keys)[static_cast<std::size_t>(j)];
        translations.push_back(f.translation);
        rotations.push_back(f.rotation);
      }
      channel(a, input, doc_.floats(vector_floats(translations), 3, TINYGLTF_TYPE_VEC3, false), j, "translation");
      channel(a, input, doc_.floats(quaternion_floats(rotations), 4, TINYGLTF_TYPE_VEC4, false), j, "rotation");
    }
  }

  // An imported clip: each joint's channels at their own key times.
  void tracked_channels(const Clip& clip, tinygltf::Animation& a) {
    for (int j = 0; j < clip.joint_count; ++j) {
      const JointTrack& track = clip.tracks[static_cast<std::size_t>(j)];
      auto times = [&](const std::vector<float>& t) { return doc_.floats(t, 1, TINYGLTF_TYPE_SCALAR, true); };
      channel(a, times(track.translation.times),
              doc_.floats(vector_floats(track.translation.values), 3, TINYGLTF_TYPE_VEC3, false), j, "translation");
      channel(a, times(track.rotation.times),
              doc_.floats(quaternion_floats(track.rotation.values), 4, TINYGLTF_TYPE_VEC4, false), j, "rotation");
      channel(a, times(track.scale.times), doc_.floats(vector_floats(track.scale.values), 3, TINYGLTF_TYPE_VEC3, false),
              j, "scale");
    }
  }

  const Model& model_;
  Document doc_;
  std::map<std::string, int> textures_;  // by file path, or "*N" for embedded texture N
};

}  // namespace

void write_gltf(const std::string& path, const Model& model, const std::vector<int>& clips) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".glb" && ext != ".gltf") throw Error(path + ": a glTF file is named .glb (binary) or .gltf (JSON)");
  std::vector<int> chosen = clips;
  if (chosen.empty())
    for (std::size_t c = 0; c < model.clips.size(); ++c) chosen.push_back(static_cast<int>(c));
  for (const int c : chosen)
    if (c < 0 || c >= static_cast<int>(model.clips.size())) throw Error(model.name + ": no clip " + std::to_string(c));
  Writer writer(model);
  tinygltf::Model& gltf = writer.run(chosen);
  std::ostringstream out;
  tinygltf::TinyGLTF io;
  if (!io.WriteGltfSceneToStream(&gltf, out, ext == ".gltf", ext == ".glb"))
    throw Error(path + ": tinygltf could not serialize the model");
  write_file_atomically(path, out.str());
}

}  // namespace skinlab
