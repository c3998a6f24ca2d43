// The body: the implicit field polygonized, with weights from the shapes it is made of.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "tools/catgen/asset.hpp"
#include "tools/catgen/surface.hpp"

namespace catgen {

glm::dvec2 body_uv(const dvec3& p) {
  return {(p.z - kZ0) / (kZ1 - kZ0), kBodyV0 + (1.0 - kBodyV0) * (p.y - kY0) / (kY1 - kY0)};
}

namespace {

// Keeps the `kInfluences` largest entries of a dense row (ties: lower joint first)
// and scales them to sum 1.
std::array<Influence, kInfluences> top_influences(const std::vector<double>& row, int keep) {
  std::vector<int> order(row.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return row[a] > row[b]; });
  std::array<Influence, kInfluences> out{};
  double sum = 0.0;
  for (int i = 0; i < keep; ++i) sum += row[static_cast<std::size_t>(order[i])];
  for (int i = 0; i < keep; ++i) {
    const double w = row[static_cast<std::size_t>(order[i])] / sum;
    if (w < 1e-3) continue;  // dropped: too small to matter, renormalized below
    out[i] = {order[i], w};
  }
  double kept = 0.0;
  for (const Influence& inf : out) kept += inf.weight;
  for (Influence& inf : out) inf.weight /= kept;
  // Largest first; unused slots (0, 0) at the end.
  std::stable_sort(out.begin(), out.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
  for (Influence& inf : out)
    if (inf.weight == 0.0) inf.joint = 0;
  return out;
}

}  // namespace

void add_body(Asset& asset, const Design& design, std::size_t target_triangles) {
  const Field& field = design.body;
  TriMesh mesh = polygonize(field, {-9.0, -1.5, -38.0}, {9.0, 38.5, 30.0}, 0.3);
  decimate(mesh, field, target_triangles);
  relax(mesh, field, 6);

  const auto base = static_cast<std::uint32_t>(asset.positions.size());
  const std::size_t n = mesh.positions.size();
  const std::size_t joints = design.joints.size();

  // Weights: each shape lends its joint exp(-distance / reach); the rows are then
  // averaged with their mesh neighbours a few times, which spreads each change of
  // joint over a band a few triangles wide.
  std::vector<std::vector<double>> dense(n, std::vector<double>(joints, 0.0));
  for (std::size_t v = 0; v < n; ++v)
    for (const Shape& s : field.shapes) {
      if (s.joint < 0) continue;
      const double d = std::max(shape_distance(s, mesh.positions[v]), 0.0);
      dense[v][static_cast<std::size_t>(s.joint)] += std::exp(-d / s.reach);
    }
  for (auto& row : dense) {
    const double sum = std::accumulate(row.begin(), row.end(), 0.0);
    for (double& w : row) w /= sum;
  }
  std::vector<std::vector<std::uint32_t>> ring(n);
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      ring[t[i]].push_back(t[(i + 1) % 3]);
      ring[t[i]].push_back(t[(i + 2) % 3]);
    }
  for (auto& r : ring) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  for (int it = 0; it < 14; ++it) {
    std::vector<std::vector<double>> next = dense;
    for (std::size_t v = 0; v < n; ++v)
      for (std::size_t j = 0; j < joints; ++j) {
        double s = 0.0;
        for (std::uint32_t w : ring[v]) s += dense[w][j];
        next[v][j] = 0.5 * dense[v][j] + 0.5 * s / double(ring[v].size());
      }
    dense = std::move(next);
  }

  for (std::size_t v = 0; v < n; ++v) {
    const dvec3& p = mesh.positions[v];
    asset.positions.push_back(p);
    asset.normals.push_back(glm::normalize(field.gradient(p)));
    asset.uvs.push_back(body_uv(p));
    asset.weights.push_back(top_influences(dense[v], 4));
  }
  for (const auto& t : mesh.triangles) asset.triangles.push_back({base + t[0], base + t[1], base + t[2]});
}

}  // namespace catgen
