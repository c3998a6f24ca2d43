// Models read in the background (app/viewer/model_loading.hpp, ViewerApp's
// select_in_background / poll_loading): the current model draws on meanwhile,
// and stays when the load fails or is cancelled. Waits on the load's own
// "finished" flag, never on time.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/viewer/start.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/io/gltf_writer.hpp"
#include "tests/viewer/headless_context.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

void context() { test::viewer_context(); }

// The cylinder as a binary glTF in `dir`: an import, of a model the test knows.
std::string cylinder_glb(const test::ScratchDir& dir) {
  const std::string glb = (dir.path() / "cylinder.glb").string();
  write_gltf(glb, make_cylinder(CylinderParams{}), {0});
  return glb;
}

// The cylinder first (shown), then `file`.
ViewerApp cylinder_then(const std::string& file) {
  ModelRequest cylinder, other;
  other.model = file;
  return ViewerApp(make_slots({cylinder, other}, {}), ViewSettings{});
}

void wait_for_load(ViewerApp& app) {
  while (app.loading() && !app.loading()->finished()) std::this_thread::yield();
  app.poll_loading(1.0f);
}

// Sets an environment variable for the scope.
struct ScopedEnv {
  const char* name;
  ScopedEnv(const char* n, const char* value) : name(n) { setenv(n, value, 1); }
  ~ScopedEnv() { unsetenv(name); }
};

// This process's children (/proc/self/task/*/children).
std::size_t child_processes() {
  std::size_t count = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream in(task.path() / "children");
    for (long pid; in >> pid;) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("background load: an import is read on a worker, then uploaded and shown", "[app][loading]") {
  context();
  test::ScratchDir dir("loading");
  ViewerApp app = cylinder_then(cylinder_glb(dir));
  app.select(0, 1.0f);
  const Model* cylinder = app.model();
  REQUIRE(cylinder);
  REQUIRE(app.reads_in_background(1));  // an import
  app.select_in_background(1, 1.0f);
  REQUIRE(app.loading());
  CHECK(app.current() == 0);  // the cylinder draws on meanwhile
  CHECK(app.model() == cylinder);
  wait_for_load(app);
  CHECK_FALSE(app.loading());
  CHECK(app.current() == 1);
  REQUIRE(app.model());
  CHECK(app.model()->mesh.vertex_count() == cylinder->mesh.vertex_count());
  CHECK_FALSE(app.reads_in_background(1));  // read once: shown again at once
}

TEST_CASE("background load: a failure keeps the current model and the slot's one-line error", "[app][loading]") {
  context();
  test::ScratchDir dir("loading");
  const std::string bad = (dir.path() / "broken.gltf").string();
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("{ not json", f);
    std::fclose(f);
  }
  ViewerApp app = cylinder_then(bad);
  app.select(0, 1.0f);
  const Model* cylinder = app.model();
  app.select_in_background(1, 1.0f);
  wait_for_load(app);
  CHECK(app.current() == 0);
  CHECK(app.model() == cylinder);
  CHECK(app.slot(1).error.find(bad) != std::string::npos);
  CHECK(app.slot(1).error.find('\n') == std::string::npos);
}

TEST_CASE("background load: cancel stops a spinning importer and keeps the current model", "[app][loading]") {
  context();
  const ScopedEnv spin("SKINLAB_TEST_IMPORTER", "spin");  // the importer never answers
  // ... for ten minutes: a cancel that does not kill it leaves this test hanging (ctest's limit fails it).
  const ScopedEnv limit("SKINLAB_IMPORT_CPU_SECONDS", "600");
  test::ScratchDir dir("loading");
  ViewerApp app = cylinder_then(cylinder_glb(dir));
  app.select(0, 1.0f);
  const Model* cylinder = app.model();
  app.select_in_background(1, 1.0f);
  REQUIRE(app.loading());
  CHECK_FALSE(app.loading()->finished());                    // the child spins until its 30 s CPU limit
  while (child_processes() == 0) std::this_thread::yield();  // the importer has started
  app.poll_loading(1.0f);
  CHECK(app.model() == cylinder);
  app.cancel_loading();
  CHECK_FALSE(app.loading());
  CHECK(app.model() == cylinder);
  CHECK_FALSE(app.slot(1).tried);  // not read: choosing it again starts over
  while (app.cancelled_loads_running() > 0) std::this_thread::yield();
  CHECK(child_processes() == 0);  // killed and reaped
}

TEST_CASE("start-up: the first model loads in the background unless the command line needs it at once",
          "[app][loading]") {
  auto mode = [](std::vector<std::string> words) { return startup_background_loading(parse_viewer_args(words)); };
  using Mode = ViewerApp::BackgroundLoading;
  CHECK(mode({"cylinder"}) == Mode::all);
  CHECK(mode({"cylinder", "--print-frames"}) == Mode::imports);  // a test's first frames show its model
  for (const std::vector<std::string>& scripted : {std::vector<std::string>{"--frames", "3"},
                                                   {"--screenshot", "x.png"},
                                                   {"--clip", "bend"},
                                                   {"--frame", "2"},
                                                   {"--heat", "0"},
                                                   {"--lesson", "2"},
                                                   {"--select", "joint:0"},
                                                   {"--auto-blink", "3"}}) {
    std::vector<std::string> words{"cylinder", "--print-frames"};
    words.insert(words.end(), scripted.begin(), scripted.end());
    INFO(scripted[0]);
    CHECK(mode(words) == Mode::none);
  }
}
