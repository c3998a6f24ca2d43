#pragma once
// The skeleton over the mesh (no depth test): bones as lines widened by
// overlay_line.geom, joint axes in red, green, blue, joints as round points; the
// bind skeleton in grey with the bind ghost. Vertices are written into a
// caller's scratch array sized once per model (floats_for), so drawing allocates
// nothing; the one vertex buffer grows only for a larger model.
#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/anim/pose.hpp"
#include "core/model/model.hpp"
#include "gpu/display_options.hpp"
#include "gpu/gl_handle.hpp"
#include "gpu/shader_program.hpp"

namespace skinlab::gpu {

class SkeletonOverlay {
 public:
  SkeletonOverlay();  // throws Error

  // Scratch floats for a skeleton of `joints`: bones, axes and joints of the
  // animated and the bind skeleton.
  static std::size_t floats_for(int joints);

  // What `display` asks for (skeleton, joint_axes, bind_ghost), `model` in `pose`
  // placed by `placement`; axes `axis_length` long; `viewport` in pixels.
  void draw(const Model& model, const Pose& pose, const glm::mat4& placement, const DisplayOptions& display,
            float axis_length, std::vector<float>& scratch, const glm::mat4& view_projection, glm::ivec2 viewport);
  // Bones given as their ends, two points each (the lab's extract_bones, Q11), with
  // a joint at each end, as draw's skeleton looks; the pairs that fit `scratch`.
  void draw_bones(std::span<const glm::vec3> ends, const glm::mat4& placement, std::vector<float>& scratch,
                  const glm::mat4& view_projection, glm::ivec2 viewport);

 private:
  void upload(const std::vector<float>& scratch, std::size_t floats);
  // The lines and the points written into `scratch`, drawn.
  void submit(const std::vector<float>& scratch, std::size_t line_floats, std::size_t total_floats,
              const glm::mat4& view_projection, glm::ivec2 viewport);
  ShaderProgram lines_;  // overlay.vert + overlay_line.geom + overlay_line.frag
  GLint lines_view_projection_ = -1, lines_viewport_ = -1, lines_width_ = -1;
  ShaderProgram points_;  // overlay.vert + overlay_point.frag
  GLint points_view_projection_ = -1, points_size_ = -1;
  VertexArray vao_;
  Buffer vbo_;
  std::size_t capacity_ = 0;  // floats
};

}  // namespace skinlab::gpu
