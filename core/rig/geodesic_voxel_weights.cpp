#include "core/rig/geodesic_voxel_weights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/rig/heat_diffusion.hpp"
#include "core/rig/heat_weights.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab {

namespace {

constexpr float kUnreached = std::numeric_limits<float>::infinity();

enum class Reach : unsigned char { solid, outside, none };

// Every point's distance to every joint through the grid (kUnreached where none),
// point-major, and how the nearest was reached.
struct PointDistances {
  std::vector<float> distance;  // distance[i * joints + j], in normalized units
  std::vector<Reach> reach;
  double cell = 0.0;
};

struct Grid {
  glm::ivec3 dims{0};
  glm::dvec3 origin{0.0};
  double h = 1.0;
  std::size_t size() const { return static_cast<std::size_t>(dims.x) * dims.y * dims.z; }
  glm::ivec3 cell_of(const glm::dvec3& p) const {
    const glm::dvec3 q = (p - origin) / h;
    return glm::clamp(glm::ivec3(glm::floor(q)), glm::ivec3(0), dims - 1);
  }
  std::size_t index(const glm::ivec3& c) const { return (static_cast<std::size_t>(c.z) * dims.y + c.y) * dims.x + c.x; }
  glm::ivec3 coords(std::size_t i) const {
    const int x = static_cast<int>(i % dims.x);
    const int y = static_cast<int>((i / dims.x) % dims.y);
    return {x, y, static_cast<int>(i / (static_cast<std::size_t>(dims.x) * dims.y))};
  }
  glm::dvec3 centre(const glm::ivec3& c) const { return origin + (glm::dvec3(c) + 0.5) * h; }
  bool inside(const glm::ivec3& c) const {
    return glm::all(glm::greaterThanEqual(c, glm::ivec3(0))) && glm::all(glm::lessThan(c, dims));
  }
};

// Calls visit(p) for points along segment a-b at most `step` apart, both ends included.
template <class Visit>
void sample_segment(const glm::dvec3& a, const glm::dvec3& b, double step, const Visit& visit) {
  const int m = std::max(1, static_cast<int>(std::ceil(glm::length(b - a) / step)));
  for (int i = 0; i <= m; ++i) visit(a + (b - a) * (static_cast<double>(i) / m));
}

PointDistances voxel_distances(const RigSurface& s, int threads, int resolution, WeightsProgress& progress,
                               const GeodesicProgressShares& shares) {
  progress.begin(WeightsPhase::voxels, shares.voxels, shares.distances);
  const std::size_t n = s.points.size();
  const auto joints = static_cast<std::size_t>(s.joint_count);
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (const glm::dvec3& p : s.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  for (const BoneSegment& b : s.bones) {
    lo = glm::min(lo, glm::min(b.from, b.to));
    hi = glm::max(hi, glm::max(b.from, b.to));
  }
  Grid g;
  const double longest = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-9});
  g.h = longest / resolution;
  const int pad = kGeodesicBand + 1;
  for (int k = 0; k < 3; ++k) g.dims[k] = static_cast<int>(std::ceil((hi[k] - lo[k]) / g.h)) + 1 + 2 * pad;
  // Half a cell off the box: an axis-aligned face at the box's side lies mid-cell,
  // not on a cell boundary where float rounding would pick its side.
  g.origin = lo - (static_cast<double>(pad) + 0.5) * g.h;
  const std::size_t cells = g.size();

  // 2. Surface, outside, solid.
  std::vector<unsigned char> surface(cells, 0);
  const double step = g.h / 3.0;
  for (const glm::dvec3& p : s.points) surface[g.index(g.cell_of(p))] = 1;
  for (const auto& t : s.triangles) {
    const glm::dvec3 a = s.points[t[0]], b = s.points[t[1]], c = s.points[t[2]];
    const double longest_edge = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    const int m = std::max(1, static_cast<int>(std::ceil(longest_edge / step)));
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j)
        surface[g.index(
            g.cell_of(a + (b - a) * (static_cast<double>(i) / m) + (c - a) * (static_cast<double>(j) / m)))] = 1;
  }
  std::vector<unsigned char> outside(cells, 0);
  {
    std::vector<std::size_t> queue{0};
    outside[0] = 1;
    const glm::ivec3 faces[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const glm::ivec3 c = g.coords(queue[q]);
      for (const glm::ivec3& f : faces) {
        const glm::ivec3 d = c + f;
        if (!g.inside(d)) continue;
        const std::size_t i = g.index(d);
        if (outside[i] || surface[i]) continue;
        outside[i] = 1;
        queue.push_back(i);
      }
    }
  }
  // The band: outside cells within kGeodesicBand cells (Chebyshev) of the solid, by separable dilation.
  std::vector<unsigned char> near(cells);
  for (std::size_t i = 0; i < cells; ++i) near[i] = !outside[i];
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<unsigned char> next(cells, 0);
    for (std::size_t i = 0; i < cells; ++i) {
      if (!near[i]) continue;
      glm::ivec3 c = g.coords(i);
      for (int o = -kGeodesicBand; o <= kGeodesicBand; ++o) {
        glm::ivec3 d = c;
        d[axis] += o;
        if (g.inside(d)) next[g.index(d)] = 1;
      }
    }
    near = std::move(next);
  }
  // 3. Seeds, per joint: (cell, distance from its centre to the nearest of the joint's bones).
  std::vector<std::vector<std::pair<std::size_t, double>>> seeds(joints);
  for (const BoneSegment& b : s.bones) {
    auto& list = seeds[static_cast<std::size_t>(b.joint)];
    sample_segment(b.from, b.to, step, [&](const glm::dvec3& p) {
      const glm::ivec3 c = g.cell_of(p);
      const std::size_t i = g.index(c);
      const glm::dvec3 centre = g.centre(c);
      const double d = glm::length(centre - nearest_on_segment(b, centre));
      list.push_back({i, d * (outside[i] ? kOutsideCost : 1.0)});
      near[i] = 1;
    });
  }
  // The domain, compactly numbered.
  std::vector<std::uint32_t> id(cells, UINT32_MAX);
  std::vector<std::size_t> cell_of_id;
  for (std::size_t i = 0; i < cells; ++i)
    if (near[i]) {
      id[i] = static_cast<std::uint32_t>(cell_of_id.size());
      cell_of_id.push_back(i);
    }
  const std::size_t domain = cell_of_id.size();
  std::vector<float> cost(domain);
  for (std::size_t k = 0; k < domain; ++k) cost[k] = outside[cell_of_id[k]] ? static_cast<float>(kOutsideCost) : 1.0f;
  // Neighbours: offsets and lengths.
  std::vector<std::pair<glm::ivec3, double>> steps;
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x)
        if (x || y || z) steps.push_back({{x, y, z}, g.h * std::sqrt(static_cast<double>(x * x + y * y + z * z))});
  // Each domain cell's neighbours, once (ids; UINT32_MAX outside the domain).
  std::vector<std::uint32_t> neighbours(domain * 26, UINT32_MAX);
  for (std::size_t k = 0; k < domain; ++k) {
    const glm::ivec3 c = g.coords(cell_of_id[k]);
    for (std::size_t o = 0; o < 26; ++o) {
      const glm::ivec3 d = c + steps[o].first;
      if (g.inside(d)) neighbours[k * 26 + o] = id[g.index(d)];
    }
  }
  // Dijkstra per joint.
  std::vector<std::vector<float>> field(joints);
  ThreadPool pool(std::max(1, threads));
  progress.begin(WeightsPhase::distances, shares.distances, shares.weighting, joints);
  pool.run_chunks(pool.size(), joints, 1, [&](std::size_t begin, std::size_t end) {
    using Entry = std::pair<double, std::uint32_t>;
    std::vector<double> dist;
    for (std::size_t j = begin; j < end; progress.advance(), ++j) {
      if (seeds[j].empty()) continue;
      dist.assign(domain, HUGE_VAL);
      std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
      for (const auto& [cell, d] : seeds[j]) {
        const std::uint32_t k = id[cell];
        if (d < dist[k]) {
          dist[k] = d;
          heap.push({d, k});
        }
      }
      while (!heap.empty()) {
        const auto [d, k] = heap.top();
        heap.pop();
        if (d > dist[k]) continue;
        for (std::size_t o = 0; o < 26; ++o) {
          const std::uint32_t m = neighbours[k * 26 + o];
          if (m == UINT32_MAX) continue;
          const double nd = d + steps[o].second * 0.5 * (cost[k] + cost[m]);
          if (nd < dist[m]) {
            dist[m] = nd;
            heap.push({nd, m});
          }
        }
      }
      field[j].assign(dist.begin(), dist.end());
      for (float& x : field[j])
        if (!std::isfinite(x)) x = kUnreached;
    }
  });
  // Which cells a bone reaches through the solid alone (the report's `direct`).
  std::vector<unsigned char> solid_reach(cells, 0);
  {
    std::vector<std::size_t> queue;
    for (const auto& list : seeds)
      for (const auto& [cell, d] : list)
        if (!outside[cell] && !solid_reach[cell]) solid_reach[cell] = 1, queue.push_back(cell);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const glm::ivec3 c = g.coords(queue[q]);
      for (const auto& st : steps) {
        const glm::ivec3 d = c + st.first;
        if (!g.inside(d)) continue;
        const std::size_t i = g.index(d);
        if (outside[i] || solid_reach[i]) continue;
        solid_reach[i] = 1;
        queue.push_back(i);
      }
    }
  }
  // 4. The points: trilinear blends of the 8 centres around each.
  // A step every kPointsStep points, and one for the weights from the distances.
  constexpr std::size_t kPointsStep = 4096;
  progress.begin(WeightsPhase::weighting, shares.weighting, shares.end, (n + kPointsStep - 1) / kPointsStep + 1);
  PointDistances out;
  out.cell = g.h;
  out.distance.assign(n * joints, kUnreached);
  out.reach.assign(n, Reach::none);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 q = (s.points[i] - g.origin) / g.h - 0.5;
    const glm::ivec3 base(glm::floor(q));
    const glm::dvec3 f = q - glm::dvec3(base);
    std::uint32_t corner[8];
    double blend[8];
    for (int c = 0; c < 8; ++c) {
      const glm::ivec3 o(c & 1, (c >> 1) & 1, (c >> 2) & 1);
      const glm::ivec3 cell = glm::clamp(base + o, glm::ivec3(0), g.dims - 1);
      corner[c] = id[g.index(cell)];
      blend[c] = (o.x ? f.x : 1.0 - f.x) * (o.y ? f.y : 1.0 - f.y) * (o.z ? f.z : 1.0 - f.z);
    }
    bool any = false;
    for (std::size_t j = 0; j < joints; ++j) {
      if (field[j].empty()) continue;
      double sum = 0.0, total = 0.0;
      for (int c = 0; c < 8; ++c) {
        if (corner[c] == UINT32_MAX) continue;
        const float d = field[j][corner[c]];
        if (d == kUnreached) continue;
        sum += blend[c] * d;
        total += blend[c];
      }
      if (total > 0.0) {
        out.distance[i * joints + j] = static_cast<float>(sum / total);
        any = true;
      }
    }
    if (any) out.reach[i] = solid_reach[g.index(g.cell_of(s.points[i]))] ? Reach::solid : Reach::outside;
    if ((i + 1) % kPointsStep == 0 || i + 1 == n) progress.advance();
  }
  return out;
}

// The joints of the bones nearest `p` in a straight line (ties within kTie).
std::vector<int> nearest_joints(const RigSurface& s, const glm::dvec3& p, double& distance) {
  distance = HUGE_VAL;
  for (const BoneSegment& b : s.bones) distance = std::min(distance, glm::length(p - nearest_on_segment(b, p)));
  std::vector<int> out;
  for (const BoneSegment& b : s.bones)
    if (glm::length(p - nearest_on_segment(b, p)) <= distance * (1.0 + kTie) &&
        std::find(out.begin(), out.end(), b.joint) == out.end())
      out.push_back(b.joint);
  return out;
}

// The report's counts of `s` (for `mesh`, on a grid of `grid` cells), no weights yet.
ComputedWeights empty_result(const Mesh& mesh, const RigSurface& s, int grid) {
  ComputedWeights out;
  out.report.vertices = mesh.vertex_count();
  out.report.points = s.points.size();
  out.report.triangles = s.triangles.size();
  out.report.grid = grid;
  return out;
}

void count_reach(WeightsReport& r, Reach reach) {
  if (reach == Reach::solid) ++r.direct;
  else if (reach == Reach::outside) ++r.indirect;
  else ++r.fallback;
}

// Both voxel methods' start: the surface, an empty result and the distances
// through the voxels, each point's reach counted; `weigh(s, pd, out)` then fills
// out's weights (never called without bones: there is nothing to weigh by).
template <class Weigh>
ComputedWeights with_voxel_distances(const Mesh& mesh, std::span<const int> parents,
                                     std::span<const RigidFrame> bind_global, int threads, int grid,
                                     WeightsProgress& progress, const GeodesicProgressShares& shares,
                                     const Weigh& weigh) {
  progress.begin(WeightsPhase::surface, 0.0f, shares.voxels);
  const RigSurface s = make_rig_surface(mesh, parents, bind_global);
  ComputedWeights out = empty_result(mesh, s, grid);
  if (s.bones.empty()) return out;
  const PointDistances pd = voxel_distances(s, threads, grid, progress, shares);
  for (const Reach reach : pd.reach) count_reach(out.report, reach);
  weigh(s, pd, out);
  return out;
}

}  // namespace

ComputedWeights geodesic_voxel_weights(const Mesh& mesh, std::span<const int> parents,
                                       std::span<const RigidFrame> bind_global, int threads, WeightsProgress& progress,
                                       int grid) {
  return with_voxel_distances(mesh, parents, bind_global, threads, grid, progress, kGeodesicProgress,
                              [&progress](const RigSurface& s, const PointDistances& pd, ComputedWeights& out) {
                                const auto joints = static_cast<std::size_t>(s.joint_count);
                                std::vector<std::vector<JointWeight>> rows(s.points.size());
                                for (std::size_t i = 0; i < s.points.size(); ++i) {
                                  if (pd.reach[i] == Reach::none) {
                                    double d = 0.0;
                                    for (const int j : nearest_joints(s, s.points[i], d)) rows[i].push_back({1.0, j});
                                  } else {
                                    for (std::size_t j = 0; j < joints; ++j) {
                                      const float d = pd.distance[i * joints + j];
                                      if (d == kUnreached) continue;
                                      const double cells = std::max(static_cast<double>(d) / pd.cell, 0.5);
                                      const double falloff = (1.0 - kFalloff) * cells + kFalloff * cells * cells;
                                      rows[i].push_back({std::pow(falloff, -kFalloffPower), static_cast<int>(j)});
                                    }
                                  }
                                  keep_largest(rows[i]);
                                }
                                out.weights = rows_to_vertices(s, rows);
                                progress.advance();
                              });
}

ComputedWeights heat_with_geodesic_sources(const Mesh& mesh, std::span<const int> parents,
                                           std::span<const RigidFrame> bind_global, int threads,
                                           WeightsProgress& progress, int grid) {
  return with_voxel_distances(
      mesh, parents, bind_global, threads, grid, progress, kGeodesicSourcesProgress,
      [threads, &progress](const RigSurface& s, const PointDistances& pd, ComputedWeights& out) {
        const auto joints = static_cast<std::size_t>(s.joint_count);
        HeatSources sources;
        for (std::size_t i = 0; i < s.points.size(); ++i) {
          double nearest = HUGE_VAL;
          std::vector<int> chosen;
          if (pd.reach[i] == Reach::none) {
            chosen = nearest_joints(s, s.points[i], nearest);
          } else {
            for (std::size_t j = 0; j < joints; ++j)
              nearest = std::min(nearest, static_cast<double>(pd.distance[i * joints + j]));
            for (std::size_t j = 0; j < joints; ++j)
              if (pd.distance[i * joints + j] <= nearest * (1.0 + kTie)) chosen.push_back(static_cast<int>(j));
          }
          sources.add_point(std::max(nearest, kMinDistance));
          for (const int j : chosen) sources.add_share(j, 1.0 / static_cast<double>(chosen.size()));
        }
        out.weights = rows_to_vertices(s, diffuse_heat(s, sources, threads, progress, kGeodesicSourcesHeatProgress));
        out.report.max_influences = max_influences(out.weights);
      });
}

}  // namespace skinlab
