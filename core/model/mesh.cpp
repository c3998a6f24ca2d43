#include "core/model/mesh.hpp"

#include <algorithm>

namespace skinlab {

Bounds compute_bounds(const std::vector<glm::vec3>& points) {
  if (points.empty()) return {};
  Bounds b{points[0], points[0]};
  for (const glm::vec3& p : points) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

std::vector<glm::vec3> compute_vertex_normals(const std::vector<glm::vec3>& positions,
                                              const std::vector<std::uint32_t>& indices) {
  std::vector<glm::vec3> normals;
  compute_vertex_normals(positions, indices, normals);
  return normals;
}

void compute_vertex_normals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                            std::vector<glm::vec3>& normals) {
  normals.assign(positions.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::vec3& a = positions[indices[i]];
    const glm::vec3& b = positions[indices[i + 1]];
    const glm::vec3& c = positions[indices[i + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);  // length = twice the area
    normals[indices[i]] += n;
    normals[indices[i + 1]] += n;
    normals[indices[i + 2]] += n;
  }
  for (glm::vec3& n : normals) {
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

}  // namespace skinlab
