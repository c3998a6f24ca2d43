#pragma once
// A triangle mesh: positions with their normals and texture coordinates, one
// entry per vertex in the file's (or builder's) order, and triangles as indices.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace skinlab {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<std::uint32_t> indices;  // three per triangle

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  float diagonal() const { return glm::length(max - min); }
};
Bounds compute_bounds(const std::vector<glm::vec3>& points);

// Area-weighted vertex normals of the triangles (for meshes that come without).
std::vector<glm::vec3> compute_vertex_normals(const std::vector<glm::vec3>& positions,
                                              const std::vector<std::uint32_t>& indices);
// The same into `normals`, reusing its storage (the viewer's lab mode, every answer).
void compute_vertex_normals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                            std::vector<glm::vec3>& normals);

}  // namespace skinlab
