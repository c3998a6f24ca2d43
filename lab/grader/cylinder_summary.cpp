#include "lab/grader/cylinder_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <unordered_map>

namespace skinlab::grader {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Positions merged where closer than `eps`: one id per distinct point.
struct DistinctPoints {
  std::vector<glm::dvec3> points;
  std::vector<int> id_of_vertex;
};

DistinctPoints merge_points(const std::vector<glm::vec3>& positions, double eps) {
  DistinctPoints d;
  std::map<std::tuple<long, long, long>, std::vector<int>> grid;  // cell -> ids
  auto cell = [eps](double v) { return static_cast<long>(std::floor(v / eps)); };
  for (const glm::vec3& pf : positions) {
    const glm::dvec3 p(pf);
    int found = -1;
    const long cx = cell(p.x), cy = cell(p.y), cz = cell(p.z);
    for (long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long dy = -1; dy <= 1 && found < 0; ++dy)
        for (long dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find({cx + dx, cy + dy, cz + dz});
          if (it == grid.end()) continue;
          for (const int id : it->second)
            if (glm::length(d.points[static_cast<std::size_t>(id)] - p) <= eps) {
              found = id;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(d.points.size());
      d.points.push_back(p);
      grid[{cx, cy, cz}].push_back(found);
    }
    d.id_of_vertex.push_back(found);
  }
  return d;
}

// Sorted values grouped where neighbours are within `eps`: each group's mean.
std::vector<double> clusters(std::vector<double> values, double eps) {
  std::sort(values.begin(), values.end());
  std::vector<double> out;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= values.size(); ++i)
    if (i == values.size() || values[i] - values[i - 1] > eps) {
      double sum = 0;
      for (std::size_t k = start; k < i; ++k) sum += values[k];
      out.push_back(sum / static_cast<double>(i - start));
      start = i;
    }
  return out;
}

struct Range {
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
  std::vector<double> values() const {
    return min <= max ? std::vector<double>{min, max} : std::vector<double>{kNaN, kNaN};
  }
};

}  // namespace

Output cylinder_summary(const ::lab::mesh_skinned& mesh, float radius, float length, int samples_around,
                        int samples_along) {
  const double r = radius, L = length;
  const double eps = 1e-5 * (r + L);
  Output out;

  std::size_t bad_indices = 0;
  for (const glm::uvec3& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) bad_indices += t[c] >= mesh.positions.size();
  out.add_number("triangle indices past the last vertex", static_cast<double>(bad_indices), 0.0);

  const DistinctPoints d = merge_points(mesh.positions, eps);
  Range axis_distance, height;
  for (const glm::dvec3& p : d.points) {
    axis_distance.add(std::hypot(p.x, p.y));
    height.add(p.z);
  }
  out.add("distance of the vertices to the z axis (min, max)", axis_distance.values(), eps);
  out.add("height z of the vertices (min, max)", height.values(), eps);

  // Rings: the distinct heights, their spacing, and each ring's vertices.
  std::vector<double> zs;
  for (const glm::dvec3& p : d.points) zs.push_back(p.z);
  const std::vector<double> rings = clusters(zs, eps);
  out.add_number("rings (distinct heights)", static_cast<double>(rings.size()), 0.0);
  Range spacing;
  for (std::size_t i = 1; i < rings.size(); ++i) spacing.add(rings[i] - rings[i - 1]);
  out.add("spacing between rings (min, max)", spacing.values(), eps);
  std::vector<std::vector<double>> ring_angles(rings.size());
  for (const glm::dvec3& p : d.points) {
    const auto ring = std::lower_bound(rings.begin(), rings.end(), p.z - eps) - rings.begin();
    if (static_cast<std::size_t>(ring) < rings.size())
      ring_angles[static_cast<std::size_t>(ring)].push_back(std::atan2(p.y, p.x) * 180.0 / std::numbers::pi);
  }
  Range per_ring, step;
  for (std::vector<double>& a : ring_angles) {
    per_ring.add(static_cast<double>(a.size()));
    std::sort(a.begin(), a.end());
    for (std::size_t k = 0; k < a.size(); ++k) step.add(k + 1 < a.size() ? a[k + 1] - a[k] : a[0] + 360.0 - a[k]);
  }
  out.add("vertices per ring (min, max)", per_ring.values(), 0.0);
  out.add("angle in degrees between neighbours on a ring (min, max)", step.values(), 1e-3);

  // Triangles on the merged vertices: degenerate, inward, edges, area.
  const std::size_t n = mesh.positions.size();
  std::size_t degenerate = 0, inward = 0;
  double area = 0.0;
  std::map<std::pair<int, int>, int> edges;
  for (const glm::uvec3& t : mesh.triangles) {
    if (t.x >= n || t.y >= n || t.z >= n) continue;
    const int a = d.id_of_vertex[t.x], b = d.id_of_vertex[t.y], c = d.id_of_vertex[t.z];
    const glm::dvec3 pa = d.points[static_cast<std::size_t>(a)], pb = d.points[static_cast<std::size_t>(b)],
                     pc = d.points[static_cast<std::size_t>(c)];
    const glm::dvec3 normal = glm::cross(pb - pa, pc - pa);
    const double twice_area = glm::length(normal);
    if (a == b || b == c || a == c || twice_area <= eps * eps) {
      ++degenerate;
      continue;
    }
    area += 0.5 * twice_area;
    const glm::dvec3 centre = (pa + pb + pc) / 3.0;
    if (glm::dot(normal, glm::dvec3(centre.x, centre.y, 0.0)) < 0.0) ++inward;
    for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      ++edges[{std::min(u, v), std::max(u, v)}];
  }
  std::size_t single = 0, crowded = 0;
  for (const auto& [edge, count] : edges) {
    single += count == 1;
    crowded += count >= 3;
  }
  out.add_number("degenerate triangles", static_cast<double>(degenerate), 0.0);
  out.add_number("triangles wound inward (clockwise seen from outside)", static_cast<double>(inward), 0.0);
  out.add_number("edges on one triangle only (the two rims)", static_cast<double>(single), 0.0);
  out.add_number("edges on three triangles or more", static_cast<double>(crowded), 0.0);
  const double tube = samples_around * 2.0 * r * std::sin(std::numbers::pi / samples_around) * L;
  (void)samples_along;
  out.add_number("area of the triangles", area, 1e-4 * tube);
  return out;
}

}  // namespace skinlab::grader
