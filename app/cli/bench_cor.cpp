#include "app/cli/bench_cor.hpp"

#include <chrono>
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

struct CorTiming {
  std::string name;
  std::size_t vertices = 0, triangles = 0, rows = 0, single = 0, fallbacks = 0;
  double ms_two = 0.0, ms_all = 0.0;
};

// The median of kRuns computations after a warm-up, on `threads` threads.
double time_centres(const Model& m, int threads) {
  compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, cor_sigma(), threads);
  std::vector<double> ms;
  for (int i = 0; i < kRuns; ++i) {
    const auto start = std::chrono::steady_clock::now();
    compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, cor_sigma(), threads);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return median(ms);
}

CorTiming time_model(const std::string& name, const ModelRequest& request) {
  const Model m = load_model(request);
  const CentresOfRotation c = compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, cor_sigma());
  CorTiming t{name, m.mesh.vertex_count(), m.mesh.indices.size() / 3, c.distinct_weights, c.single_joint,
              c.fallbacks, 0.0, 0.0};
  t.ms_two = time_centres(m, 2);
  t.ms_all = time_centres(m, ThreadPool::hardware_threads());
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
  if (o.has("--json")) {
    JsonWriter j;
    j.begin_object();
    for (const CorTiming& t : timings) j.field(t.name + "_ms_2_threads", t.ms_two);
    j.end_object();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf("bench cor: centres of rotation precomputed, sigma %g, median of %d after a warm-up; %d cores here\n\n",
              static_cast<double>(cor_sigma()), kRuns, ThreadPool::hardware_threads());
  std::printf("%-10s %9s %9s %9s %9s %9s %11s %11s\n", "model", "vertices", "triangles", "rows", "1-joint", "fallback",
              "2 threads", "all");
  for (const CorTiming& t : timings) {
    std::printf("%-10s %9zu %9zu %9zu %9zu %9zu %8.1f ms %8.1f ms", t.name.c_str(), t.vertices, t.triangles, t.rows,
                t.single, t.fallbacks, t.ms_two, t.ms_all);
    if (t.name != "cylinder")
      std::printf("   target <= %.0f ms on 2: %s", kTargetMs, t.ms_two <= kTargetMs ? "met" : "NOT met");
    std::printf("\n");
  }
  return 0;
}

}  // namespace skinlab::cli
