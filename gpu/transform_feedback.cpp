#include "gpu/transform_feedback.hpp"

namespace skinlab::gpu {

namespace {

void read_buffer(const Buffer& buffer, GLsizeiptr bytes, std::vector<glm::vec3>& out) {
  glBindBuffer(GL_COPY_READ_BUFFER, buffer.get());
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, bytes, out.data());
}

}  // namespace

void FeedbackBuffers::capture(const MeshBuffers& mesh, std::vector<glm::vec3>& positions,
                              std::vector<glm::vec3>& normals) {
  const std::size_t n = mesh.vertex_count();
  const auto bytes = static_cast<GLsizeiptr>(n * sizeof(glm::vec3));
  if (!positions_) {
    for (Buffer* b : {&positions_, &normals_}) {
      *b = generate<Buffer>(glGenBuffers);
      glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, b->get());
      glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    }
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  }
  mesh.bind_rest();
  glEnable(GL_RASTERIZER_DISCARD);
  // GL 3.3 has only the default transform feedback object: bind its targets each time.
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, positions_.get());
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 1, normals_.get());
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  glEndTransformFeedback();
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 1, 0);
  glDisable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(0);

  positions.resize(n);
  normals.resize(n);
  read_buffer(positions_, bytes, positions);
  read_buffer(normals_, bytes, normals);
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
}

}  // namespace skinlab::gpu
