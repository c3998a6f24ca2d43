#include "app/cli/bench_weights.hpp"

#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "core/io/model_loader.hpp"
#include "core/model/subdivision.hpp"
#include "core/rig/geodesic_voxel_weights.hpp"
#include "core/rig/weight_method.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab::cli {

namespace {

constexpr int kRuns = 5;
constexpr std::size_t kLarge = 50000;  // vertices: timed once, without a warm-up
constexpr int kThreads = 2;

struct Subject {
  std::string name;
  Model model;
  double heat_target_s = 0.0;  // issue 30's, for heat; twice that for the never-failing method
};

struct Row {
  std::string model, method;
  WeightsReport report;
  double median_s = 0.0, target_s = 0.0;
};

using Compute = std::function<ComputedWeights(const Model&)>;

Row time_method(const Subject& s, const std::string& method, const Compute& compute, double target_s) {
  const bool large = s.model.mesh.vertex_count() > kLarge;
  std::vector<double> seconds;
  Row row{s.name, method, {}, 0.0, target_s};
  for (int i = 0; i < (large ? 1 : kRuns + 1); ++i) {
    const auto start = std::chrono::steady_clock::now();
    const ComputedWeights w = compute(s.model);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (i == 0) row.report = w.report;
    if (large || i > 0) seconds.push_back(t);  // the first is the warm-up
  }
  row.median_s = median(seconds);
  return row;
}

}  // namespace

int bench_weights(const Options& o, const std::string& course_cat) {
  std::vector<Subject> subjects;
  const auto load = [](const std::string& model) {
    ModelRequest r;
    r.model = model;
    return load_model(r);
  };
  if (o.has("--model")) {
    subjects.push_back({o.get("--model"), load(o.get("--model")), 0.0});
  } else {
    subjects.push_back({"cylinder", load("cylinder"), 0.0});
    if (!course_cat.empty()) subjects.push_back({"tp-cat", load(course_cat), 0.15});
    subjects.push_back({"cat", load("cat"), 0.4});
  }
  if (o.has("--large")) subjects.push_back({"cat x16", subdivided(subdivided(load("cat"))), 5.0});

  std::vector<Row> rows;
  for (const Subject& s : subjects) {
    for (const WeightMethod m : kWeightMethods) {
      const double target = m == WeightMethod::heat ? s.heat_target_s : 2.0 * s.heat_target_s;
      rows.push_back(time_method(
          s, weight_method_name(m),
          [m](const Model& model) {
            return compute_weights(model.mesh, model.skeleton.parents, model.bind_global, m, kThreads);
          },
          target));
    }
    if (o.has("--candidates"))
      rows.push_back(time_method(
          s, "heat-geo",
          [](const Model& model) {
            WeightsProgress unread;
            return heat_with_geodesic_sources(model.mesh, model.skeleton.parents, model.bind_global, kThreads, unread);
          },
          2.0 * s.heat_target_s));
  }
  if (o.has("--json")) {
    JsonWriter j;
    j.begin_object();
    for (const Row& r : rows) j.field(r.model + "_" + r.method + "_s", r.median_s);
    j.end_object();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf(
      "bench weights: automatic weights on %d threads, median of %d after a warm-up (over %zu vertices: one "
      "run); %d cores here\n\n",
      kThreads, kRuns, kLarge, ThreadPool::hardware_threads());
  std::printf("%-9s %-9s %8s %8s %8s %8s %8s %5s %10s\n", "model", "method", "vertices", "points", "direct", "indirect",
              "fallback", "max", "time");
  for (const Row& r : rows) {
    std::printf("%-9s %-9s %8zu %8zu %8zu %8zu %8zu %5d %8.3f s", r.model.c_str(), r.method.c_str(), r.report.vertices,
                r.report.points, r.report.direct, r.report.indirect, r.report.fallback, r.report.max_influences,
                r.median_s);
    if (r.target_s > 0.0)
      std::printf("   target <= %.2f s: %s", r.target_s, r.median_s <= r.target_s ? "met" : "NOT met");
    std::printf("\n");
  }
  std::printf(
      "\ndirect: heat, a bone visible from the point; geodesic, a bone reached through the solid. indirect: "
      "heat, heated through the surface only; geodesic, reached across empty space. fallback: the nearest "
      "bone in a straight line (heat: a piece that sees no bone). max: the most influences on a vertex.\n");
  return 0;
}

}  // namespace skinlab::cli
