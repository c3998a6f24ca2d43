// skinlab-cli bench BENCHMARK: how fast the inner loops run on this machine, one
// benchmark a subcommand (each in its bench_*.cpp). A benchmark, never a test: figures are medians of several runs
// after a warm-up, and the ratios inside one run are what to compare.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/cli/bench_cor.hpp"
#include "app/cli/bench_gpu.hpp"
#include "app/cli/bench_load.hpp"
#include "app/cli/bench_pose.hpp"
#include "app/cli/bench_skin.hpp"
#include "app/cli/bench_startup.hpp"
#include "app/cli/bench_weights.hpp"
#include "app/cli/command.hpp"
#include "core/error.hpp"
#include "core/names.hpp"
#include "skinlab/course_cat_dir.hpp"

namespace skinlab::cli {

namespace {

// The course's cat: $SKINLAB_TP_CAT when it holds the cat (chosen when the program
// runs), else the one the build found (CMakeLists.txt's, the tests' too) while it is
// still there. Empty if neither.
std::string find_course_cat() {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* dir : {static_cast<const char*>(std::getenv("SKINLAB_TP_CAT")), kBuildCourseCatDir})
    if (dir && *dir && fs::exists(fs::path(dir) / "cat.obj", ec)) return dir;
  return {};
}

// --model, or the course's cat.
std::string chosen_model(const Options& o, const std::string& what) {
  const std::string model = o.get("--model", find_course_cat());
  if (model.empty())
    throw Error("bench " + what + ": the course's cat is not in ../shared/tp-cat (set SKINLAB_TP_CAT or give --model)");
  return model;
}

// The benchmarks, in the order the usage lists them: a new one is a row here.
struct Benchmark {
  const char* name;
  int (*run)(const Options& o);
};
const Benchmark kBenchmarks[] = {
    {"skin", [](const Options& o) { return bench_skin(o, chosen_model(o, "skin")); }},
    {"gpu", [](const Options& o) { return bench_gpu(o, chosen_model(o, "gpu")); }},
    {"load", [](const Options& o) { return bench_load(o, find_course_cat()); }},
    {"pose", bench_pose},
    {"startup", bench_startup},
    {"cor", [](const Options& o) { return bench_cor(o, find_course_cat()); }},
    {"weights", [](const Options& o) { return bench_weights(o, find_course_cat()); }},
};

// The benchmarks' names joined: by `separator`, or (empty) as "a, b or c".
std::string benchmark_names(const std::string& separator) {
  std::vector<std::string_view> names;
  for (const Benchmark& b : kBenchmarks) names.push_back(b.name);
  return joined_names(names, separator);
}

int run(const Options& o) {
  const std::string expected = "bench: expected " + benchmark_names("");
  if (o.positional.empty()) throw UsageError(expected);
  const std::string& what = o.positional[0];
  for (const Benchmark& b : kBenchmarks)
    if (what == b.name) return b.run(o);
  throw UsageError(expected + ", not '" + what + "'");
}

}  // namespace

const Command& bench_command() {
  static const Command c{
      "bench",
      benchmark_names("|"),
      "how fast the inner loops run on this machine: medians of several runs, never a test",
      {"--model",
       OptionUse("--vertices")
           .with_meaning("bench skin: the model tiled to at least N vertices")
           .with_default("1000000"),
       OptionUse("--out").with_value("FRAME.png").with_meaning("bench gpu: its last GPU-skinned frame, to look at"),
       OptionUse("--large").with_meaning(
           "bench cor and bench weights: also the project's cat subdivided, larger models"),
       OptionUse("--candidates")
           .with_meaning("bench weights: also the candidate methods that --weights does not offer"),
       "--json"},
      1,
      run,
      {{benchmark_names("|"), "the benchmark (docs/performance.md says what each measures)"}}};
  return c;
}

}  // namespace skinlab::cli
