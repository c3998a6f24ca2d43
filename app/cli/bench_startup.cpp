#include "app/cli/bench_startup.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "app/common/usage_error.hpp"
#include "core/error.hpp"

extern char** environ;

namespace skinlab::cli {

namespace {

constexpr int kRuns = 5;
constexpr const char* kFirstFrame = "first frame after ";

// A program built beside skinlab-cli (build/bin).
std::string sibling(const char* name) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path path = exe.parent_path() / name;
  if (ec || !std::filesystem::exists(path, ec))
    throw Error(std::string("bench startup: no ") + name +
                " beside skinlab-cli (build it: it is a target of the build)");
  return path.string();
}

struct Run {
  double first_frame_s = -1.0;  // from the process's start, as it printed it
  double peak_mb = 0.0;
};

// Reads the child's stdout to its end; the seconds on its "first frame after" line.
double first_frame_seconds(int fd) {
  std::string out;
  char buffer[4096];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  const std::size_t at = out.find(kFirstFrame);
  return at == std::string::npos ? -1.0 : std::atof(out.c_str() + at + std::strlen(kFirstFrame));
}

// One start of `argv[0]` with its output on a pipe; waits for its end.
Run run_once(const std::vector<std::string>& args) {
  int fds[2];
  if (pipe(fds) != 0) throw Error(std::string("bench startup: pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (spawned != 0) {
    close(fds[0]);
    throw Error("bench startup: cannot start " + args[0] + ": " + std::strerror(spawned));
  }
  Run run;
  run.first_frame_s = first_frame_seconds(fds[0]);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || run.first_frame_s < 0.0)
    throw Error("bench startup: " + args[0] + " stopped before its first frame (exit status " +
                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  run.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  return run;
}

struct Figures {
  double first_frame_s = 0.0, peak_mb = 0.0;
};

struct Comparison {
  Figures app, bare;
  double gap_s = 0.0;  // the median over the pairs of app - bare
};

// kRuns pairs of starts, the floor then the viewer, after one of each to warm the
// file and shader caches: both see the same load, which other processes change
// from second to second, and each pair's difference is the viewer's own cost.
Comparison measure(const std::vector<std::string>& app_args, const std::vector<std::string>& bare_args) {
  run_once(bare_args);
  run_once(app_args);
  std::vector<double> app_s, app_mb, bare_s, bare_mb, gaps;
  for (int i = 0; i < kRuns; ++i) {
    const Run bare = run_once(bare_args);
    const Run app = run_once(app_args);
    bare_s.push_back(bare.first_frame_s);
    bare_mb.push_back(bare.peak_mb);
    app_s.push_back(app.first_frame_s);
    app_mb.push_back(app.peak_mb);
    gaps.push_back(app.first_frame_s - bare.first_frame_s);
  }
  return {{median(app_s), median(app_mb)}, {median(bare_s), median(bare_mb)}, median(gaps)};
}

double load_average() {
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

void print_startup_json(const std::string& model, const Comparison& c, double load) {
  JsonWriter j;
  j.begin_object();
  j.field("model", model.empty() ? std::string("(default)") : model).field("runs", kRuns);
  j.field("first_frame_s", c.app.first_frame_s).field("peak_mb", c.app.peak_mb);
  j.field("bare_first_frame_s", c.bare.first_frame_s).field("bare_peak_mb", c.bare.peak_mb);
  j.field("gap_s", c.gap_s).field("load_average", load);
  j.end_object();
  std::printf("%s\n", j.str().c_str());
}

void print_startup_table(const std::string& model, const char* display, const Comparison& c, double load) {
  std::printf(
      "bench startup: `skinlab %s--frames 1` on DISPLAY=%s, median of %d starts after a warm-up,\n"
      "each after one of the floor;\n"
      "time from the process's start to its first frame swapped; load average %.2f\n\n",
      model.empty() ? "" : (model + " ").c_str(), display, kRuns, load);
  std::printf("%-40s %12s %10s\n", "", "first frame", "peak RSS");
  std::printf("%-40s %10.3f s %7.1f MB\n", "skinlab", c.app.first_frame_s, c.app.peak_mb);
  std::printf("%-40s %10.3f s %7.1f MB\n", "bare GLFW + glad + ImGui (the floor)", c.bare.first_frame_s,
              c.bare.peak_mb);
  std::printf("%-40s %10.3f s\n", "skinlab - floor (median of the pairs)", c.gap_s);
  std::printf("\ntargets: first frame <= 0.5 s: %s; peak <= 130 MB: %s\n",
              c.app.first_frame_s <= 0.5 ? "met" : "NOT met", c.app.peak_mb <= 130.0 ? "met" : "NOT met");
}

}  // namespace

int bench_startup(const Options& o) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw UsageError(
        "bench startup: needs a display (DISPLAY is not set); run it under one, e.g. "
        "xvfb-run -a -s \"-screen 0 1280x800x24\" skinlab-cli bench startup");
  std::vector<std::string> viewer{sibling("skinlab")};
  const std::string model = o.get("--model", "");
  if (!model.empty()) viewer.push_back(model);
  viewer.insert(viewer.end(), {"--frames", "1"});
  const double load_before = load_average();
  const Comparison c = measure(viewer, {sibling("skinlab-bare-viewer"), "--frames", "1"});
  if (o.has("--json")) print_startup_json(model, c, load_before);
  else print_startup_table(model, display, c, load_before);
  return 0;
}

}  // namespace skinlab::cli
