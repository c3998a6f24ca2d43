#pragma once
// The ground: a grid plane under the model (shaders/ground.vert, ground.frag),
// its vertices from gl_VertexID alone, fading towards its edge.
#include <glm/glm.hpp>

#include "core/model/mesh.hpp"
#include "gpu/gl_handle.hpp"
#include "gpu/shader_program.hpp"

namespace skinlab::gpu {

// A grid plane y = height under the model, centred on `center` (x, z).
struct Ground {
  float height = 0.0f;
  glm::vec2 center{0.0f};
  float half_size = 100.0f;
  float cell = 10.0f;  // grid spacing
};
// Just under `bounds`, a few times its size, with a round grid spacing.
Ground ground_under(const Bounds& bounds);

// The ground's program; draws into the current viewport.
class GroundPass {
 public:
  GroundPass();  // throws Error
  void draw(const Ground& ground, const glm::mat4& view_projection, const glm::vec3& background) const;

 private:
  ShaderProgram program_;
  GLint view_projection_ = -1, height_ = -1, center_ = -1, half_size_ = -1, cell_ = -1, background_ = -1;
  VertexArray empty_vao_;  // the vertices come from gl_VertexID
};

}  // namespace skinlab::gpu
