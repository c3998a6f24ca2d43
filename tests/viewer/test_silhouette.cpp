// The outline the split view draws of the other half's surface (silhouette.hpp),
// on the cylinder at rest seen from the side: the edges of its two open ends, and
// along its length the edges where its surface turns away from the eye, which lie
// beside the plane through the axis across the view.
#include <catch2/catch.hpp>

#include "app/viewer/silhouette.hpp"
#include "core/model/cylinder.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("silhouette: a tube seen from the side is outlined along its sides and at its ends", "[silhouette]") {
  CylinderParams p;  // radius 4, length 50, 40 around (41 stored: a seam), 40 along
  const Model m = make_cylinder(p);
  Silhouette s(m.mesh.positions, m.mesh.indices);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  // From +x, level with the middle: the surface turns away at y = +-4, x = 0.
  s.find(m.mesh.positions, {200.0f, 0.0f, 25.0f}, edges);
  int ends = 0, sides_up = 0, sides_down = 0;
  const float step = 2.0f * 3.14159265f / static_cast<float>(p.samples_around);
  for (const auto& [a, b] : edges) {
    const glm::vec3 &pa = m.mesh.positions[a], &pb = m.mesh.positions[b];
    if (pa.z == pb.z && (pa.z == 0.0f || pa.z == p.length)) {  // along a ring at an end
      ++ends;
      continue;
    }
    // Along the tube, within one sample's angle of the plane x = 0.
    CHECK(std::abs(pa.x) <= p.radius * std::sin(step) + 1e-4f);
    CHECK(std::abs(pb.x) <= p.radius * std::sin(step) + 1e-4f);
    (pa.y > 0.0f ? sides_up : sides_down) += 1;
  }
  CHECK(ends == 2 * p.samples_around);  // each end ring's edges once: the seam is welded
  // Each side at least one edge per ring interval along the tube.
  CHECK(sides_up >= p.samples_along - 1);
  CHECK(sides_down >= p.samples_along - 1);
  // Seen end on (from +z), the far end's ring and the near one: no side edges.
  s.find(m.mesh.positions, {0.0f, 0.0f, 500.0f}, edges);
  for (const auto& [a, b] : edges) CHECK(m.mesh.positions[a].z == m.mesh.positions[b].z);
}
