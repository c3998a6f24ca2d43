#include "app/cli/bench_load.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "core/error.hpp"
#include "core/io/model_loader.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab::cli {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kLoadRuns = 9;

struct LoadResult {
  std::string name;
  double ms = 0.0, target_ms = 0.0;  // target 0: none
  std::string skipped;               // why it did not load
};

// The median time of kLoadRuns loads, after a warm-up, of the cylinder, the
// course's cat (where found) and the project's cat.
std::vector<LoadResult> time_loads(const std::string& course_cat) {
  struct Entry {
    std::string name;
    ModelRequest request;
    double target_ms;  // 0: none
  };
  std::vector<Entry> entries;
  entries.push_back({"cylinder", ModelRequest{}, 0.0});
  if (!course_cat.empty()) {
    ModelRequest r;
    r.model = course_cat;
    entries.push_back({"tp-cat", r, 150.0});
  }
  ModelRequest own;
  own.model = "cat";
  entries.push_back({"cat", own, 50.0});

  std::vector<LoadResult> results;
  for (const Entry& e : entries) {
    LoadResult r{e.name, 0.0, e.target_ms, {}};
    try {
      load_model(e.request);  // warm-up (and the check that it loads at all)
      std::vector<double> t;
      for (int i = 0; i < kLoadRuns; ++i) {
        const Clock::time_point start = Clock::now();
        const Model m = load_model(e.request);
        t.push_back(seconds_since(start));
      }
      r.ms = 1e3 * median(t);
    } catch (const Error& error) {
      r.skipped = error.what();
    }
    results.push_back(r);
  }
  return results;
}

}  // namespace

int bench_load(const Options& o, const std::string& course_cat) {
  const std::vector<LoadResult> results = time_loads(course_cat);
  if (o.has("--json")) {
    JsonWriter j;
    j.begin_object();
    for (const LoadResult& r : results)
      if (r.skipped.empty()) j.field(r.name, r.ms);
    j.end_object();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf("bench load: median of %d loads after a warm-up; machine: %d cores, %s\n\n", kLoadRuns,
              ThreadPool::hardware_threads(), cpu_model().c_str());
  for (const LoadResult& r : results) {
    if (!r.skipped.empty()) {
      std::printf("%-10s %10s   not loaded: %s\n", r.name.c_str(), "-", r.skipped.c_str());
      continue;
    }
    std::printf("%-10s %7.2f ms", r.name.c_str(), r.ms);
    if (r.target_ms > 0.0) std::printf("   target < %.0f ms: %s", r.target_ms, r.ms < r.target_ms ? "met" : "NOT met");
    std::printf("\n");
  }
  return 0;
}

}  // namespace skinlab::cli
