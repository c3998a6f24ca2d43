#include "app/viewer/silhouette.hpp"

#include <algorithm>
#include <tuple>

#include "core/analysis/deformation_measures.hpp"

namespace skinlab::viewer {

Silhouette::Silhouette(std::span<const glm::vec3> rest, std::span<const std::uint32_t> indices)
    : triangles_(indices.begin(), indices.end()) {
  const std::vector<std::uint32_t> weld = weld_by_position(rest);
  // Every triangle's three edges by their welded ends, sorted so that an edge's
  // triangles lie side by side.
  struct Side {
    std::uint32_t lo, hi;  // welded ends
    std::uint32_t a, b;    // as given
    std::int32_t triangle;
  };
  std::vector<Side> sides;
  sides.reserve(triangles_.size());
  for (std::size_t t = 0; t + 2 < triangles_.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles_[t + static_cast<std::size_t>(k)],
                          b = triangles_[t + static_cast<std::size_t>((k + 1) % 3)];
      const std::uint32_t wa = weld[a], wb = weld[b];
      if (wa == wb) continue;  // a degenerate edge
      sides.push_back({std::min(wa, wb), std::max(wa, wb), a, b, static_cast<std::int32_t>(t / 3)});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle);
  });
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
    // One triangle: a hole's edge; two: an edge between them; more: not a surface there, left out.
    if (j - i == 1) edges_.push_back({sides[i].a, sides[i].b, sides[i].triangle, -1});
    if (j - i == 2) edges_.push_back({sides[i].a, sides[i].b, sides[i].triangle, sides[i + 1].triangle});
    i = j;
  }
  faces_eye_.resize(triangle_count());
}

void Silhouette::find(std::span<const glm::vec3> positions, const glm::vec3& eye,
                      std::vector<std::pair<std::uint32_t, std::uint32_t>>& out) {
  out.clear();
  for (std::size_t t = 0; t < triangle_count(); ++t) {
    const glm::vec3& a = positions[triangles_[3 * t]];
    const glm::vec3 n = glm::cross(positions[triangles_[3 * t + 1]] - a, positions[triangles_[3 * t + 2]] - a);
    faces_eye_[t] = glm::dot(n, eye - a) > 0.0f;
  }
  for (const Edge& e : edges_)
    if (e.t1 < 0 || faces_eye_[static_cast<std::size_t>(e.t0)] != faces_eye_[static_cast<std::size_t>(e.t1)])
      out.emplace_back(e.a, e.b);
}

}  // namespace skinlab::viewer
