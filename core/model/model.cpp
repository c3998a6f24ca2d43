#include "core/model/model.hpp"

namespace skinlab {

int Model::find_clip(const std::string& clip_name) const {
  for (std::size_t i = 0; i < clips.size(); ++i)
    if (clips[i].name == clip_name) return static_cast<int>(i);
  return -1;
}

void compute_inverse_bind(Model& model) {
  model.inverse_bind.resize(model.bind_global.size());
  for (std::size_t j = 0; j < model.bind_global.size(); ++j)
    model.inverse_bind[j] = to_mat4(inverse(model.bind_global[j]));
}

std::optional<std::string> validate(const Model& model) {
  if (auto error = validate(model.skeleton)) return error;
  const auto joints = static_cast<std::size_t>(model.joint_count());
  if (joints == 0) return std::string("the skeleton has no joints");
  if (model.bind_global.size() != joints || model.inverse_bind.size() != joints)
    return std::string("the bind pose does not have one frame per joint");
  const std::size_t n = model.mesh.vertex_count();
  if (model.mesh.normals.size() != n) return std::string("the mesh does not have one normal per vertex");
  if (!model.mesh.uvs.empty() && model.mesh.uvs.size() != n)
    return std::string("the mesh does not have one uv per vertex");
  for (const std::uint32_t i : model.mesh.indices)
    if (i >= n) return "a triangle refers to vertex " + std::to_string(i) + " of " + std::to_string(n);
  if (model.weights.vertex_count() != n)
    return std::to_string(model.weights.vertex_count()) + " weight rows for " + std::to_string(n) + " vertices";
  for (std::size_t v = 0; v < n; ++v)
    if (auto error = validate_row(model.weights, v, model.joint_count()))
      return "vertex " + std::to_string(v) + ": " + *error;
  for (const Clip& clip : model.clips) {
    if (clip.joint_count != model.joint_count())
      return "clip '" + clip.name + "' animates " + std::to_string(clip.joint_count) + " joints, not " +
             std::to_string(joints);
    if (clip.key_count() < 1) return "clip '" + clip.name + "' has no keys";
  }
  for (const Submesh& sub : model.submeshes) {
    if (std::size_t{sub.first_index} + sub.index_count > model.mesh.indices.size() ||
        std::size_t{sub.first_vertex} + sub.vertex_count > n)
      return "mesh '" + sub.name + "' reaches past the model's triangles or vertices";
    if (sub.embedded_texture >= static_cast<int>(model.embedded_textures.size()))
      return "mesh '" + sub.name + "' names embedded texture " + std::to_string(sub.embedded_texture) + " of " +
             std::to_string(model.embedded_textures.size());
  }
  return std::nullopt;
}

}  // namespace skinlab
