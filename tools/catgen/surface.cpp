#include "tools/catgen/surface.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace catgen {

namespace {

dvec3 triangle_normal(const dvec3& a, const dvec3& b, const dvec3& c) { return glm::cross(b - a, c - a); }

// Shape quality in [0, 1]: 1 for an equilateral triangle, 0 for a degenerate one.
double quality(const dvec3& a, const dvec3& b, const dvec3& c) {
  const double area2 = glm::length(triangle_normal(a, b, c));
  const double l = glm::dot(b - a, b - a) + glm::dot(c - b, c - b) + glm::dot(a - c, a - c);
  return l > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / l : 0.0;
}

// The points polygonize samples the field at: nx x ny x nz, h apart from lo.
struct Grid {
  dvec3 lo;
  double h;
  int nx, ny, nz;
  std::int64_t index(int i, int j, int k) const { return (static_cast<std::int64_t>(k) * ny + j) * nx + i; }
  std::int64_t size() const { return static_cast<std::int64_t>(nx) * ny * nz; }
  dvec3 point(std::int64_t id) const {
    const int i = static_cast<int>(id % nx);
    const int j = static_cast<int>((id / nx) % ny);
    const int k = static_cast<int>(id / (static_cast<std::int64_t>(nx) * ny));
    return lo + h * dvec3(i, j, k);
  }
};

// The field at every grid point, by index.
std::vector<double> sample(const Field& field, const Grid& g) {
  std::vector<double> value(static_cast<std::size_t>(g.size()));
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        double f = field(g.lo + g.h * dvec3(i, j, k));
        // No grid point exactly on the surface: the level set stays a manifold.
        if (std::abs(f) < 1e-9) f = 1e-9;
        value[static_cast<std::size_t>(g.index(i, j, k))] = f;
      }
  return value;
}

// The level set's triangles as the tetrahedra give them, one vertex per grid edge
// the surface crosses.
struct Surface {
  const Grid& grid;
  const std::vector<double>& value;
  TriMesh mesh;
  std::unordered_map<std::int64_t, std::uint32_t> edge_vertex;

  std::uint32_t vertex_on(std::int64_t a, std::int64_t b) {
    if (a > b) std::swap(a, b);
    const std::int64_t key = a * grid.size() + b;
    const auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const double fa = value[static_cast<std::size_t>(a)], fb = value[static_cast<std::size_t>(b)];
    // Kept off the grid points so that no triangle degenerates; relaxation puts it back.
    const double t = std::clamp(fa / (fa - fb), 0.05, 0.95);
    const auto id = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(grid.point(a) + t * (grid.point(b) - grid.point(a)));
    edge_vertex.emplace(key, id);
    return id;
  }

  void emit(std::uint32_t a, std::uint32_t b, std::uint32_t c, const dvec3& outward) {
    const dvec3 nrm = triangle_normal(mesh.positions[a], mesh.positions[b], mesh.positions[c]);
    if (glm::dot(nrm, outward) < 0.0) std::swap(b, c);
    mesh.triangles.push_back({a, b, c});
  }

  // The surface within one tetrahedron of grid points: a triangle where one corner
  // is on its own side, a quad split along its shorter diagonal where two are.
  void tetrahedron(const std::int64_t (&corner)[8], const int (&tet)[4]) {
    std::int64_t in[4], out[4];
    int n_in = 0, n_out = 0;
    dvec3 c_in(0.0), c_out(0.0);
    for (int v : tet) {
      const std::int64_t id = corner[v];
      if (value[static_cast<std::size_t>(id)] < 0.0) {
        in[n_in++] = id;
        c_in += grid.point(id);
      } else {
        out[n_out++] = id;
        c_out += grid.point(id);
      }
    }
    if (n_in == 0 || n_out == 0) return;
    const dvec3 outward = c_out / double(n_out) - c_in / double(n_in);
    if (n_in == 1 || n_out == 1) {
      const std::int64_t apex = n_in == 1 ? in[0] : out[0];
      const std::int64_t* others = n_in == 1 ? out : in;
      // Made last to first, in sequence: the order gcc evaluated these as emit's arguments
      // (an unspecified order; clang's differs) when the committed cat was written.
      const std::uint32_t c2 = vertex_on(apex, others[2]), c1 = vertex_on(apex, others[1]);
      const std::uint32_t c0 = vertex_on(apex, others[0]);
      emit(c0, c1, c2, outward);
      return;
    }
    const std::uint32_t q0 = vertex_on(in[0], out[0]), q1 = vertex_on(in[0], out[1]);
    const std::uint32_t q2 = vertex_on(in[1], out[1]), q3 = vertex_on(in[1], out[0]);
    const auto& P = mesh.positions;
    if (glm::distance(P[q0], P[q2]) <= glm::distance(P[q1], P[q3])) {
      emit(q0, q1, q2, outward);
      emit(q0, q2, q3, outward);
    } else {
      emit(q1, q2, q3, outward);
      emit(q1, q3, q0, outward);
    }
  }
};

}  // namespace

TriMesh polygonize(const Field& field, dvec3 lo, dvec3 hi, double h) {
  const Grid g{lo, h, static_cast<int>(std::ceil((hi.x - lo.x) / h)) + 1,
               static_cast<int>(std::ceil((hi.y - lo.y) / h)) + 1, static_cast<int>(std::ceil((hi.z - lo.z) / h)) + 1};
  const std::vector<double> value = sample(field, g);
  Surface surface{g, value, {}, {}};
  // Six tetrahedra per cube around the main diagonal, the same in every cube, so
  // neighbouring cubes split their shared faces alike.
  static constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                      {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  for (int k = 0; k + 1 < g.nz; ++k)
    for (int j = 0; j + 1 < g.ny; ++j)
      for (int i = 0; i + 1 < g.nx; ++i) {
        std::int64_t corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = g.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& tet : kTets) surface.tetrahedron(corner, tet);
      }
  return std::move(surface.mesh);
}

namespace {

struct Adjacency {
  std::vector<std::vector<std::uint32_t>> vertex_triangles;
  explicit Adjacency(const TriMesh& m) : vertex_triangles(m.positions.size()) {
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
      for (std::uint32_t v : m.triangles[t]) vertex_triangles[v].push_back(t);
  }
};

// Removes dead triangles and unused vertices, keeping the survivors' order.
void compact(TriMesh& mesh, const std::vector<char>& triangle_alive) {
  std::vector<std::int64_t> remap(mesh.positions.size(), -1);
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (triangle_alive[t]) {
      triangles.push_back(mesh.triangles[t]);
      for (std::uint32_t v : mesh.triangles[t]) remap[v] = 0;
    }
  std::vector<dvec3> positions;
  for (std::size_t v = 0; v < remap.size(); ++v)
    if (remap[v] == 0) {
      remap[v] = static_cast<std::int64_t>(positions.size());
      positions.push_back(mesh.positions[v]);
    }
  for (auto& t : triangles)
    for (auto& v : t) v = static_cast<std::uint32_t>(remap[v]);
  mesh.positions = std::move(positions);
  mesh.triangles = std::move(triangles);
}

using EdgeEntry = std::tuple<double, std::uint32_t, std::uint32_t>;
using EdgeQueue = std::priority_queue<EdgeEntry, std::vector<EdgeEntry>, std::greater<EdgeEntry>>;

// Edge collapses on a mesh, cheapest first, each only where the surface stays a
// manifold of well-shaped triangles; dead triangles and vertices are marked.
struct Decimator {
  const Field& field;
  std::vector<dvec3>& P;
  std::vector<std::array<std::uint32_t, 3>>& T;
  Adjacency adj;
  std::vector<std::vector<std::uint32_t>>& VT;
  std::vector<char> alive, vertex_alive;
  std::size_t alive_count;

  Decimator(TriMesh& mesh, const Field& f)
      : field(f),
        P(mesh.positions),
        T(mesh.triangles),
        adj(mesh),
        VT(adj.vertex_triangles),
        alive(T.size(), 1),
        vertex_alive(P.size(), 1),
        alive_count(T.size()) {}

  void clean(std::uint32_t v) {
    auto& list = VT[v];
    list.erase(std::remove_if(list.begin(), list.end(), [&](std::uint32_t t) { return !alive[t]; }), list.end());
  }

  std::vector<std::uint32_t> neighbours(std::uint32_t v) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t t : VT[v])
      for (std::uint32_t w : T[t])
        if (w != v) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // Edges measured against the local detail scale: fine parts (ears, paws) keep
  // shorter edges than the trunk.
  double cost(std::uint32_t u, std::uint32_t v) const {
    return glm::distance(P[u], P[v]) / field.detail(0.5 * (P[u] + P[v]));
  }

  // The two triangles on edge (a, b), where it has two, its ends share exactly two
  // neighbours (the link condition) and the merged vertex's valence is 4 to 9.
  bool collapsible(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t>& shared) {
    clean(a);
    clean(b);
    for (std::uint32_t t : VT[a])
      if (T[t][0] == b || T[t][1] == b || T[t][2] == b) shared.push_back(t);
    if (shared.size() != 2) return false;
    const auto na = neighbours(a), nb = neighbours(b);
    std::vector<std::uint32_t> common;
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
    if (common.size() != 2) return false;
    const std::size_t new_valence = na.size() + nb.size() - 4;
    return new_valence >= 4 && new_valence <= 9;
  }

  // With a and b moved to m, every other triangle around them still faces the
  // same way, keeps its shape and has no edge over max_edge (in detail units).
  bool keeps_shape(std::uint32_t a, std::uint32_t b, const std::vector<std::uint32_t>& shared, const dvec3& m,
                   double max_edge) const {
    for (std::uint32_t v : {a, b}) {
      for (std::uint32_t t : VT[v]) {
        if (t == shared[0] || t == shared[1]) continue;
        dvec3 q[3];
        for (int i = 0; i < 3; ++i) q[i] = (T[t][i] == a || T[t][i] == b) ? m : P[T[t][i]];
        const dvec3 n0 = glm::normalize(triangle_normal(P[T[t][0]], P[T[t][1]], P[T[t][2]]));
        const dvec3 n1 = triangle_normal(q[0], q[1], q[2]);
        const double l1 = glm::length(n1);
        if (l1 < 1e-12 || glm::dot(n0, n1 / l1) < 0.5 || quality(q[0], q[1], q[2]) < 0.15) return false;
        for (int i = 0; i < 3; ++i)
          if (glm::distance(q[i], q[(i + 1) % 3]) / field.detail(0.5 * (q[i] + q[(i + 1) % 3])) > max_edge)
            return false;
      }
    }
    return true;
  }

  // b merged into a at m; the edges around a queued again at their new cost.
  void collapse(std::uint32_t a, std::uint32_t b, const std::vector<std::uint32_t>& shared, const dvec3& m,
                EdgeQueue& queue) {
    P[a] = m;
    for (std::uint32_t t : shared) {
      alive[t] = 0;
      --alive_count;
    }
    for (std::uint32_t t : VT[b]) {
      if (!alive[t]) continue;
      for (auto& v : T[t])
        if (v == b) v = a;
      VT[a].push_back(t);
    }
    VT[b].clear();
    vertex_alive[b] = 0;
    clean(a);
    for (std::uint32_t w : neighbours(a)) {
      clean(w);
      queue.emplace(cost(std::min(a, w), std::max(a, w)), std::min(a, w), std::max(a, w));
    }
  }

  // One pass over every edge, cheapest first, until `target` triangles are left.
  void pass(double max_edge, std::size_t target) {
    EdgeQueue queue;
    for (std::size_t t = 0; t < T.size(); ++t)
      for (int e = 0; e < 3 && alive[t]; ++e) {
        const std::uint32_t a = T[t][e], b = T[t][(e + 1) % 3];
        if (a < b) queue.emplace(cost(a, b), a, b);
      }
    while (alive_count > target && !queue.empty()) {
      const auto [len, a, b] = queue.top();
      queue.pop();
      if (!vertex_alive[a] || !vertex_alive[b] || cost(a, b) != len) continue;
      std::vector<std::uint32_t> shared;
      if (!collapsible(a, b, shared)) continue;
      const dvec3 m = field.project(0.5 * (P[a] + P[b]));
      if (!keeps_shape(a, b, shared, m, max_edge)) continue;
      collapse(a, b, shared, m, queue);
    }
  }
};

}  // namespace

void decimate(TriMesh& mesh, const Field& field, std::size_t target) {
  Decimator d(mesh, field);
  double area = 0.0;
  for (const auto& t : d.T) area += 0.5 * glm::length(triangle_normal(d.P[t[0]], d.P[t[1]], d.P[t[2]]));
  const double target_edge = std::sqrt(4.0 * area / (std::sqrt(3.0) * double(target)));
  // Passes with a growing allowance for long edges, until the budget is met.
  for (int pass = 0; pass < 6 && d.alive_count > target; ++pass) d.pass((1.7 + 0.5 * pass) * target_edge, target);
  compact(mesh, d.alive);
}

void relax(TriMesh& mesh, const Field& field, int iterations) {
  auto& P = mesh.positions;
  const auto& T = mesh.triangles;
  Adjacency adj(mesh);
  std::vector<std::vector<std::uint32_t>> ring(P.size());
  for (std::uint32_t v = 0; v < P.size(); ++v) {
    for (std::uint32_t t : adj.vertex_triangles[v])
      for (std::uint32_t w : T[t])
        if (w != v) ring[v].push_back(w);
    std::sort(ring[v].begin(), ring[v].end());
    ring[v].erase(std::unique(ring[v].begin(), ring[v].end()), ring[v].end());
  }
  for (int it = 0; it < iterations; ++it)
    for (std::uint32_t v = 0; v < P.size(); ++v) {
      dvec3 c(0.0);
      for (std::uint32_t w : ring[v]) c += P[w];
      c /= double(ring[v].size());
      const dvec3 g = glm::normalize(field.gradient(P[v]));
      dvec3 d = c - P[v];
      d -= glm::dot(d, g) * g;
      const dvec3 moved = field.project(P[v] + 0.6 * d);
      bool ok = true;
      for (std::uint32_t t : adj.vertex_triangles[v]) {
        dvec3 q[3];
        for (int i = 0; i < 3; ++i) q[i] = T[t][i] == v ? moved : P[T[t][i]];
        const dvec3 n = triangle_normal(q[0], q[1], q[2]);
        const dvec3 gc = field.gradient((q[0] + q[1] + q[2]) / 3.0);
        if (glm::dot(n, gc) <= 0.3 * glm::length(n) * glm::length(gc) || quality(q[0], q[1], q[2]) < 0.05) {
          ok = false;
          break;
        }
      }
      if (ok) P[v] = moved;
    }
}

}  // namespace catgen
