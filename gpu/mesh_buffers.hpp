#pragma once
// A model's vertex arrays on the GPU (VAOs, VBOs, EBO; RAII, move-only), in the
// attribute layout every mesh shader shares (gpu/shader_interface.hpp, shaders/mesh.vert):
//   0 position vec3, 1 normal vec3  : the rest mesh (static), or the CPU-skinned
//                                     copy (dynamic, rewritten per frame)
//   2 uv vec2                       : static
//   3 joints 0-3 ivec4, 4 joints 4 on (kInfluencesB: ivec2 for six; glVertexAttribIPointer, int32)
//   5 weights 0-3 vec4, 6 weights 4 on (vec2 for six)
//   7 centre of rotation vec3       : static, in the rest VAO, once set_centres
//                                     gave it (for a method that needs centres: cor)
// Vertices in the mesh's own order, so transform feedback reads back in that order.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "core/model/model.hpp"
#include "gpu/gl.hpp"
#include "gpu/gl_handle.hpp"
#include "gpu/shader_interface.hpp"

namespace skinlab::gpu {

class MeshBuffers {
 public:
  MeshBuffers() = default;
  // Uploads the rest mesh and the weights (uvs default to 0 when the mesh has none).
  MeshBuffers(const Mesh& mesh, const SkinWeights& weights);
  MeshBuffers(MeshBuffers&&) noexcept = default;
  MeshBuffers& operator=(MeshBuffers&&) noexcept = default;

  // Replaces the deformed copy's positions and normals (the CPU skinning path).
  // Sizes must be vertex_count(); no allocation, one glBufferSubData each.
  void update_deformed(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals);

  // Replaces the (joint, weight) pairs (weights.vertex_count() must be
  // vertex_count()): two glBufferSubData, no allocation. For a model drawn only
  // with deformed vertices whose weights carry a value to colour (the viewer's
  // lab error view, through the heat map).
  void update_weights(const SkinWeights& weights);

  // The vertices' centres of rotation (vertex_count() of them) as attribute
  // centre of the rest VAO; once per model (has_centres()), never per frame.
  void set_centres(std::span<const glm::vec3> centres);
  bool has_centres() const { return centre_vbo_.get() != 0; }

  // Two VAOs share uv, joints, weights and the EBO: the rest one (GPU skinning,
  // transform feedback, the bind ghost) and the deformed one (CPU skinning).
  void bind_rest() const;
  void bind_deformed() const;
  void draw_triangles() const;  // glDrawElements of every triangle; a VAO bound by the caller
  // The `count` indices from `first` (one material's range).
  void draw_triangles(std::size_t first, std::size_t count) const;
  std::size_t vertex_count() const { return vertex_count_; }
  std::size_t index_count() const { return index_count_; }

 private:
  VertexArray rest_vao_, deformed_vao_;
  Buffer rest_vbo_, deformed_vbo_;  // positions then normals, in one buffer each
  Buffer uv_vbo_, joint_vbo_, weight_vbo_, ebo_;
  Buffer centre_vbo_;  // empty until set_centres
  std::size_t vertex_count_ = 0, index_count_ = 0;
};

}  // namespace skinlab::gpu
