#include "app/cli/bench_cor.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <cstdio>
#include <vector>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "core/error.hpp"
#include "core/io/model_loader.hpp"
#include "core/skin/centres_of_rotation.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab::cli {

namespace {

constexpr int kRuns = 5;
constexpr double kTargetMs = 1000.0;  // the course's and the project's cat, on 2 cores

constexpr std::size_t kLarge = 50000;  // vertices: timed once, without a warm-up
struct CorTiming {
  std::string name;
  std::size_t vertices = 0, triangles = 0, rows = 0, single = 0, fallbacks = 0;
  int grid = 0;
  double ms_two = 0.0, ms_all = 0.0;
};

// The median of kRuns computations after a warm-up (a large model: one), on `threads` threads.
double time_centres(const Model& m, int threads) {
  const bool large = m.mesh.vertex_count() > kLarge;
  if (!large) compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, cor_sigma(), threads);
  std::vector<double> ms;
  for (int i = 0; i < (large ? 1 : kRuns); ++i) {
    const auto start = std::chrono::steady_clock::now();
    compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, cor_sigma(), threads);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return median(ms);
}

// `m` with every triangle cut into four at its edges' midpoints (positions and
// weights interpolated, the six largest weights kept): a denser mesh of the same
// shape and weights, as a large imported model would be.
Model subdivided(const Model& m) {
  Model out = m;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
  std::vector<std::array<float, 64>> dense;  // per new vertex: weights by joint (<= 64 joints)
  const auto weights_of = [&](std::uint32_t v) {
    std::array<float, 64> w{};
    for (int i = 0; i < kMaxInfluences; ++i)
      w[static_cast<std::size_t>(m.weights.joints[v * kMaxInfluences + static_cast<std::size_t>(i)]) % 64] +=
          m.weights.weights[v * kMaxInfluences + static_cast<std::size_t>(i)];
    return w;
  };
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    const auto [it, fresh] = midpoints.try_emplace({key.first, key.second}, static_cast<std::uint32_t>(out.mesh.positions.size()));
    if (fresh) {
      out.mesh.positions.push_back(0.5f * (m.mesh.positions[a] + m.mesh.positions[b]));
      out.mesh.normals.push_back(glm::normalize(m.mesh.normals[a] + m.mesh.normals[b] + glm::vec3(1e-6f)));
      std::array<float, 64> w = weights_of(a);
      const std::array<float, 64> wb = weights_of(b);
      for (std::size_t j = 0; j < 64; ++j) w[j] = 0.5f * (w[j] + wb[j]);
      dense.push_back(w);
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
  for (std::size_t v = old; v < out.mesh.positions.size(); ++v) {
    std::array<std::pair<float, int>, 64> order;
    for (int j = 0; j < 64; ++j) order[static_cast<std::size_t>(j)] = {dense[v - old][static_cast<std::size_t>(j)], j};
    std::partial_sort(order.begin(), order.begin() + kMaxInfluences, order.end(), std::greater<>());
    float sum = 0.0f;
    for (int i = 0; i < kMaxInfluences; ++i) sum += order[static_cast<std::size_t>(i)].first;
    for (int i = 0; i < kMaxInfluences; ++i)
      out.weights.set(v, i, order[static_cast<std::size_t>(i)].second, order[static_cast<std::size_t>(i)].first / sum);
  }
  out.mesh.uvs.clear();
  return out;
}

CorTiming time_loaded(const std::string& name, const Model& m);

CorTiming time_model(const std::string& name, const ModelRequest& request) {
  return time_loaded(name, load_model(request));
}

CorTiming time_loaded(const std::string& name, const Model& m) {
  const auto start = std::chrono::steady_clock::now();
  const CentresOfRotation c = compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, cor_sigma(), 2);
  const double first_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  CorTiming t{name, m.mesh.vertex_count(), m.mesh.indices.size() / 3, c.distinct_weights, c.single_joint,
              c.fallbacks, c.weight_grid, 0.0, 0.0};
  const bool large = m.mesh.vertex_count() > kLarge;
  t.ms_two = large ? first_ms : time_centres(m, 2);
  t.ms_all = large && ThreadPool::hardware_threads() == 2 ? first_ms : time_centres(m, ThreadPool::hardware_threads());
  return t;
}

}  // namespace

int bench_cor(const Options& o, const std::string& course_cat) {
  std::vector<std::pair<std::string, ModelRequest>> models;
  if (o.has("--model")) {
    ModelRequest r;
    r.model = o.get("--model", "");
    models.push_back({r.model, r});
  } else {
    models.push_back({"cylinder", ModelRequest{}});
    if (!course_cat.empty()) {
      ModelRequest r;
      r.model = course_cat;
      models.push_back({"tp-cat", r});
    }
    ModelRequest own;
    own.model = "cat";
    models.push_back({"cat", own});
  }
  std::vector<CorTiming> timings;
  for (const auto& [name, request] : models) timings.push_back(time_model(name, request));
  if (o.has("--large")) {
    // The project's cat four and sixteen times as dense: what a large import costs (minutes).
    ModelRequest own;
    own.model = "cat";
    const Model x4 = subdivided(load_model(own));
    timings.push_back(time_loaded("cat x4", x4));
    timings.push_back(time_loaded("cat x16", subdivided(x4)));
  }
  if (o.has("--json")) {
    JsonWriter j;
    j.begin_object();
    for (const CorTiming& t : timings) j.field(t.name + "_ms_2_threads", t.ms_two);
    j.end_object();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf("bench cor: centres of rotation precomputed, sigma %g, median of %d after a warm-up (over %zu vertices: "
              "one run); %d cores here; grid 0: exact\n\n",
              static_cast<double>(cor_sigma()), kRuns, kLarge, ThreadPool::hardware_threads());
  std::printf("%-10s %9s %9s %9s %9s %9s %5s %11s %11s\n", "model", "vertices", "triangles", "rows", "1-joint",
              "fallback", "grid", "2 threads", "all");
  for (const CorTiming& t : timings) {
    std::printf("%-10s %9zu %9zu %9zu %9zu %9zu %5d %8.1f ms %8.1f ms", t.name.c_str(), t.vertices, t.triangles,
                t.rows, t.single, t.fallbacks, t.grid, t.ms_two, t.ms_all);
    if (t.name == "tp-cat" || t.name == "cat")
      std::printf("   target <= %.0f ms on 2: %s", kTargetMs, t.ms_two <= kTargetMs ? "met" : "NOT met");
    std::printf("\n");
  }
  return 0;
}

}  // namespace skinlab::cli
