#include "core/skin/centres_of_rotation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/skin/centres_of_rotation_pair_sums.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab {

namespace {

// A weight vector's non-zero entries, joints ascending (a triangle's mean of
// three rows has up to 3 kMaxInfluences of them).
struct SparseWeights {
  std::vector<std::pair<std::int32_t, double>> entries;
  bool operator==(const SparseWeights& o) const { return entries == o.entries; }
};

// Hashes a weight vector by its joints and its weights' bits, for grouping equal vectors.
struct SparseWeightsHash {
  std::size_t operator()(const SparseWeights& w) const {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const auto& [j, x] : w.entries) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ static_cast<std::uint32_t>(j)) * 0x100000001b3ULL;
      h = (h ^ bits) * 0x100000001b3ULL;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// The sum of `w`'s rows `vertices`, times `scale`, its zero weights left out: one
// entry per joint, joints ascending (the terms of a joint summed in ascending
// order, so the corners' order does not change the bits).
SparseWeights sparse_sum(const SkinWeights& w, std::span<const std::uint32_t> vertices, double scale) {
  std::pair<std::int32_t, double> terms[3 * kMaxInfluences];
  std::size_t n = 0;
  for (const std::uint32_t v : vertices)  // at most 3
    for (std::size_t i = 0; i < kMaxInfluences; ++i)
      if (const float x = w.weights[v * kMaxInfluences + i]; x != 0.0f)
        terms[n++] = {w.joints[v * kMaxInfluences + i], scale * static_cast<double>(x)};
  std::sort(terms, terms + n);
  SparseWeights s;
  s.entries.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.entries.empty() && s.entries.back().first == terms[i].first) s.entries.back().second += terms[i].second;
    else s.entries.push_back(terms[i]);
  }
  return s;
}

std::uint64_t pair_key(std::int32_t j, std::int32_t k) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(j)) << 32) | static_cast<std::uint32_t>(k);
}

// The triangles grouped by weight vector (the formula sees a triangle only
// through w_t, a_t and a_t v_t): per group the sum of a_t and of a_t v_t.
struct TriangleGroups {
  std::vector<SparseWeights> weights;
  std::vector<double> area;
  std::vector<glm::dvec3> moment;
  double total_area = 0.0;
};

TriangleGroups group_triangles(const Mesh& mesh, const SkinWeights& w) {
  TriangleGroups groups;
  std::unordered_map<SparseWeights, std::uint32_t, SparseWeightsHash> group_of;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t c[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::dvec3 a(mesh.positions[c[0]]), b(mesh.positions[c[1]]), d(mesh.positions[c[2]]);
    const double area = 0.5 * glm::length(glm::cross(b - a, d - a));
    SparseWeights wt = sparse_sum(w, c, 1.0 / 3.0);
    const auto [it, fresh] = group_of.try_emplace(std::move(wt), static_cast<std::uint32_t>(groups.area.size()));
    if (fresh) {
      groups.weights.push_back(it->first);
      groups.area.push_back(0.0);
      groups.moment.push_back(glm::dvec3(0.0));
    }
    groups.area[it->second] += area;
    groups.moment[it->second] += area * (a + b + d) / 3.0;
    groups.total_area += area;
  }
  return groups;
}

// One group under one joint pair (j < k): its weights of the two joints.
struct PairEntry {
  std::uint64_t pair;
  std::uint32_t group;
  double x, y;
};

std::vector<PairEntry> pair_entries(const TriangleGroups& groups) {
  std::vector<PairEntry> entries;
  for (std::uint32_t g = 0; g < groups.weights.size(); ++g) {
    const auto& e = groups.weights[g].entries;
    for (std::size_t p = 0; p < e.size(); ++p)
      for (std::size_t q = p + 1; q < e.size(); ++q)
        entries.push_back({pair_key(e[p].first, e[q].first), g, e[p].second, e[q].second});
  }
  std::sort(entries.begin(), entries.end(), [](const PairEntry& a, const PairEntry& b) {
    return a.pair != b.pair ? a.pair < b.pair : a.group < b.group;
  });
  return entries;
}

// Appends one bin; `first` its first-order sums (or none: a bin of one group).
void push_bin(PairBins& bins, double x, double y, double p, const glm::dvec3& m, const glm::dvec3* gx = nullptr,
              const glm::dvec3* gy = nullptr) {
  bins.x.push_back(x), bins.y.push_back(y), bins.p.push_back(p);
  bins.mx.push_back(m.x), bins.my.push_back(m.y), bins.mz.push_back(m.z);
  if (gx) {
    bins.gxx.push_back(gx->x), bins.gxy.push_back(gx->y), bins.gxz.push_back(gx->z);
    bins.gyx.push_back(gy->x), bins.gyy.push_back(gy->y), bins.gyz.push_back(gy->z);
  }
}

// Zero bins (no area: no term) up to a multiple of four, as sum_pair reads them.
void pad_bins(PairBins& bins) {
  const glm::dvec3 zero(0.0);
  const bool first_order = bins.first_order();
  while (bins.size() % 4 != 0)
    push_bin(bins, 0.0, 0.0, 0.0, zero, first_order ? &zero : nullptr, first_order ? &zero : nullptr);
}

// One bin per group carrying the pair: the exact sums.
PairBins exact_bins(std::span<const PairEntry> entries, const TriangleGroups& groups) {
  PairBins bins;
  for (const PairEntry& e : entries) {
    const double product = e.x * e.y;
    push_bin(bins, e.x, e.y, product * groups.area[e.group], product * groups.moment[e.group]);
  }
  pad_bins(bins);
  return bins;
}

// The groups whose pair weights fall in one cell of side 1 / grid summed into a
// bin at their P-weighted mean (x, y), with num's first-order sums
// sum (x_g - x) M_g = sum x_g M_g - x sum M_g (and the same in y).
PairBins grid_bins(std::span<const PairEntry> entries, const TriangleGroups& groups, int grid) {
  const auto cell_of = [grid](double w) { return std::min(grid - 1, static_cast<int>(w * grid)); };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order;  // (cell, entry)
  order.reserve(entries.size());
  for (std::uint32_t i = 0; i < entries.size(); ++i)
    order.push_back({static_cast<std::uint64_t>(cell_of(entries[i].x)) * static_cast<std::uint64_t>(grid) +
                         static_cast<std::uint64_t>(cell_of(entries[i].y)),
                     i});
  std::sort(order.begin(), order.end());
  PairBins bins;
  for (std::size_t first = 0; first < order.size();) {
    double p = 0.0, px = 0.0, py = 0.0;
    glm::dvec3 m(0.0), xm(0.0), ym(0.0);
    std::size_t last = first;
    for (; last < order.size() && order[last].first == order[first].first; ++last) {
      const PairEntry& e = entries[order[last].second];
      const double product = e.x * e.y;
      const glm::dvec3 mg = product * groups.moment[e.group];
      p += product * groups.area[e.group], px += product * groups.area[e.group] * e.x;
      py += product * groups.area[e.group] * e.y;
      m += mg, xm += e.x * mg, ym += e.y * mg;
    }
    const double x = px / p, y = py / p;
    const glm::dvec3 gx = xm - x * m, gy = ym - y * m;
    push_bin(bins, x, y, p, m, &gx, &gy);
    first = last;
  }
  pad_bins(bins);
  return bins;
}

// Every joint pair that a group carries, pairs ascending: its entries
// [first[i], first[i + 1]), and once the grid is chosen, its bins.
struct PairTable {
  std::vector<std::uint64_t> pairs;
  std::vector<std::size_t> first;
  std::vector<PairBins> bins;

  std::optional<std::uint32_t> find(std::uint64_t key) const {
    const auto it = std::lower_bound(pairs.begin(), pairs.end(), key);
    if (it == pairs.end() || *it != key) return std::nullopt;
    return static_cast<std::uint32_t>(it - pairs.begin());
  }
  std::size_t entries(std::uint32_t pair) const { return first[pair + 1] - first[pair]; }
};

PairTable pair_table(const std::vector<PairEntry>& entries) {
  PairTable table;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (i == 0 || entries[i].pair != entries[i - 1].pair) {
      table.pairs.push_back(entries[i].pair);
      table.first.push_back(i);
    }
  table.first.push_back(entries.size());
  return table;
}

void bin_pairs(PairTable& table, const std::vector<PairEntry>& entries, const TriangleGroups& groups, int grid) {
  table.bins.clear();
  for (std::uint32_t pair = 0; pair < table.pairs.size(); ++pair) {
    const std::span<const PairEntry> run(&entries[table.first[pair]], table.entries(pair));
    table.bins.push_back(grid > 0 ? grid_bins(run, groups, grid) : exact_bins(run, groups));
  }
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

// The distinct weight rows of two joints or more among the points (a centre
// depends on the weights alone), and for each point its row (SIZE_MAX: one
// joint, counted in result.single_joint).
std::vector<SparseWeights> distinct_rows(const SkinWeights& w, std::size_t points, std::vector<std::size_t>& point_row,
                                         CentresOfRotation& result) {
  std::unordered_map<SparseWeights, std::size_t, SparseWeightsHash> row_of;
  std::vector<SparseWeights> rows;
  point_row.assign(points, SIZE_MAX);
  for (std::size_t v = 0; v < points; ++v) {
    const std::uint32_t vertex[1] = {static_cast<std::uint32_t>(v)};
    SparseWeights row = sparse_sum(w, vertex, 1.0);
    if (row.entries.size() < 2) {
      ++result.single_joint;
      continue;
    }
    const auto [it, fresh] = row_of.try_emplace(row, rows.size());
    if (fresh) rows.push_back(std::move(row));
    point_row[v] = it->second;
  }
  return rows;
}

// One (row, pair) term of the evaluation: the row's weights (a, b) of the pair's
// joints, the pair's index in the table, the pair's sums once evaluated.
struct Slot {
  std::uint32_t pair;
  double a, b;
  PairSum sum;
};

// Every row's slots, row after row; row r's are [first[r], first[r + 1]).
std::vector<Slot> row_slots(const std::vector<SparseWeights>& rows, const PairTable& table,
                            std::vector<std::size_t>& first) {
  std::vector<Slot> slots;
  first.assign(1, 0);
  for (const SparseWeights& row : rows) {
    const auto& e = row.entries;
    for (std::size_t p = 0; p < e.size(); ++p)
      for (std::size_t q = p + 1; q < e.size(); ++q)
        if (const auto pair = table.find(pair_key(e[p].first, e[q].first)))
          slots.push_back({*pair, e[p].second, e[q].second, {}});
    first.push_back(slots.size());
  }
  return slots;
}

// How many (slot, group) terms the exact evaluation sums: what the grid is chosen by.
double exact_work(const std::vector<Slot>& slots, const PairTable& table) {
  double n = 0.0;
  for (const Slot& s : slots) n += static_cast<double>(table.entries(s.pair));
  return n;
}

// The slots evaluated together: order[begin, end), all of one pair. Exact: one
// slot each. With a grid: the slots whose (a, b) fall in one cell of side 1 / grid.
struct QueryCell {
  std::size_t begin, end;
};

std::vector<QueryCell> query_cells(const std::vector<Slot>& slots, int grid, std::vector<std::uint32_t>& order) {
  const auto cell_of = [grid](double w) {
    return static_cast<std::uint64_t>(std::min(grid - 1, static_cast<int>(w * grid)));
  };
  std::vector<std::uint64_t> key(slots.size());
  for (std::size_t i = 0; i < slots.size(); ++i)
    key[i] = grid > 0 ? (static_cast<std::uint64_t>(slots[i].pair) << 32) |
                            (cell_of(slots[i].a) * static_cast<std::uint64_t>(grid) + cell_of(slots[i].b))
                      : static_cast<std::uint64_t>(slots[i].pair) << 32;
  order.resize(slots.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return key[x] < key[y]; });
  std::vector<QueryCell> cells;
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first + 1;
    if (grid > 0)
      while (last < order.size() && key[order[last]] == key[order[first]]) ++last;
    cells.push_back({first, last});
    first = last;
  }
  return cells;
}

// One cell's slots: a lone slot summed at its (a, b), several at their mean (a, b)
// with the sums' gradient carrying each to its own (the error is of second order
// in the cell's size, as the bins').
void evaluate_cell(std::vector<Slot>& slots, std::span<const std::uint32_t> members, const PairBins& bins,
                   double inv_sigma2) {
  if (members.size() == 1) {
    Slot& s = slots[members[0]];
    s.sum = sum_pair(bins, s.a, s.b, inv_sigma2);
    return;
  }
  double a = 0.0, b = 0.0;
  for (const std::uint32_t m : members) a += slots[m].a, b += slots[m].b;
  a /= static_cast<double>(members.size()), b /= static_cast<double>(members.size());
  const PairSumGradient g = sum_pair_gradient(bins, a, b, inv_sigma2);
  for (const std::uint32_t m : members) {
    const double da = slots[m].a - a, db = slots[m].b - b;
    slots[m].sum = {g.value.den + da * g.d_a.den + db * g.d_b.den, g.value.nx + da * g.d_a.nx + db * g.d_b.nx,
                    g.value.ny + da * g.d_a.ny + db * g.d_b.ny, g.value.nz + da * g.d_a.nz + db * g.d_b.nz};
  }
}

// Every slot's sums on the pool's threads, a pair's cells together (its bins stay
// in cache), `progress` told from the caller's thread.
void evaluate_slots(std::vector<Slot>& slots, const PairTable& table, int grid, float sigma, int threads,
                    const CorProgress& progress) {
  std::vector<std::uint32_t> order;
  const std::vector<QueryCell> cells = query_cells(slots, grid, order);
  const double inv_sigma2 = 1.0 / (static_cast<double>(sigma) * static_cast<double>(sigma));
  if (progress) progress(0, cells.size());
  std::atomic<std::size_t> next{0}, done{0};
  constexpr std::size_t kChunk = 16;
  ThreadPool pool(threads > 0 ? threads : ThreadPool::hardware_threads());
  pool.run(pool.size(), [&](int part) {
    for (std::size_t begin = next.fetch_add(kChunk); begin < cells.size(); begin = next.fetch_add(kChunk)) {
      const std::size_t end = std::min(cells.size(), begin + kChunk);
      for (std::size_t c = begin; c < end; ++c) {
        const std::span<const std::uint32_t> members(&order[cells[c].begin], cells[c].end - cells[c].begin);
        evaluate_cell(slots, members, table.bins[slots[members[0]].pair], inv_sigma2);
      }
      const std::size_t finished = done.fetch_add(end - begin) + (end - begin);
      if (part == 0 && progress && finished < cells.size()) progress(finished, cells.size());
    }
  });
  if (progress) progress(cells.size(), cells.size());  // the end, once, whichever thread finished last
}

// A row's centre from its slots' sums (summed over unordered pairs: half the
// ordered sum, on both sides of the ratio), or nothing where the denominator is ~0.
std::optional<glm::dvec3> row_centre(std::span<const Slot> slots, double total_area) {
  double den = 0.0;
  glm::dvec3 num(0.0);
  for (const Slot& s : slots) {
    const double ab = s.a * s.b;
    den += ab * s.sum.den;
    num += ab * glm::dvec3(s.sum.nx, s.sum.ny, s.sum.nz);
  }
  if (!(den > 1e-12 * total_area)) return std::nullopt;
  return num / den;
}

}  // namespace

CentresOfRotation compute_centres_of_rotation(std::span<const glm::vec3> points, const SkinWeights& point_weights,
                                              const Mesh& mesh, const SkinWeights& mesh_weights, float sigma,
                                              int threads, const CorProgress& progress, int weight_grid) {
  check_sizes(points, point_weights, mesh, mesh_weights, sigma);
  CentresOfRotation result;
  result.sigma = sigma;
  result.centres.assign(points.begin(), points.end());
  std::vector<std::size_t> point_row, first_slot;
  const std::vector<SparseWeights> rows = distinct_rows(point_weights, points.size(), point_row, result);
  const TriangleGroups groups = group_triangles(mesh, mesh_weights);
  const std::vector<PairEntry> entries = pair_entries(groups);
  PairTable table = pair_table(entries);
  std::vector<Slot> slots = row_slots(rows, table, first_slot);
  // A large model: the pairs' weights binned, which bounds the terms.
  int grid = weight_grid > 0 ? weight_grid : 0;
  if (weight_grid == kCorAutoGrid && exact_work(slots, table) > kCorExactWork) grid = kCorGrid;
  bin_pairs(table, entries, groups, grid);
  result.weight_grid = grid;
  result.distinct_weights = rows.size();
  evaluate_slots(slots, table, 2 * grid, sigma, threads, progress);
  std::vector<std::optional<glm::dvec3>> row_centres(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    row_centres[r] = row_centre(std::span<const Slot>(slots).subspan(first_slot[r], first_slot[r + 1] - first_slot[r]),
                                groups.total_area);
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (point_row[v] == SIZE_MAX) continue;
    if (const auto& c = row_centres[point_row[v]]) result.centres[v] = glm::vec3(*c);
    else ++result.fallbacks;
  }
  return result;
}

}  // namespace skinlab
