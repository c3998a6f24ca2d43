#include "core/io/model_wire.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace skinlab {

namespace {

constexpr std::array<char, 4> kTag = {'S', 'K', 'L', 'W'};
constexpr std::uint32_t kVersion = 1;

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void count(std::size_t n) { pod(static_cast<std::uint64_t>(n)); }
  template <class T>
  void array(const std::vector<T>& v) {
    count(v.size());
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void string(const std::string& s) {
    count(s.size());
    out_.append(s);
  }
  void strings(const std::vector<std::string>& v) {
    count(v.size());
    for (const std::string& s : v) string(s);
  }
  void frames(const std::vector<RigidFrame>& v) {
    count(v.size());
    for (const RigidFrame& f : v) {
      pod(f.rotation);
      pod(f.translation);
    }
  }
  template <class T>
  void keyframes(const Keyframes<T>& k) {
    array(k.times);
    array(k.values);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// Reads in order; the first problem sticks (later reads give zeros) and is reported once.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}

  const std::optional<std::string>& error() const { return error_; }
  void fail(const std::string& why) {
    if (!error_) error_ = why;
  }
  std::size_t left() const { return bytes_.size() - pos_; }

  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    if (error_) return v;
    if (left() < sizeof v) {
      fail("the reply is cut short at byte " + std::to_string(pos_));
      return v;
    }
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    check_finite(v);
    return v;
  }
  // A count of items taking at least `min_size` bytes each.
  std::size_t count(std::size_t min_size, const char* what) {
    const auto n = pod<std::uint64_t>();
    if (error_) return 0;
    if (min_size > 0 && n > left() / min_size) {
      fail(std::to_string(n) + " " + what + " announced with " + std::to_string(left()) + " bytes left");
      return 0;
    }
    return static_cast<std::size_t>(n);
  }
  template <class T>
  void array(std::vector<T>& v, const char* what) {
    const std::size_t n = count(sizeof(T), what);
    v.clear();
    if (error_ || n == 0) return;
    v.resize(n);
    std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    for (const T& x : v) check_finite(x);
  }
  std::string string() {
    const std::size_t n = count(1, "characters");
    if (error_) return {};
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  void strings(std::vector<std::string>& v, const char* what) {
    const std::size_t n = count(sizeof(std::uint64_t), what);
    v.clear();
    for (std::size_t i = 0; i < n && !error_; ++i) v.push_back(string());
  }
  void frames(std::vector<RigidFrame>& v, const char* what) {
    const std::size_t n = count(sizeof(glm::quat) + sizeof(glm::vec3), what);
    v.clear();
    v.reserve(n);
    for (std::size_t i = 0; i < n && !error_; ++i) {
      RigidFrame f;
      f.rotation = pod<glm::quat>();
      f.translation = pod<glm::vec3>();
      v.push_back(f);
    }
  }
  template <class T>
  void keyframes(Keyframes<T>& k) {
    array(k.times, "key times");
    array(k.values, "key values");
    if (!error_ && k.times.size() != k.values.size())
      fail(std::to_string(k.times.size()) + " key times for " + std::to_string(k.values.size()) + " values");
  }

 private:
  template <class T>
  void check_finite(const T& v) {
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) fail("a number that is not finite at byte " + std::to_string(pos_));
    } else if constexpr (requires { typename T::value_type; }) {
      if constexpr (std::is_same_v<typename T::value_type, float>) {  // glm vectors, quaternions, matrices
        float f[sizeof(T) / sizeof(float)];
        std::memcpy(f, &v, sizeof v);
        for (const float x : f)
          if (!std::isfinite(x)) {
            fail("a number that is not finite near byte " + std::to_string(pos_));
            return;
          }
      }
    }
  }

  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::optional<std::string> error_;
};

// Smallest wire sizes, bounding counts before allocation.
constexpr std::size_t kMinClip = 8 + 4 + 4 + 8 + 8 + 4;  // name, fps, joints, keys, tracks, duration
constexpr std::size_t kMinTrack = 6 * 8;                 // three channels of two arrays
constexpr std::size_t kMinSubmesh = 8 + 4 * 4 + sizeof(glm::vec4) + 8 + 4;
constexpr std::size_t kMinTexture = 8 + 8 + 4 + 4;

// Each part of a Model written and read in the same order, one function pair a part.
void write_clip(Writer& w, const Clip& c) {
  w.string(c.name);
  w.pod(c.fps);
  w.pod(static_cast<std::int32_t>(c.joint_count));
  w.frames(c.keys);
  w.count(c.tracks.size());
  for (const JointTrack& t : c.tracks) {
    w.keyframes(t.translation);
    w.keyframes(t.rotation);
    w.keyframes(t.scale);
  }
  w.pod(c.track_duration);
}

Clip read_clip(Reader& r, std::size_t i) {
  Clip c;
  c.name = r.string();
  c.fps = r.pod<float>();
  c.joint_count = r.pod<std::int32_t>();
  if (!r.error() && !(c.fps > 0.0f)) r.fail("clip " + std::to_string(i) + " has the rate " + std::to_string(c.fps));
  if (!r.error() && c.joint_count < 0) r.fail("clip " + std::to_string(i) + " has a negative joint count");
  r.frames(c.keys, "keys");
  const std::size_t tracks = r.count(kMinTrack, "tracks");
  for (std::size_t t = 0; t < tracks && !r.error(); ++t) {
    JointTrack track;
    r.keyframes(track.translation);
    r.keyframes(track.rotation);
    r.keyframes(track.scale);
    c.tracks.push_back(std::move(track));
  }
  c.track_duration = r.pod<float>();
  if (!r.error() && !(c.track_duration >= 0.0f && c.track_duration * c.fps < 1e9f))
    r.fail("clip '" + c.name + "' lasts " + std::to_string(c.track_duration) + " s");
  if (!r.error() && !c.tracks.empty() && c.tracks.size() != static_cast<std::size_t>(c.joint_count))
    r.fail("clip '" + c.name + "' has " + std::to_string(c.tracks.size()) + " tracks for " +
           std::to_string(c.joint_count) + " joints");
  if (!r.error() && c.keys.size() % (c.joint_count > 0 ? static_cast<std::size_t>(c.joint_count) : 1))
    r.fail("clip '" + c.name + "' has keys that do not fill whole poses");
  return c;
}

void write_submesh(Writer& w, const Submesh& s) {
  w.string(s.name);
  for (const std::uint32_t x : {s.first_vertex, s.vertex_count, s.first_index, s.index_count}) w.pod(x);
  w.pod(s.base_color);
  w.string(s.texture_path);
  w.pod(static_cast<std::int32_t>(s.embedded_texture));
}

Submesh read_submesh(Reader& r) {
  Submesh s;
  s.name = r.string();
  for (std::uint32_t* x : {&s.first_vertex, &s.vertex_count, &s.first_index, &s.index_count})
    *x = r.pod<std::uint32_t>();
  s.base_color = r.pod<glm::vec4>();
  s.texture_path = r.string();
  s.embedded_texture = r.pod<std::int32_t>();
  if (!r.error() && s.embedded_texture < -1)
    r.fail("mesh '" + s.name + "' names embedded texture " + std::to_string(s.embedded_texture));
  return s;
}

void write_texture(Writer& w, const EmbeddedTexture& e) {
  w.string(e.name);
  w.array(e.data);
  w.pod(static_cast<std::int32_t>(e.width));
  w.pod(static_cast<std::int32_t>(e.height));
}

EmbeddedTexture read_texture(Reader& r) {
  EmbeddedTexture e;
  e.name = r.string();
  r.array(e.data, "texture bytes");
  e.width = r.pod<std::int32_t>();
  e.height = r.pod<std::int32_t>();
  const std::size_t texels =
      static_cast<std::size_t>(std::max(e.width, 0)) * static_cast<std::size_t>(std::max(e.height, 0));
  if (!r.error() && (e.width < 0 || e.height < 0 || (e.width > 0 && e.data.size() != 4 * texels)))
    r.fail("embedded texture '" + e.name + "' has " + std::to_string(e.data.size()) + " bytes for " +
           std::to_string(e.width) + " x " + std::to_string(e.height) + " texels");
  return e;
}

// Mesh, weights, skeleton and bind pose.
void write_geometry(Writer& w, const Model& m) {
  w.array(m.mesh.positions);
  w.array(m.mesh.normals);
  w.array(m.mesh.uvs);
  w.array(m.mesh.indices);
  w.array(m.weights.joints);
  w.array(m.weights.weights);
  w.array(m.skeleton.parents);
  w.strings(m.skeleton.names);
  w.frames(m.bind_global);
  w.array(m.inverse_bind);
}

void read_geometry(Reader& r, Model& m) {
  r.array(m.mesh.positions, "positions");
  r.array(m.mesh.normals, "normals");
  r.array(m.mesh.uvs, "uvs");
  r.array(m.mesh.indices, "indices");
  r.array(m.weights.joints, "weight joints");
  r.array(m.weights.weights, "weights");
  if (!r.error() && (m.weights.joints.size() != m.weights.weights.size() || m.weights.joints.size() % kMaxInfluences))
    r.fail(std::to_string(m.weights.joints.size()) + " weight joints for " + std::to_string(m.weights.weights.size()) +
           " weights");
  r.array(m.skeleton.parents, "parents");
  r.strings(m.skeleton.names, "joint names");
  r.frames(m.bind_global, "bind frames");
  r.array(m.inverse_bind, "inverse bind matrices");
}

// `count` items read by `read` into `out`, stopping at the first error.
template <class T, class Read>
void read_list(Reader& r, std::size_t min_size, const char* what, std::vector<T>& out, Read read) {
  const std::size_t n = r.count(min_size, what);
  for (std::size_t i = 0; i < n && !r.error(); ++i) out.push_back(read(i));
}

}  // namespace

std::string serialize_model(const Model& m) {
  Writer w;
  w.pod(kTag);
  w.pod(kVersion);
  w.string(m.name);
  write_geometry(w, m);
  w.count(m.clips.size());
  for (const Clip& c : m.clips) write_clip(w, c);
  w.string(m.texture_path);
  w.pod(static_cast<std::uint8_t>(m.has_scale));
  w.pod(m.loaded_weight_sum_min);
  w.pod(m.loaded_weight_sum_max);
  w.count(m.submeshes.size());
  for (const Submesh& s : m.submeshes) write_submesh(w, s);
  w.count(m.embedded_textures.size());
  for (const EmbeddedTexture& e : m.embedded_textures) write_texture(w, e);
  w.strings(m.import_warnings);
  return w.take();
}

std::optional<std::string> deserialize_model(std::string_view bytes, Model& m) {
  Reader r(bytes);
  const auto tag = r.pod<std::array<char, 4>>();
  if (r.error() || std::memcmp(tag.data(), kTag.data(), kTag.size()) != 0)
    return std::string("the reply is not a model");
  const auto version = r.pod<std::uint32_t>();
  if (!r.error() && version != kVersion)
    return "the reply is version " + std::to_string(version) + ", not " + std::to_string(kVersion);
  m = Model{};
  m.name = r.string();
  read_geometry(r, m);
  read_list(r, kMinClip, "clips", m.clips, [&](std::size_t i) { return read_clip(r, i); });
  m.texture_path = r.string();
  const auto scale = r.pod<std::uint8_t>();
  if (!r.error() && scale > 1) r.fail("has_scale is " + std::to_string(scale));
  m.has_scale = scale != 0;
  // INFINITY when there are no vertices: not checked for finiteness.
  m.loaded_weight_sum_min = r.pod<float>();
  m.loaded_weight_sum_max = r.pod<float>();
  read_list(r, kMinSubmesh, "meshes", m.submeshes, [&](std::size_t) { return read_submesh(r); });
  read_list(r, kMinTexture, "embedded textures", m.embedded_textures, [&](std::size_t) { return read_texture(r); });
  r.strings(m.import_warnings, "warnings");
  if (r.error()) return r.error();
  if (r.left() != 0) return std::to_string(r.left()) + " bytes past the end of the model";
  if (auto error = validate(m)) return error;
  return std::nullopt;
}

}  // namespace skinlab
