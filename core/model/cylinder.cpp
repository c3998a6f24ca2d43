#include "core/model/cylinder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/names.hpp"

namespace skinlab {

// The names, read both ways (parse and to_string).
constexpr Named<CylinderWeights> kWeightNames[] = {
    {CylinderWeights::rigid, "rigid"},
    {CylinderWeights::linear, "linear"},
    {CylinderWeights::smooth, "smooth"},
};

CylinderWeights parse_cylinder_weights(const std::string& name) {
  if (const auto w = value_named(kWeightNames, name)) return *w;
  throw Error("unknown weight mode '" + name + "' (expected " + cylinder_weights_names() + ")");
}

const char* to_string(CylinderWeights w) { return name_of(kWeightNames, w); }

std::string cylinder_weights_names(std::string_view separator) { return joined_names(kWeightNames, separator); }

std::optional<std::string> validate(const CylinderParams& p) {
  if (!(p.radius > 0.0f) || !std::isfinite(p.radius)) return std::string("the radius must be > 0");
  if (!(p.length > 0.0f) || !std::isfinite(p.length)) return std::string("the length must be > 0");
  if (p.samples_around < 3) return std::string("at least 3 samples around are needed");
  if (p.samples_along < 2) return std::string("at least 2 samples along are needed");
  if (p.samples_around > 4096 || p.samples_along > 4096) return std::string("at most 4096 samples per direction");
  if (!(p.band > 0.0f) || !std::isfinite(p.band)) return std::string("the smooth band width must be > 0");
  return std::nullopt;
}

Mesh build_cylinder_mesh(float radius, float length, int samples_around, int samples_along) {
  Mesh mesh;
  const int ring = samples_around + 1;
  for (int i = 0; i < samples_along; ++i) {
    const float v = static_cast<float>(i) / static_cast<float>(samples_along - 1);
    for (int k = 0; k < ring; ++k) {
      const float u = static_cast<float>(k) / static_cast<float>(samples_around);
      const float angle = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k % samples_around) /
                          static_cast<float>(samples_around);
      const glm::vec3 n(std::cos(angle), std::sin(angle), 0.0f);
      mesh.positions.push_back(glm::vec3(radius * n.x, radius * n.y, length * v));
      mesh.normals.push_back(n);
      mesh.uvs.push_back({u, v});
    }
  }
  for (int i = 0; i + 1 < samples_along; ++i) {
    for (int k = 0; k < samples_around; ++k) {
      const auto a = static_cast<std::uint32_t>(i * ring + k);
      const auto b = a + 1;
      const auto c = a + static_cast<std::uint32_t>(ring);
      const auto d = c + 1;
      // Counter-clockwise seen from outside.
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  }
  return mesh;
}

std::vector<RigidFrame> cylinder_bind_pose(float length) {
  const glm::vec3 half(0.0f, 0.0f, 0.5f * length);
  return {RigidFrame{}, RigidFrame{{1, 0, 0, 0}, half}, RigidFrame{{1, 0, 0, 0}, half}};
}

static Clip cylinder_clip(const char* name, float length, glm::vec3 axis, float step_degrees) {
  Clip clip;
  clip.name = name;
  clip.fps = 1.0f;  // one key per second, as the lab sheet steps through them
  clip.joint_count = 3;
  for (int k = 0; k < 4; ++k) {
    std::vector<RigidFrame> key = cylinder_bind_pose(length);
    key[1].rotation = axis_angle(axis, step_degrees * static_cast<float>(k));
    clip.keys.insert(clip.keys.end(), key.begin(), key.end());
  }
  return clip;
}

Clip cylinder_bend_clip(float length) { return cylinder_clip("bend", length, {1, 0, 0}, 30.0f); }
Clip cylinder_twist_clip(float length) { return cylinder_clip("twist", length, {0, 0, 1}, 60.0f); }

SkinWeights cylinder_weights(const Mesh& mesh, CylinderWeights mode, float length, float band) {
  SkinWeights w;
  w.resize(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float z = mesh.positions[v].z;
    float w1 = 0.0f;
    switch (mode) {
      case CylinderWeights::rigid: w1 = z < 0.5f * length ? 0.0f : 1.0f; break;
      case CylinderWeights::linear: w1 = std::clamp(z / length, 0.0f, 1.0f); break;
      case CylinderWeights::smooth: {
        const float s = std::clamp((z - 0.5f * length) / band + 0.5f, 0.0f, 1.0f);
        w1 = s * s * (3.0f - 2.0f * s);
        break;
      }
    }
    w.set(v, 0, 0, 1.0f - w1);
    w.set(v, 1, 1, w1);
  }
  return w;
}

Model make_cylinder(const CylinderParams& p) {
  if (auto error = validate(p)) throw Error("cylinder: " + *error);
  Model model;
  model.name = "cylinder";
  model.mesh = build_cylinder_mesh(p.radius, p.length, p.samples_around, p.samples_along);
  model.weights = cylinder_weights(model.mesh, p.weights, p.length, p.band);
  model.skeleton.parents = {-1, 0, 1};
  model.skeleton.names = {"joint0", "joint1", "joint2"};
  model.bind_global = local_to_global(model.skeleton.parents, cylinder_bind_pose(p.length));
  compute_inverse_bind(model);
  model.clips = {cylinder_bend_clip(p.length), cylinder_twist_clip(p.length)};
  return model;
}

}  // namespace skinlab
