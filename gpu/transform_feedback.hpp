#pragma once
// Reading skinned vertices back from the GPU: the program in use (a skinning
// program, see skinning_programs.hpp) draws each vertex of the rest mesh once as
// a point, nothing rasterized, and transform feedback captures tf_position and
// tf_normal into two buffers (GL_SEPARATE_ATTRIBS), read back in the mesh's order.
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gl_handle.hpp"
#include "gpu/mesh_buffers.hpp"

namespace skinlab::gpu {

// The capture targets of one model, created on first use and kept.
class FeedbackBuffers {
 public:
  // Captures the program in use over `mesh`'s rest vertices into `positions`
  // and `normals` (resized to the vertex count).
  void capture(const MeshBuffers& mesh, std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals);

 private:
  Buffer positions_, normals_;
};

}  // namespace skinlab::gpu
