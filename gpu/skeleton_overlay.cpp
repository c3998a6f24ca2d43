#include "gpu/skeleton_overlay.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "gpu/palette.hpp"
#include "gpu/shader_interface.hpp"

namespace skinlab::gpu {

namespace {

// Overlay vertex: position xyz, colour rgba.
constexpr int kOverlayFloats = 7;

// Writes the overlay's vertices, lines first, then points.
class OverlayWriter {
 public:
  OverlayWriter(float* out, const glm::mat4& placement) : start_(out), out_(out), placement_(placement) {}

  glm::vec3 world(const glm::vec3& p) const { return glm::vec3(placement_ * glm::vec4(p, 1.0f)); }
  glm::vec3 world(const RigidFrame& f) const { return world(f.translation); }
  void vertex(const glm::vec3& p, const glm::vec4& c) {
    out_[0] = p.x, out_[1] = p.y, out_[2] = p.z;
    out_[3] = c.r, out_[4] = c.g, out_[5] = c.b, out_[6] = c.a;
    out_ += kOverlayFloats;
  }
  // A line from each joint's parent to the joint.
  void bones(const std::vector<RigidFrame>& frames, const std::vector<int>& parents, const glm::vec4& colour) {
    for (std::size_t j = 0; j < parents.size(); ++j)
      if (parents[j] >= 0) {
        vertex(world(frames[static_cast<std::size_t>(parents[j])]), colour);
        vertex(world(frames[j]), colour);
      }
  }
  // Each joint's x, y, z axes in red, green, blue.
  void axes(const std::vector<RigidFrame>& frames, float length) {
    for (const RigidFrame& frame : frames) {
      const glm::vec3 origin = world(frame);
      for (int a = 0; a < 3; ++a) {
        glm::vec3 axis(0.0f);
        axis[a] = length;
        glm::vec4 colour(0.15f, 0.15f, 0.15f, 1.0f);
        colour[a] = 0.95f;
        vertex(origin, colour);
        vertex(glm::vec3(placement_ * glm::vec4(transform_point(frame, axis), 1.0f)), colour);
      }
    }
  }
  std::size_t floats() const { return static_cast<std::size_t>(out_ - start_); }

 private:
  float* start_;
  float* out_;
  glm::mat4 placement_;
};

}  // namespace

SkeletonOverlay::SkeletonOverlay()
    : vao_(generate<VertexArray>(glGenVertexArrays)), vbo_(generate<Buffer>(glGenBuffers)) {
  ProgramDesc lines;
  lines.stages = {{GL_VERTEX_SHADER, &shader_source("overlay.vert")},
                  {GL_GEOMETRY_SHADER, &shader_source("overlay_line.geom")},
                  {GL_FRAGMENT_SHADER, &shader_source("overlay_line.frag")}};
  lines_ = ShaderProgram(lines);
  lines_view_projection_ = lines_.uniform(overlay_uniform::view_projection);
  lines_viewport_ = lines_.uniform(overlay_uniform::viewport_size);
  lines_width_ = lines_.uniform(overlay_uniform::line_width);

  ProgramDesc points;
  points.stages = {{GL_VERTEX_SHADER, &shader_source("overlay.vert")},
                   {GL_FRAGMENT_SHADER, &shader_source("overlay_point.frag")}};
  points_ = ShaderProgram(points);
  points_view_projection_ = points_.uniform(overlay_uniform::view_projection);
  points_size_ = points_.uniform(overlay_uniform::point_size);

  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  glEnableVertexAttribArray(overlay_attribute::position);
  glVertexAttribPointer(overlay_attribute::position, 3, GL_FLOAT, GL_FALSE, kOverlayFloats * sizeof(float), nullptr);
  glEnableVertexAttribArray(overlay_attribute::colour);
  glVertexAttribPointer(overlay_attribute::colour, 4, GL_FLOAT, GL_FALSE, kOverlayFloats * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

std::size_t SkeletonOverlay::floats_for(int joints) {
  const auto j = static_cast<std::size_t>(joints);
  return 2 * (2 * j + 6 * j + j) * kOverlayFloats;
}

void SkeletonOverlay::upload(const std::vector<float>& scratch, std::size_t floats) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  if (floats > capacity_) {
    capacity_ = scratch.size();
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(floats * sizeof(float)), scratch.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SkeletonOverlay::draw(const Model& model, const Pose& pose, const glm::mat4& placement, const DisplayOptions& d,
                           float axis_length, std::vector<float>& scratch, const glm::mat4& view_projection,
                           glm::ivec2 viewport) {
  const std::vector<int>& parents = model.skeleton.parents;
  OverlayWriter out(scratch.data(), placement);
  if (d.bind_ghost) out.bones(model.bind_global, parents, kBindGhostColour);
  if (d.skeleton) out.bones(pose.global, parents, kBoneColour);
  if (d.joint_axes) out.axes(pose.global, axis_length);
  const std::size_t line_floats = out.floats();
  if (d.skeleton || d.bind_ghost)
    for (std::size_t j = 0; j < parents.size(); ++j) {
      if (d.bind_ghost) out.vertex(out.world(model.bind_global[j]), kBindGhostColour);
      if (d.skeleton) out.vertex(out.world(pose.global[j]), parents[j] < 0 ? kRootJointColour : kJointColour);
    }
  submit(scratch, line_floats, out.floats(), view_projection, viewport);
}

void SkeletonOverlay::draw_bones(std::span<const glm::vec3> ends, const glm::mat4& placement,
                                 std::vector<float>& scratch, const glm::mat4& view_projection, glm::ivec2 viewport) {
  // Each pair's two line vertices and two joint points.
  const std::size_t pairs = std::min(ends.size() / 2, scratch.size() / (4 * kOverlayFloats));
  OverlayWriter out(scratch.data(), placement);
  for (std::size_t i = 0; i < 2 * pairs; ++i) out.vertex(out.world(ends[i]), kBoneColour);
  const std::size_t line_floats = out.floats();
  for (std::size_t i = 0; i < 2 * pairs; ++i) out.vertex(out.world(ends[i]), kJointColour);
  submit(scratch, line_floats, out.floats(), view_projection, viewport);
}

void SkeletonOverlay::submit(const std::vector<float>& scratch, std::size_t line_floats, std::size_t total_floats,
                             const glm::mat4& view_projection, glm::ivec2 viewport) {
  upload(scratch, total_floats);
  const float scale = std::max(1.0f, static_cast<float>(viewport.y) / 600.0f);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(vao_.get());
  if (line_floats > 0) {
    lines_.use();
    glUniformMatrix4fv(lines_view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniform2f(lines_viewport_, static_cast<float>(std::max(viewport.x, 1)),
                static_cast<float>(std::max(viewport.y, 1)));
    glUniform1f(lines_width_, 2.5f * scale);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(line_floats / kOverlayFloats));
  }
  if (total_floats > line_floats) {
    points_.use();
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUniformMatrix4fv(points_view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniform1f(points_size_, 9.0f * scale);
    glDrawArrays(GL_POINTS, static_cast<GLint>(line_floats / kOverlayFloats),
                 static_cast<GLsizei>((total_floats - line_floats) / kOverlayFloats));
    glDisable(GL_PROGRAM_POINT_SIZE);
  }
  glEnable(GL_DEPTH_TEST);
}

}  // namespace skinlab::gpu
