#include "core/skin/centres_of_rotation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab {

namespace {

// A weight vector's non-zero entries, joints ascending (a triangle's mean of
// three rows has up to 3 kMaxInfluences of them).
struct SparseWeights {
  std::vector<std::pair<std::int32_t, double>> entries;

  // The bytes that identify it, for grouping equal vectors.
  std::string key() const {
    std::string k(entries.size() * (sizeof(std::int32_t) + sizeof(double)), '\0');
    char* out = k.data();
    for (const auto& [j, w] : entries) {
      std::memcpy(out, &j, sizeof j);
      std::memcpy(out + sizeof j, &w, sizeof w);
      out += sizeof j + sizeof w;
    }
    return k;
  }
};

// Row v of `w`, its zero weights left out, summed per joint, joints ascending.
SparseWeights sparse_row(const std::int32_t* joints, const float* weights, double scale = 1.0) {
  SparseWeights s;
  for (int i = 0; i < kMaxInfluences; ++i)
    if (weights[i] != 0.0f) s.entries.emplace_back(joints[i], scale * static_cast<double>(weights[i]));
  std::sort(s.entries.begin(), s.entries.end());
  SparseWeights merged;
  for (const auto& e : s.entries) {
    if (!merged.entries.empty() && merged.entries.back().first == e.first) merged.entries.back().second += e.second;
    else merged.entries.push_back(e);
  }
  return merged;
}

SparseWeights add(const SparseWeights& a, const SparseWeights& b) {
  SparseWeights s;
  std::size_t i = 0, k = 0;
  while (i < a.entries.size() || k < b.entries.size()) {
    if (k == b.entries.size() || (i < a.entries.size() && a.entries[i].first < b.entries[k].first)) {
      s.entries.push_back(a.entries[i++]);
    } else if (i == a.entries.size() || b.entries[k].first < a.entries[i].first) {
      s.entries.push_back(b.entries[k++]);
    } else {
      s.entries.emplace_back(a.entries[i].first, a.entries[i].second + b.entries[k].second);
      ++i, ++k;
    }
  }
  return s;
}

std::uint64_t pair_key(std::int32_t j, std::int32_t k) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(j)) << 32) | static_cast<std::uint32_t>(k);
}

// Triangles grouped by weight vector (the formula sees a triangle only through
// w_t, a_t and a_t v_t), and for each joint pair (j < k) the groups carrying both.
struct TriangleIndex {
  std::vector<double> area;           // sum of a_t per group
  std::vector<glm::dvec3> moment;     // sum of a_t v_t per group
  // One group under one pair: its weights of the pair's two joints, and its
  // area and moment already multiplied by their product (the part of the term
  // that does not depend on the vertex).
  struct Entry {
    std::uint32_t group;
    double wj, wk;
    double area;       // wj wk sum a_t
    glm::dvec3 moment; // wj wk sum a_t v_t
  };
  std::vector<std::uint64_t> pairs;   // distinct pair keys, ascending
  std::vector<std::size_t> offsets;   // entries of pairs[i]: [offsets[i], offsets[i + 1])
  std::vector<Entry> entries;
  double total_area = 0.0;

  std::span<const Entry> groups_with(std::int32_t j, std::int32_t k) const {
    const auto it = std::lower_bound(pairs.begin(), pairs.end(), pair_key(j, k));
    if (it == pairs.end() || *it != pair_key(j, k)) return {};
    const auto i = static_cast<std::size_t>(it - pairs.begin());
    return std::span<const Entry>(entries).subspan(offsets[i], offsets[i + 1] - offsets[i]);
  }
};

SparseWeights scaled(SparseWeights w, double s) {
  for (auto& e : w.entries) e.second *= s;
  return w;
}

// The bytes that identify a group of weight vectors: the weights themselves, or
// with a grid, the same joints with their weights rounded to multiples of 1 / grid
// (a weight that rounds to 0 still names its joint: the centre depends on it).
std::string group_key(const SparseWeights& w, int grid) {
  if (grid <= 0) return w.key();
  SparseWeights rounded;
  for (const auto& [j, x] : w.entries) rounded.entries.emplace_back(j, std::round(x * grid) / grid);
  return rounded.key();
}

// The triangles summed into groups (area, moment, weights) in `index`; the groups' weights.
std::vector<SparseWeights> group_triangles(const Mesh& mesh, const SkinWeights& w, int grid, TriangleIndex& index) {
  std::unordered_map<std::string, std::uint32_t> groups;
  std::vector<SparseWeights> group_weights;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t c[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::dvec3 a(mesh.positions[c[0]]), b(mesh.positions[c[1]]), d(mesh.positions[c[2]]);
    const double area = 0.5 * glm::length(glm::cross(b - a, d - a));
    SparseWeights wt;
    for (const std::uint32_t v : c)
      wt = add(wt, sparse_row(&w.joints[v * kMaxInfluences], &w.weights[v * kMaxInfluences], 1.0 / 3.0));
    const auto [it, fresh] = groups.try_emplace(group_key(wt, grid), static_cast<std::uint32_t>(index.area.size()));
    if (fresh) {
      index.area.push_back(0.0);
      index.moment.push_back(glm::dvec3(0.0));
      group_weights.emplace_back();
    }
    index.area[it->second] += area;
    index.moment[it->second] += area * (a + b + d) / 3.0;
    index.total_area += area;
    // Exact groups hold one weight vector; grid groups its area-weighted mean.
    if (grid <= 0) group_weights[it->second] = std::move(wt);
    else group_weights[it->second] = add(group_weights[it->second], scaled(std::move(wt), area));
  }
  if (grid > 0)
    for (std::size_t g = 0; g < group_weights.size(); ++g)
      if (index.area[g] > 0.0) group_weights[g] = scaled(std::move(group_weights[g]), 1.0 / index.area[g]);
  return group_weights;
}

TriangleIndex index_triangles(const Mesh& mesh, const SkinWeights& w, int grid) {
  TriangleIndex index;
  const std::vector<SparseWeights> group_weights = group_triangles(mesh, w, grid, index);
  std::vector<std::pair<std::uint64_t, TriangleIndex::Entry>> keyed;
  for (std::uint32_t g = 0; g < group_weights.size(); ++g) {
    const auto& e = group_weights[g].entries;
    for (std::size_t p = 0; p < e.size(); ++p)
      for (std::size_t q = p + 1; q < e.size(); ++q)
        keyed.push_back({pair_key(e[p].first, e[q].first), {g, e[p].second, e[q].second, 0.0, glm::dvec3(0.0)}});
  }
  std::sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : x.second.group < y.second.group;
  });
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      index.pairs.push_back(keyed[i].first);
      index.offsets.push_back(i);
    }
    TriangleIndex::Entry entry = keyed[i].second;
    const double product = entry.wj * entry.wk;
    entry.area = product * index.area[entry.group];
    entry.moment = product * index.moment[entry.group];
    index.entries.push_back(entry);
  }
  index.offsets.push_back(keyed.size());
  return index;
}

// The centre of one weight row (two joints or more), or nothing where the
// denominator is ~0. Summed over unordered pairs: half the ordered sum, on both
// sides of the ratio.
std::optional<glm::dvec3> row_centre(const SparseWeights& row, const TriangleIndex& index, double inv_sigma2) {
  double den = 0.0;
  glm::dvec3 num(0.0);
  const auto& e = row.entries;
  const auto inv_sigma2f = static_cast<float>(inv_sigma2);
  for (std::size_t p = 0; p < e.size(); ++p)
    for (std::size_t q = p + 1; q < e.size(); ++q) {
      const double wj = e[p].second, wk = e[q].second;
      double pair_den = 0.0;
      glm::dvec3 pair_num(0.0);
      for (const TriangleIndex::Entry& g : index.groups_with(e[p].first, e[q].first)) {
        // exp in float: its 1e-7 relative error is far below what the centres need (1e-4 of the size).
        const auto d = static_cast<float>(wj * g.wk - wk * g.wj);
        const double s = std::exp(-d * d * inv_sigma2f);
        pair_den += s * g.area;
        pair_num += s * g.moment;
      }
      den += wj * wk * pair_den;
      num += wj * wk * pair_num;
    }
  if (!(den > 1e-12 * index.total_area)) return std::nullopt;
  return num / den;
}

void check_sizes(std::span<const glm::vec3> points, const SkinWeights& point_weights, const Mesh& mesh,
                 const SkinWeights& mesh_weights, float sigma) {
  if (point_weights.vertex_count() != points.size())
    throw Error("centres of rotation: " + std::to_string(point_weights.vertex_count()) + " weight rows for " +
                std::to_string(points.size()) + " points");
  if (mesh_weights.vertex_count() != mesh.vertex_count())
    throw Error("centres of rotation: the mesh's weights do not match its vertices");
  for (const std::uint32_t i : mesh.indices)
    if (i >= mesh.vertex_count()) throw Error("centres of rotation: a triangle index is outside the mesh");
  if (!(sigma > 0.0f) || !std::isfinite(sigma)) throw Error("centres of rotation: sigma must be > 0");
}

}  // namespace

double weight_similarity(std::span<const double> wp, std::span<const double> wv, double sigma) {
  double s = 0.0;
  for (std::size_t j = 0; j < wp.size(); ++j)
    for (std::size_t k = 0; k < wp.size(); ++k) {
      if (j == k) continue;
      const double d = wp[j] * wv[k] - wp[k] * wv[j];
      s += wp[j] * wp[k] * wv[j] * wv[k] * std::exp(-d * d / (sigma * sigma));
    }
  return s;
}

namespace {

// The distinct weight rows of two joints or more among the points (with a grid:
// rows equal once rounded to it are one, the first standing for the others), and
// for each point its row (SIZE_MAX: one joint, counted in result.single_joint).
std::vector<SparseWeights> distinct_rows(const SkinWeights& w, std::size_t points, int grid,
                                         std::vector<std::size_t>& point_row, CentresOfRotation& result) {
  std::unordered_map<std::string, std::size_t> row_of;
  std::vector<SparseWeights> rows;
  point_row.assign(points, SIZE_MAX);
  for (std::size_t v = 0; v < points; ++v) {
    SparseWeights row = sparse_row(&w.joints[v * kMaxInfluences], &w.weights[v * kMaxInfluences]);
    if (row.entries.size() < 2) {
      ++result.single_joint;
      continue;
    }
    const auto [it, fresh] = row_of.try_emplace(group_key(row, grid), rows.size());
    if (fresh) rows.push_back(std::move(row));
    point_row[v] = it->second;
  }
  return rows;
}

// How many (row, group) terms the evaluation sums: what the grid is chosen by.
double work(const std::vector<SparseWeights>& rows, const TriangleIndex& index) {
  double n = 0.0;
  for (const SparseWeights& row : rows)
    for (std::size_t p = 0; p < row.entries.size(); ++p)
      for (std::size_t q = p + 1; q < row.entries.size(); ++q)
        n += static_cast<double>(index.groups_with(row.entries[p].first, row.entries[q].first).size());
  return n;
}

// Every row's centre on the pool's threads, `progress` told from the caller's.
std::vector<std::optional<glm::dvec3>> evaluate_rows(const std::vector<SparseWeights>& rows, const TriangleIndex& index,
                                                     float sigma, int threads, const CorProgress& progress) {
  std::vector<std::optional<glm::dvec3>> centres(rows.size());
  const double inv_sigma2 = 1.0 / (static_cast<double>(sigma) * static_cast<double>(sigma));
  std::atomic<std::size_t> next{0}, done{0};
  constexpr std::size_t kChunk = 32;
  ThreadPool pool(threads > 0 ? threads : ThreadPool::hardware_threads());
  pool.run(pool.size(), [&](int part) {
    for (std::size_t first = next.fetch_add(kChunk); first < rows.size(); first = next.fetch_add(kChunk)) {
      const std::size_t last = std::min(rows.size(), first + kChunk);
      for (std::size_t r = first; r < last; ++r) centres[r] = row_centre(rows[r], index, inv_sigma2);
      const std::size_t finished = done.fetch_add(last - first) + (last - first);
      if (part == 0 && progress && finished < rows.size()) progress(finished, rows.size());
    }
  });
  if (progress) progress(rows.size(), rows.size());  // the end, once, whichever thread finished last
  return centres;
}

}  // namespace

CentresOfRotation compute_centres_of_rotation(std::span<const glm::vec3> points, const SkinWeights& point_weights,
                                              const Mesh& mesh, const SkinWeights& mesh_weights, float sigma,
                                              int threads, const CorProgress& progress, int weight_grid) {
  check_sizes(points, point_weights, mesh, mesh_weights, sigma);
  CentresOfRotation result;
  result.sigma = sigma;
  result.centres.assign(points.begin(), points.end());
  std::vector<std::size_t> point_row;
  int grid = weight_grid > 0 ? weight_grid : 0;
  std::vector<SparseWeights> rows = distinct_rows(point_weights, points.size(), grid, point_row, result);
  TriangleIndex index = index_triangles(mesh, mesh_weights, grid);
  // A large model: the finest grid, from kCorGrid down, that bounds the terms.
  for (int g = kCorGrid; weight_grid == kCorAutoGrid && g >= kCorCoarsestGrid && work(rows, index) > kCorExactWork;
       g /= 2) {
    grid = g;
    CentresOfRotation counts;
    rows = distinct_rows(point_weights, points.size(), grid, point_row, counts);
    index = index_triangles(mesh, mesh_weights, grid);
  }
  result.weight_grid = grid;
  result.distinct_weights = rows.size();
  const std::vector<std::optional<glm::dvec3>> row_centres = evaluate_rows(rows, index, sigma, threads, progress);
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (point_row[v] == SIZE_MAX) continue;
    if (const auto& c = row_centres[point_row[v]]) result.centres[v] = glm::vec3(*c);
    else ++result.fallbacks;
  }
  return result;
}

// The cache: a few recent results by a fingerprint of their inputs.
namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdULL;
}

template <class T>
std::uint64_t hash_span(std::uint64_t h, std::span<const T> data) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::size_t n = data.size_bytes();
  h = mix(h, n);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes + i, 8);
    h = mix(h, word);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes + i, n - i);
  return mix(h, tail);
}

struct CacheEntry {
  std::uint64_t fingerprint;
  std::shared_ptr<const CentresOfRotation> centres;
};

std::mutex g_cache_mutex;
std::vector<CacheEntry> g_cache;  // most recent last
float g_sigma = kDefaultCorSigma;
CorProgress g_progress;
constexpr std::size_t kCacheEntries = 8;

std::shared_ptr<const CentresOfRotation> cached(const Model& model, std::span<const glm::vec3> points,
                                                const SkinWeights& weights) {
  const std::lock_guard lock(g_cache_mutex);
  std::uint64_t h = 0x5eed;
  h = hash_span(h, points);
  h = hash_span(h, std::span<const std::int32_t>(weights.joints));
  h = hash_span(h, std::span<const float>(weights.weights));
  h = hash_span(h, std::span<const glm::vec3>(model.mesh.positions));
  h = hash_span(h, std::span<const std::uint32_t>(model.mesh.indices));
  h = hash_span(h, std::span<const std::int32_t>(model.weights.joints));
  h = hash_span(h, std::span<const float>(model.weights.weights));
  h = hash_span(h, std::span<const float>(&g_sigma, 1));
  for (auto it = g_cache.begin(); it != g_cache.end(); ++it)
    if (it->fingerprint == h) {
      std::rotate(it, it + 1, g_cache.end());
      return g_cache.back().centres;
    }
  auto centres = std::make_shared<const CentresOfRotation>(
      compute_centres_of_rotation(points, weights, model.mesh, model.weights, g_sigma, 0, g_progress));
  if (g_cache.size() == kCacheEntries) g_cache.erase(g_cache.begin());
  g_cache.push_back({h, centres});
  return centres;
}

}  // namespace

void set_cor_sigma(float sigma) {
  if (!(sigma > 0.0f) || !std::isfinite(sigma)) throw Error("the centres of rotation's sigma must be > 0");
  const std::lock_guard lock(g_cache_mutex);
  g_sigma = sigma;
}

float cor_sigma() {
  const std::lock_guard lock(g_cache_mutex);
  return g_sigma;
}

void set_cor_progress(CorProgress progress) {
  const std::lock_guard lock(g_cache_mutex);
  g_progress = std::move(progress);
}

std::shared_ptr<const CentresOfRotation> model_centres_of_rotation(const Model& model) {
  return cached(model, model.mesh.positions, model.weights);
}

std::shared_ptr<const CentresOfRotation> point_centres_of_rotation(const Model& model,
                                                                   std::span<const glm::vec3> points,
                                                                   const SkinWeights& weights) {
  return cached(model, points, weights);
}

}  // namespace skinlab
