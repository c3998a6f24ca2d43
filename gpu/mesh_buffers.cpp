#include "gpu/mesh_buffers.hpp"

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

GLsizeiptr bytes(std::size_t count, std::size_t size) { return static_cast<GLsizeiptr>(count * size); }

// Positions then normals in one buffer; attributes 0 and 1 of the bound VAO.
void point_position_normal(GLuint vbo, std::size_t vertex_count) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glEnableVertexAttribArray(attribute::position);
  glVertexAttribPointer(attribute::position, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glEnableVertexAttribArray(attribute::normal);
  glVertexAttribPointer(attribute::normal, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3),
                        reinterpret_cast<const void*>(vertex_count * sizeof(glm::vec3)));
}

// The rest mesh's positions then normals into `vbo`.
void fill_position_normal(const Buffer& vbo, GLenum usage, const Mesh& mesh) {
  const GLsizeiptr half = bytes(mesh.vertex_count(), sizeof(glm::vec3));
  glBindBuffer(GL_ARRAY_BUFFER, vbo.get());
  glBufferData(GL_ARRAY_BUFFER, 2 * half, nullptr, usage);
  glBufferSubData(GL_ARRAY_BUFFER, 0, half, mesh.positions.data());
  glBufferSubData(GL_ARRAY_BUFFER, half, half, mesh.normals.data());
}

// Attributes 2 to 6 of the bound VAO: uv, then kMaxInfluences (joint, weight) pairs a
// vertex, each array as two attributes: the first kInfluencesA, then the other kInfluencesB.
void point_uv_joints_weights(GLuint uv_vbo, GLuint joint_vbo, GLuint weight_vbo) {
  const GLsizei joint_stride = kMaxInfluences * sizeof(std::int32_t);
  const GLsizei weight_stride = kMaxInfluences * sizeof(float);
  glBindBuffer(GL_ARRAY_BUFFER, uv_vbo);
  glEnableVertexAttribArray(attribute::uv);
  glVertexAttribPointer(attribute::uv, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
  // Joint indices stay integers: glVertexAttribIPointer, read as ivec4 + JOINTS_B_TYPE.
  glBindBuffer(GL_ARRAY_BUFFER, joint_vbo);
  glEnableVertexAttribArray(attribute::joints_a);
  glVertexAttribIPointer(attribute::joints_a, kInfluencesA, GL_INT, joint_stride, nullptr);
  glEnableVertexAttribArray(attribute::joints_b);
  glVertexAttribIPointer(attribute::joints_b, kInfluencesB, GL_INT, joint_stride,
                         reinterpret_cast<const void*>(kInfluencesA * sizeof(std::int32_t)));
  glBindBuffer(GL_ARRAY_BUFFER, weight_vbo);
  glEnableVertexAttribArray(attribute::weights_a);
  glVertexAttribPointer(attribute::weights_a, kInfluencesA, GL_FLOAT, GL_FALSE, weight_stride, nullptr);
  glEnableVertexAttribArray(attribute::weights_b);
  glVertexAttribPointer(attribute::weights_b, kInfluencesB, GL_FLOAT, GL_FALSE, weight_stride,
                        reinterpret_cast<const void*>(kInfluencesA * sizeof(float)));
}

}  // namespace

MeshBuffers::MeshBuffers(const Mesh& mesh, const SkinWeights& weights) {
  const std::size_t n = mesh.vertex_count();
  if (mesh.normals.size() != n || weights.vertex_count() != n)
    throw Error("mesh buffers: normals or weights do not match the " + std::to_string(n) + " vertices");
  vertex_count_ = n;
  index_count_ = mesh.indices.size();

  rest_vao_ = generate<VertexArray>(glGenVertexArrays);
  deformed_vao_ = generate<VertexArray>(glGenVertexArrays);
  for (Buffer* b : {&rest_vbo_, &deformed_vbo_, &uv_vbo_, &joint_vbo_, &weight_vbo_, &ebo_})
    *b = generate<Buffer>(glGenBuffers);

  fill_position_normal(rest_vbo_, GL_STATIC_DRAW, mesh);
  fill_position_normal(deformed_vbo_, GL_DYNAMIC_DRAW, mesh);

  glBindBuffer(GL_ARRAY_BUFFER, uv_vbo_.get());
  if (mesh.uvs.size() == n) {
    glBufferData(GL_ARRAY_BUFFER, bytes(n, sizeof(glm::vec2)), mesh.uvs.data(), GL_STATIC_DRAW);
  } else {
    const std::vector<glm::vec2> zeros(n, glm::vec2(0.0f));
    glBufferData(GL_ARRAY_BUFFER, bytes(n, sizeof(glm::vec2)), zeros.data(), GL_STATIC_DRAW);
  }
  glBindBuffer(GL_ARRAY_BUFFER, joint_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, bytes(weights.joints.size(), sizeof(std::int32_t)), weights.joints.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, weight_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, bytes(weights.weights.size(), sizeof(float)), weights.weights.data(), GL_STATIC_DRAW);

  for (const GLuint vao : {rest_vao_.get(), deformed_vao_.get()}) {
    glBindVertexArray(vao);
    point_position_normal(vao == rest_vao_.get() ? rest_vbo_.get() : deformed_vbo_.get(), n);
    point_uv_joints_weights(uv_vbo_.get(), joint_vbo_.get(), weight_vbo_.get());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_.get());
    if (vao == rest_vao_.get())
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, bytes(index_count_, sizeof(std::uint32_t)), mesh.indices.data(),
                   GL_STATIC_DRAW);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("mesh upload");
}

void MeshBuffers::update_deformed(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals) {
  if (positions.size() != vertex_count_ || normals.size() != vertex_count_)
    throw Error("mesh buffers: update with " + std::to_string(positions.size()) + " vertices, expected " +
                std::to_string(vertex_count_));
  const GLsizeiptr half = bytes(vertex_count_, sizeof(glm::vec3));
  glBindBuffer(GL_ARRAY_BUFFER, deformed_vbo_.get());
  glBufferSubData(GL_ARRAY_BUFFER, 0, half, positions.data());
  glBufferSubData(GL_ARRAY_BUFFER, half, half, normals.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshBuffers::update_weights(const SkinWeights& weights) {
  if (weights.vertex_count() != vertex_count_)
    throw Error("mesh buffers: weights for " + std::to_string(weights.vertex_count()) + " vertices, expected " +
                std::to_string(vertex_count_));
  glBindBuffer(GL_ARRAY_BUFFER, joint_vbo_.get());
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes(weights.joints.size(), sizeof(std::int32_t)), weights.joints.data());
  glBindBuffer(GL_ARRAY_BUFFER, weight_vbo_.get());
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes(weights.weights.size(), sizeof(float)), weights.weights.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshBuffers::set_centres(std::span<const glm::vec3> centres) {
  if (centres.size() != vertex_count_)
    throw Error("mesh buffers: " + std::to_string(centres.size()) + " centres of rotation, expected " +
                std::to_string(vertex_count_));
  if (!has_centres()) centre_vbo_ = generate<Buffer>(glGenBuffers);
  glBindVertexArray(rest_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, centre_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, bytes(centres.size(), sizeof(glm::vec3)), centres.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(attribute::centre);
  glVertexAttribPointer(attribute::centre, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("centres of rotation upload");
}

void MeshBuffers::bind_rest() const { glBindVertexArray(rest_vao_.get()); }
void MeshBuffers::bind_deformed() const { glBindVertexArray(deformed_vao_.get()); }

void MeshBuffers::draw_triangles() const { draw_triangles(0, index_count_); }

void MeshBuffers::draw_triangles(std::size_t first, std::size_t count) const {
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
}

}  // namespace skinlab::gpu
