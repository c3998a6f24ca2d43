#include "core/rig/heat_weights.hpp"

#include <algorithm>
#include <numeric>

#include "core/rig/heat_diffusion.hpp"
#include "core/rig/triangle_bvh.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab {

namespace {

struct BoneDistance {
  double distance;
  std::uint32_t bone;
};

// The bones of `s` by distance from `p` (ties by index), nearest first.
void bones_by_distance(const RigSurface& s, const glm::dvec3& p, std::vector<BoneDistance>& out) {
  out.clear();
  for (std::uint32_t b = 0; b < s.bones.size(); ++b)
    out.push_back({glm::length(p - nearest_on_segment(s.bones[b], p)), b});
  std::sort(out.begin(), out.end(), [](const BoneDistance& x, const BoneDistance& y) {
    return x.distance != y.distance ? x.distance < y.distance : x.bone < y.bone;
  });
}

// A point's source: the bones `chosen` (indices into s.bones) sharing it equally.
struct PointSource {
  double distance = 0.0;
  std::vector<int> joints;  // one entry per chosen bone (a joint owning two tied segments counts twice)
};

// The nearest of `sorted` (visible ones only when `visible` is given), with those tied to it.
template <class Visible>
PointSource nearest_source(const RigSurface& s, const std::vector<BoneDistance>& sorted, std::size_t max_tried,
                           const Visible& visible) {
  PointSource out;
  std::size_t k = 0;
  const std::size_t tried = std::min(sorted.size(), max_tried);
  while (k < tried && !visible(sorted[k].bone)) ++k;
  if (k == tried) return out;
  out.distance = sorted[k].distance;
  const double limit = sorted[k].distance * (1.0 + kTie);
  bool leaf = false;
  for (; k < sorted.size() && sorted[k].distance <= limit; ++k)
    if (visible(sorted[k].bone)) {
      const BoneSegment& b = s.bones[sorted[k].bone];
      const bool point = b.from == b.to;
      if (point && !leaf) out.joints.clear();  // a leaf's point wins the tie with the segment ending there
      if (point || !leaf) out.joints.push_back(b.joint);
      leaf = leaf || point;
    }
  return out;
}

}  // namespace

ComputedWeights heat_weights(const Mesh& mesh, std::span<const int> parents, std::span<const RigidFrame> bind_global,
                             int threads, WeightsProgress& progress) {
  progress.begin(WeightsPhase::surface, 0.0f, kHeatProgress.sources);
  const RigSurface s = make_rig_surface(mesh, parents, bind_global);
  const std::size_t n = s.points.size();
  ComputedWeights out;
  out.report.vertices = mesh.vertex_count();
  out.report.points = n;
  out.report.triangles = s.triangles.size();
  if (s.bones.empty()) return out;

  const TriangleBvh bvh(s.points, s.triangles);
  std::vector<PointSource> seen(n), nearest(n);
  ThreadPool pool(std::max(1, threads));
  progress.begin(WeightsPhase::visibility, kHeatProgress.sources, kHeatProgress.factorization, n);
  pool.run_chunks(pool.size(), n, 256, [&](std::size_t begin, std::size_t end) {
    std::vector<BoneDistance> sorted;
    for (std::size_t i = begin; i < end; ++i) {
      bones_by_distance(s, s.points[i], sorted);
      const auto p = static_cast<std::uint32_t>(i);
      seen[i] = nearest_source(s, sorted, kMaxTried, [&](std::uint32_t b) {
        return !bvh.blocked(p, nearest_on_segment(s.bones[b], s.points[i]));
      });
      nearest[i] = nearest_source(s, sorted, sorted.size(), [](std::uint32_t) { return true; });
    }
    progress.advance(end - begin);
  });

  // The pieces none of whose points sees a bone take the nearest bone unseen.
  std::uint32_t pieces = 0;
  const std::vector<std::uint32_t> piece = surface_pieces(s, pieces);
  std::vector<char> piece_sees(pieces, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (!seen[i].joints.empty()) piece_sees[piece[i]] = 1;
  HeatSources sources;
  for (std::size_t i = 0; i < n; ++i) {
    const bool fallback = !piece_sees[piece[i]];
    const PointSource& src = fallback ? nearest[i] : seen[i];
    if (fallback) ++out.report.fallback;
    else if (src.joints.empty()) ++out.report.indirect;
    else ++out.report.direct;
    sources.add_point(src.distance > 0.0 || src.joints.empty() ? src.distance : kMinDistance);
    for (const int j : src.joints) sources.add_share(j, 1.0 / static_cast<double>(src.joints.size()));
  }
  std::vector<std::vector<JointWeight>> rows = diffuse_heat(s, sources, threads, progress, kHeatProgress);
  // A row the solve left empty (no positive value reached it): the nearest bone.
  for (std::size_t i = 0; i < n; ++i)
    if (rows[i].empty()) {
      for (const int j : nearest[i].joints)
        if (std::none_of(rows[i].begin(), rows[i].end(), [&](const JointWeight& w) { return w.joint == j; }))
          rows[i].push_back({1.0, j});
      keep_largest(rows[i]);
    }
  out.weights = rows_to_vertices(s, rows);
  return out;
}

}  // namespace skinlab
