#pragma once
// A model's vertex arrays on the GPU (VAOs, VBOs, EBO), in the attribute layout
// every mesh shader shares (see shaders/mesh.vert):
//   0 position vec3, 1 normal vec3  : the rest mesh (static), or the CPU-skinned
//                                     copy (dynamic, rewritten per frame)
//   2 uv vec2                       : static
//   3 joints 0-3 ivec4, 4 joints 4-5 ivec2 (glVertexAttribIPointer, int32)
//   5 weights 0-3 vec4, 6 weights 4-5 vec2
// Vertices in the mesh's own order, so transform feedback reads back in that order.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "core/model/model.hpp"
#include "gpu/gl.hpp"

namespace skinlab::gpu {

namespace attribute {
inline constexpr GLuint position = 0, normal = 1, uv = 2, joints_a = 3, joints_b = 4, weights_a = 5,
                        weights_b = 6;
}

class MeshBuffers {
 public:
  MeshBuffers() = default;
  // Uploads the rest mesh and the weights (uvs default to 0 when the mesh has none).
  MeshBuffers(const Mesh& mesh, const SkinWeights& weights);
  ~MeshBuffers();
  MeshBuffers(MeshBuffers&& other) noexcept;
  MeshBuffers& operator=(MeshBuffers&& other) noexcept;
  MeshBuffers(const MeshBuffers&) = delete;
  MeshBuffers& operator=(const MeshBuffers&) = delete;

  // Replaces the deformed copy's positions and normals (the CPU skinning path).
  // Sizes must be vertex_count(); no allocation, one glBufferSubData each.
  void update_deformed(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals);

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
  void release();
  GLuint rest_vao_ = 0, deformed_vao_ = 0;
  GLuint rest_vbo_ = 0, deformed_vbo_ = 0;  // positions then normals, in one buffer each
  GLuint uv_vbo_ = 0, joint_vbo_ = 0, weight_vbo_ = 0, ebo_ = 0;
  std::size_t vertex_count_ = 0, index_count_ = 0;
};

}  // namespace skinlab::gpu
