#include "core/rig/heat_diffusion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/error.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab {

namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
constexpr int kBlock = 8;  // right-hand sides solved together

// The factor's solve (A = P^T L D L^T P) for kBlock right-hand sides at once, each
// column's arithmetic in the same order as alone: reading the factor, which is what
// a solve costs (the 130k-point factor is far larger than the caches), once per
// block instead of once per joint. `x` is row-major, n x kBlock, and holds b on entry.
void solve_block(const Factor& f, std::vector<double>& x, std::vector<double>& y) {
  const auto& L = f.matrixL().nestedExpression();
  const auto n = static_cast<std::size_t>(L.cols());
  const int* p = f.permutationP().indices().data();
  const int* outer = L.outerIndexPtr();
  const int* inner = L.innerIndexPtr();
  const double* value = L.valuePtr();
  const auto& d = f.vectorD();
  y.resize(x.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < kBlock; ++c) y[static_cast<std::size_t>(p[i]) * kBlock + c] = x[i * kBlock + c];
  for (std::size_t j = 0; j < n; ++j) {  // L (unit lower), column by column
    const double* yj = &y[j * kBlock];
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const auto i = static_cast<std::size_t>(inner[k]);
      if (i <= j) continue;
      double* yi = &y[i * kBlock];
      for (int c = 0; c < kBlock; ++c) yi[c] -= value[k] * yj[c];
    }
  }
  for (std::size_t j = 0; j < n; ++j)
    for (int c = 0; c < kBlock; ++c) y[j * kBlock + c] /= d[static_cast<Eigen::Index>(j)];
  for (std::size_t j = n; j-- > 0;) {  // L^T (unit upper), row by row
    double* yj = &y[j * kBlock];
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const auto i = static_cast<std::size_t>(inner[k]);
      if (i <= j) continue;
      const double* yi = &y[i * kBlock];
      for (int c = 0; c < kBlock; ++c) yj[c] -= value[k] * yi[c];
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < kBlock; ++c) x[i * kBlock + c] = y[static_cast<std::size_t>(p[i]) * kBlock + c];
}

}  // namespace

std::vector<std::uint32_t> surface_pieces(const RigSurface& s, std::uint32_t& piece_count) {
  const auto n = static_cast<std::uint32_t>(s.points.size());
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& t : s.triangles)
    for (int k = 1; k < 3; ++k) {
      const std::uint32_t a = find_root(parent, t[0]), b = find_root(parent, t[static_cast<std::size_t>(k)]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::uint32_t> piece(n), number(n, UINT32_MAX);
  piece_count = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t r = find_root(parent, i);
    if (number[r] == UINT32_MAX) number[r] = piece_count++;
    piece[i] = number[r];
  }
  return piece;
}

std::vector<std::vector<JointWeight>> diffuse_heat(const RigSurface& s, const HeatSources& src, int threads,
                                                   WeightsProgress& progress, const HeatProgressShares& shares) {
  const std::size_t n = s.points.size();
  std::vector<std::vector<JointWeight>> rows(n);
  if (n == 0) return rows;
  progress.begin(WeightsPhase::factorization, shares.factorization, shares.solve);
  // The stiffness matrix L (cotangent weights, clamped) and the lumped areas.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(s.triangles.size() * 12 + n);
  std::vector<double> area(n, 0.0), diagonal(n, 0.0);
  for (const auto& t : s.triangles) {
    const glm::dvec3 p[3] = {s.points[t[0]], s.points[t[1]], s.points[t[2]]};
    const double twice_area = glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    for (int k = 0; k < 3; ++k) {
      area[t[static_cast<std::size_t>(k)]] += twice_area / 6.0;
      // The angle at corner k, opposite the edge (a, b).
      const glm::dvec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double cross = glm::length(glm::cross(u, v));
      const double dot = glm::dot(u, v);
      const double cot = cross > 0.0 ? dot / cross : (dot > 0.0 ? kMaxCotangent : 0.0);
      const double w = 0.5 * std::clamp(cot, 0.0, kMaxCotangent);
      if (w == 0.0) continue;
      const std::uint32_t a = t[static_cast<std::size_t>((k + 1) % 3)], b = t[static_cast<std::size_t>((k + 2) % 3)];
      entries.emplace_back(static_cast<int>(std::max(a, b)), static_cast<int>(std::min(a, b)), -w);
      diagonal[a] += w;
      diagonal[b] += w;
    }
  }
  std::vector<double> heat(n, 0.0);  // M_ii H_ii
  for (std::size_t i = 0; i < n; ++i) {
    if (src.distance[i] > 0.0) {
      const double d = std::max(src.distance[i], kMinDistance);
      heat[i] = kHeatC * std::max(area[i], kMinArea) / (d * d);
    }
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), diagonal[i] + heat[i]);
  }
  Eigen::SparseMatrix<double> K(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  K.setFromTriplets(entries.begin(), entries.end());  // duplicates summed, lower triangle
  entries = {};
  const Factor ldlt(K);
  if (ldlt.info() != Eigen::Success) throw Error("bone heat: the heat equation could not be factored");
  progress.advance();

  // The joints that heat some point, each solved alone.
  std::vector<std::vector<std::uint32_t>> heated(static_cast<std::size_t>(s.joint_count));
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t k = src.first[i]; k < src.first[i + 1]; ++k)
      heated[static_cast<std::size_t>(src.joint[k])].push_back(i);
  std::vector<int> joints;
  for (int j = 0; j < s.joint_count; ++j)
    if (!heated[static_cast<std::size_t>(j)].empty()) joints.push_back(j);
  std::vector<std::vector<double>> solution(joints.size());
  ThreadPool pool(std::max(1, threads));
  const std::size_t blocks = (joints.size() + kBlock - 1) / kBlock;
  progress.begin(WeightsPhase::solve, shares.solve, shares.end, blocks);
  pool.run_chunks(pool.size(), blocks, 1, [&](std::size_t begin, std::size_t end) {
    std::vector<double> x, y;
    for (std::size_t block = begin; block < end; ++block) {
      x.assign(n * kBlock, 0.0);
      const std::size_t first = block * kBlock, last = std::min(joints.size(), first + kBlock);
      for (std::size_t c = first; c < last; ++c) {
        const int j = joints[c];
        for (const std::uint32_t i : heated[static_cast<std::size_t>(j)])
          for (std::uint32_t k = src.first[i]; k < src.first[i + 1]; ++k)
            if (src.joint[k] == j) x[i * kBlock + (c - first)] += heat[i] * src.share[k];
      }
      solve_block(ldlt, x, y);
      for (std::size_t c = first; c < last; ++c) {
        solution[c].resize(n);
        for (std::size_t i = 0; i < n; ++i) solution[c][i] = x[i * kBlock + (c - first)];
      }
      progress.advance();
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<JointWeight>& row = rows[i];
    for (std::size_t c = 0; c < joints.size(); ++c) {
      const double w = solution[c][i];
      if (w > 0.0 && std::isfinite(w)) row.push_back({w, joints[c]});
    }
    keep_largest(row);
  }
  return rows;
}

SkinWeights rows_to_vertices(const RigSurface& s, const std::vector<std::vector<JointWeight>>& rows) {
  SkinWeights w;
  w.resize(s.point_of.size());
  for (std::size_t v = 0; v < s.point_of.size(); ++v) {
    const std::vector<JointWeight>& row = rows[s.point_of[v]];
    for (std::size_t k = 0; k < row.size(); ++k)
      w.set(v, static_cast<int>(k), row[k].joint, static_cast<float>(row[k].weight));
  }
  return w;
}

}  // namespace skinlab
