#include "lab/reference/lab_types.hpp"

namespace skinlab::lab_reference {

static_assert(kMaxInfluences == std::tuple_size_v<decltype(::lab::vertex_weight_parameter::influences)>,
              "a lab vertex has the project's influence count");

std::vector<RigidFrame> to_core(const ::lab::skeleton_geometry& skeleton) {
  std::vector<RigidFrame> frames;
  frames.reserve(skeleton.size());
  for (const ::lab::joint_frame& f : skeleton) frames.push_back(to_core(f));
  return frames;
}

::lab::skeleton_geometry to_lab(std::span<const RigidFrame> frames) {
  ::lab::skeleton_geometry skeleton;
  skeleton.reserve(frames.size());
  for (const RigidFrame& f : frames) skeleton.push_back(to_lab(f));
  return skeleton;
}

Mesh to_core(const ::lab::mesh_skinned& mesh) {
  Mesh out;
  out.positions = mesh.positions;
  out.indices.reserve(mesh.triangles.size() * 3);
  for (const glm::uvec3& t : mesh.triangles) out.indices.insert(out.indices.end(), {t.x, t.y, t.z});
  return out;
}

::lab::mesh_skinned to_lab(const Mesh& mesh) {
  ::lab::mesh_skinned out;
  out.positions = mesh.positions;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
    out.triangles.push_back({mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]});
  return out;
}

SkinWeights to_core(const std::vector<::lab::vertex_weight_parameter>& weights) {
  SkinWeights out;
  out.resize(weights.size());
  for (std::size_t v = 0; v < weights.size(); ++v)
    for (int i = 0; i < kMaxInfluences; ++i) {
      const ::lab::joint_weight& w = weights[v].influences[static_cast<std::size_t>(i)];
      out.set(v, i, w.joint, w.weight);
    }
  return out;
}

std::vector<::lab::vertex_weight_parameter> to_lab(const SkinWeights& weights) {
  std::vector<::lab::vertex_weight_parameter> out(weights.vertex_count());
  for (std::size_t v = 0; v < out.size(); ++v)
    for (int i = 0; i < kMaxInfluences; ++i) {
      const std::size_t k = v * kMaxInfluences + static_cast<std::size_t>(i);
      out[v].influences[static_cast<std::size_t>(i)] = {weights.joints[k], weights.weights[k]};
    }
  return out;
}

}  // namespace skinlab::lab_reference
