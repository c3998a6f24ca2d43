#pragma once
// A mesh's outline as an eye sees it: the edges between a triangle that faces the
// eye and one that faces away, and the edges of the mesh's holes (an open tube's
// ends). The split view draws one method's outline over the other's half, so that
// the two silhouettes can be compared where they differ (the DQS knob against the
// CoR round at a bent elbow). Texture seams are welded first (weld_by_position): a
// seam is no outline.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace skinlab::viewer {

class Silhouette {
 public:
  Silhouette() = default;
  // The edges of `indices` (triangles) over `rest` positions, welded.
  Silhouette(std::span<const glm::vec3> rest, std::span<const std::uint32_t> indices);

  // The outline edges of the mesh at `positions` (the rest mesh's vertices, moved)
  // seen from `eye`, as pairs of vertex indices into `out` (cleared first).
  // Allocates nothing once `out` has held as many.
  void find(std::span<const glm::vec3> positions, const glm::vec3& eye,
            std::vector<std::pair<std::uint32_t, std::uint32_t>>& out);

  std::size_t triangle_count() const { return triangles_.size() / 3; }

 private:
  struct Edge {
    std::uint32_t a, b;   // vertex indices (as given: the positions read are theirs)
    std::int32_t t0, t1;  // the triangles on either side; t1 = -1 on a hole's edge
  };
  std::vector<std::uint32_t> triangles_;
  std::vector<Edge> edges_;
  std::vector<std::uint8_t> faces_eye_;  // per triangle, scratch of find()
};

}  // namespace skinlab::viewer
