#include "app/cli/bench_cor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <vector>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "core/error.hpp"
#include "core/io/model_loader.hpp"
#include "core/model/subdivision.hpp"
#include "core/skin/centres_of_rotation.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab::cli {

namespace {

constexpr int kRuns = 5;
constexpr float kSigma = kDefaultCorSigma;  // the paper's: bench takes no --cor-sigma
constexpr double kTargetMs = 1000.0;        // the course's and the project's cat, on 2 cores

constexpr std::size_t kLarge = 50000;  // vertices: timed once, without a warm-up
struct CorTiming {
  std::string name;
  std::size_t vertices = 0, triangles = 0, rows = 0, single = 0, fallbacks = 0;
  int grid = 0;
  double ms_two = 0.0, ms_all = 0.0;
  double cpu_ms = 0.0;  // the processor time of the first 2-thread run, all threads: what load does not inflate much
};

// The median of kRuns computations after a warm-up (a large model: one), on `threads` threads.
double time_centres(const Model& m, int threads) {
  const bool large = m.mesh.vertex_count() > kLarge;
  if (!large) compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, kSigma, threads);
  std::vector<double> ms;
  for (int i = 0; i < (large ? 1 : kRuns); ++i) {
    const auto start = std::chrono::steady_clock::now();
    compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, kSigma, threads);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return median(ms);
}

CorTiming time_loaded(const std::string& name, const Model& m);

CorTiming time_model(const std::string& name, const ModelRequest& request) {
  return time_loaded(name, load_model(request));
}

double cpu_ms_since(std::clock_t start) { return 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC; }

CorTiming time_loaded(const std::string& name, const Model& m) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const CentresOfRotation c = compute_centres_of_rotation(m.mesh.positions, m.weights, m.mesh, m.weights, kSigma, 2);
  const double cpu_ms = cpu_ms_since(cpu_start);
  const double first_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  CorTiming t{name,
              m.mesh.vertex_count(),
              m.mesh.indices.size() / 3,
              c.distinct_weights,
              c.single_joint,
              c.fallbacks,
              c.weight_grid,
              0.0,
              0.0,
              cpu_ms};
  const bool large = m.mesh.vertex_count() > kLarge;
  t.ms_two = large ? first_ms : time_centres(m, 2);
  t.ms_all = large && ThreadPool::hardware_threads() == 2 ? first_ms : time_centres(m, ThreadPool::hardware_threads());
  return t;
}

// A fixed workload that no change to the precomputation moves, timed on 2 threads
// beside the large models: their time over it is about the same on a loaded
// machine as on a quiet one (both slow down alike), where wall times are not.
double reference_ms() {
  constexpr int kTerms = 20'000'000;  // per thread
  std::vector<double> sums(2);
  ThreadPool pool(2);
  const auto start = std::chrono::steady_clock::now();
  pool.run(2, [&](int part) {
    double sum = 0.0;
    for (int i = 0; i < kTerms; ++i) sum += std::exp(-1e-7 * static_cast<double>(i + part));
    sums[static_cast<std::size_t>(part)] = sum;
  });
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!(sums[0] > 0.0 && sums[1] > 0.0)) throw Error("bench cor: the reference loop summed nothing");  // keeps the loop
  return ms;
}

constexpr double kLargeTargetMs = 5000.0;  // 100k vertices and more, on 2 quiet cores

void print_large_verdict(const std::vector<CorTiming>& timings, double reference) {
  for (const CorTiming& t : timings) {
    if (t.vertices < 100000) continue;
    std::printf(
        "\n%s: %.0f ms on 2 threads, %.0f ms of processor time on all threads (a quiet 2-core run: between half of it "
        "and all of it); the "
        "reference loop (2 threads, 2 x 2e7 std::exp) %.0f ms, %s = %.2f references; target <= %.0f ms on "
        "2 quiet cores\n",
        t.name.c_str(), t.ms_two, t.cpu_ms, reference, t.name.c_str(), t.ms_two / reference, kLargeTargetMs);
  }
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
  double reference = 0.0;
  for (const auto& [name, request] : models) timings.push_back(time_model(name, request));
  if (o.has("--large")) {
    // The project's cat four and sixteen times as dense: what a large import costs.
    ModelRequest own;
    own.model = "cat";
    const Model x4 = subdivided(load_model(own));
    timings.push_back(time_loaded("cat x4", x4));
    timings.push_back(time_loaded("cat x16", subdivided(x4)));
    reference = reference_ms();
  }
  if (o.has("--json")) {
    JsonWriter j;
    j.begin_object();
    for (const CorTiming& t : timings) {
      j.field(t.name + "_ms_2_threads", t.ms_two);
      j.field(t.name + "_cpu_ms", t.cpu_ms);
    }
    if (reference > 0.0) j.field("reference_ms", reference);
    j.end_object();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf(
      "bench cor: centres of rotation precomputed, sigma %g, median of %d after a warm-up (over %zu vertices: "
      "one run); %d cores here; grid 0: exact\n\n",
      static_cast<double>(kSigma), kRuns, kLarge, ThreadPool::hardware_threads());
  std::printf("%-10s %9s %9s %9s %9s %9s %5s %11s %11s %11s\n", "model", "vertices", "triangles", "rows", "1-joint",
              "fallback", "grid", "2 threads", "all", "cpu");
  for (const CorTiming& t : timings) {
    std::printf("%-10s %9zu %9zu %9zu %9zu %9zu %5d %8.1f ms %8.1f ms %8.1f ms", t.name.c_str(), t.vertices,
                t.triangles, t.rows, t.single, t.fallbacks, t.grid, t.ms_two, t.ms_all, t.cpu_ms);
    if (t.name == "tp-cat" || t.name == "cat")
      std::printf("   target <= %.0f ms on 2: %s", kTargetMs, t.ms_two <= kTargetMs ? "met" : "NOT met");
    std::printf("\n");
  }
  if (reference > 0.0) print_large_verdict(timings, reference);
  return 0;
}

}  // namespace skinlab::cli
