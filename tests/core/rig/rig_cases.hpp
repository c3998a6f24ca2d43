#pragma once
// Meshes and skeletons built by the tests of the automatic weights: boxes whose faces
// have vertices of their own (every box edge is a seam of duplicated vertices),
// single triangles, bones from joint positions; and the checks every computed set
// of weights must pass.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "core/rig/weight_method.hpp"

namespace rig_test {

using namespace skinlab;

struct RigCase {
  Mesh mesh;
  std::vector<int> parents;
  std::vector<RigidFrame> bind;  // unrotated frames at the joints' positions

  void joint(int parent, glm::vec3 at) {
    parents.push_back(parent);
    bind.push_back({glm::quat(1.0f, 0.0f, 0.0f, 0.0f), at});
  }
  ComputedWeights weights(WeightMethod m, int threads = 2) const {
    return compute_weights(mesh, parents, bind, m, threads);
  }
};

inline std::uint32_t add_vertex(Mesh& m, glm::vec3 p) {
  m.positions.push_back(p);
  m.normals.push_back(glm::vec3(0.0f, 0.0f, 1.0f));
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

inline void add_triangle(Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  for (const glm::vec3& p : {a, b, c}) m.indices.push_back(add_vertex(m, p));
}

// The box [lo, hi], n x n quads a face, outward; each face its own vertices. `skip`:
// a face left open (0..5: -x, +x, -y, +y, -z, +z), -1 for none.
inline void add_box(Mesh& m, glm::vec3 lo, glm::vec3 hi, int n, int skip = -1) {
  for (int face = 0; face < 6; ++face) {
    if (face == skip) continue;
    const int axis = face / 2;
    const bool positive = face % 2 == 1;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const auto first = static_cast<std::uint32_t>(m.positions.size());
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        glm::vec3 p;
        p[axis] = positive ? hi[axis] : lo[axis];
        p[u] = lo[u] + (hi[u] - lo[u]) * static_cast<float>(i) / static_cast<float>(n);
        p[v] = lo[v] + (hi[v] - lo[v]) * static_cast<float>(j) / static_cast<float>(n);
        add_vertex(m, p);
      }
    const auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * (n + 1) + j); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        if (positive) m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        else m.indices.insert(m.indices.end(), {a, c, b, a, d, c});
      }
  }
}

// The distinct positions of a box's surface grid: 6 n^2 + 2.
inline std::size_t box_points(int n) { return static_cast<std::size_t>(6 * n * n + 2); }

inline double weight_of(const SkinWeights& w, std::size_t v, int joint) {
  double sum = 0.0;
  for (int i = 0; i < kMaxInfluences; ++i)
    if (w.joints[v * kMaxInfluences + static_cast<std::size_t>(i)] == joint)
      sum += w.weights[v * kMaxInfluences + static_cast<std::size_t>(i)];
  return sum;
}

// Every vertex has at least one weight, at most kMaxInfluences, all finite and
// non-negative, on joints of the skeleton, summing to 1 within 1e-6; vertices that
// share a position have the same row, bit for bit.
inline void require_every_vertex_weighted(const Mesh& mesh, const SkinWeights& w, int joints) {
  REQUIRE(w.vertex_count() == mesh.vertex_count());
  std::map<std::tuple<float, float, float>, std::size_t> first;
  std::size_t unweighted = 0, bad = 0, seams_open = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < kMaxInfluences; ++i) {
      const std::size_t k = v * kMaxInfluences + static_cast<std::size_t>(i);
      if (!std::isfinite(w.weights[k]) || w.weights[k] < 0.0f || w.joints[k] < 0 || w.joints[k] >= joints) ++bad;
      sum += w.weights[k];
      count += w.weights[k] > 0.0f;
    }
    if (count == 0) ++unweighted;
    if (std::fabs(sum - 1.0) > 1e-6) ++bad;
    const glm::vec3 p = mesh.positions[v];
    const auto [it, fresh] = first.try_emplace({p.x, p.y, p.z}, v);
    if (!fresh)
      for (int i = 0; i < kMaxInfluences; ++i) {
        const std::size_t a = it->second * kMaxInfluences + static_cast<std::size_t>(i),
                          b = v * kMaxInfluences + static_cast<std::size_t>(i);
        if (w.joints[a] != w.joints[b] || w.weights[a] != w.weights[b]) {
          ++seams_open;
          break;
        }
      }
  }
  CHECK(unweighted == 0);
  CHECK(bad == 0);
  CHECK(seams_open == 0);
}

// The largest difference between two weight sets' weights of any joint at any vertex.
inline double largest_difference(const SkinWeights& a, const SkinWeights& b, int joints) {
  double worst = 0.0;
  for (std::size_t v = 0; v < a.vertex_count(); ++v)
    for (int j = 0; j < joints; ++j) worst = std::max(worst, std::fabs(weight_of(a, v, j) - weight_of(b, v, j)));
  return worst;
}

}  // namespace rig_test
