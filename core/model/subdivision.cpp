#include "core/model/subdivision.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace skinlab {

namespace {

// The mean of rows a and b of `w`, the kMaxInfluences largest weights kept and scaled to sum 1.
void set_mean_row(SkinWeights& w, std::size_t a, std::size_t b, std::size_t out) {
  std::vector<std::pair<float, int>> merged;  // (weight, joint)
  for (const std::size_t v : {a, b})
    for (std::size_t i = 0; i < kMaxInfluences; ++i) {
      const int joint = w.joints[v * kMaxInfluences + i];
      const float weight = 0.5f * w.weights[v * kMaxInfluences + i];
      if (weight == 0.0f) continue;
      const auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& e) { return e.second == joint; });
      if (it != merged.end()) it->first += weight;
      else merged.push_back({weight, joint});
    }
  std::sort(merged.begin(), merged.end(), std::greater<>());
  merged.resize(std::min<std::size_t>(merged.size(), kMaxInfluences));
  float sum = 0.0f;
  for (const auto& e : merged) sum += e.first;
  for (std::size_t i = 0; i < merged.size(); ++i)
    w.set(out, static_cast<int>(i), merged[i].second, merged[i].first / sum);
}

}  // namespace

Model subdivided(const Model& m) {
  Model out = m;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // per new vertex, its edge's ends
  const bool normals = m.mesh.normals.size() == m.mesh.positions.size();
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    const auto [it, fresh] =
        midpoints.try_emplace({key.first, key.second}, static_cast<std::uint32_t>(out.mesh.positions.size()));
    if (fresh) {
      out.mesh.positions.push_back(0.5f * (m.mesh.positions[a] + m.mesh.positions[b]));
      if (normals) out.mesh.normals.push_back(glm::normalize(m.mesh.normals[a] + m.mesh.normals[b] + glm::vec3(1e-6f)));
      edges.push_back({a, b});
    }
    return it->second;
  };
  out.mesh.indices.clear();
  for (std::size_t t = 0; t + 2 < m.mesh.indices.size(); t += 3) {
    const std::uint32_t a = m.mesh.indices[t], b = m.mesh.indices[t + 1], c = m.mesh.indices[t + 2];
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.mesh.indices.insert(out.mesh.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  const std::size_t old = m.mesh.vertex_count();
  out.weights.resize(out.mesh.positions.size());
  std::copy(m.weights.joints.begin(), m.weights.joints.end(), out.weights.joints.begin());
  std::copy(m.weights.weights.begin(), m.weights.weights.end(), out.weights.weights.begin());
  for (std::size_t v = old; v < out.mesh.positions.size(); ++v)
    set_mean_row(out.weights, edges[v - old].first, edges[v - old].second, v);
  out.mesh.uvs.clear();
  out.submeshes.clear();  // their index ranges no longer hold
  return out;
}

}  // namespace skinlab
