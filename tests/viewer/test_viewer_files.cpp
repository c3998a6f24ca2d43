// Opening models while the viewer runs, without a window: the drop handler (the
// paths GLFW's drop callback hands over), the recent-files store, the names the
// panel shows, what the file browser lists; and the viewer's --clip and --show
// read as skinlab-cli reads them.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "app/common/option_values.hpp"
#include "app/viewer/directory_listing.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/model_names.hpp"
#include "app/viewer/open_models.hpp"
#include "app/viewer/recent_files.hpp"
#include "app/viewer/start.hpp"
#include "app/viewer/typed_path.hpp"
#include "app/viewer/viewer_args.hpp"
#include "core/model/cylinder.hpp"
#include "core/io/gltf_writer.hpp"
#include "gpu/context.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;
using namespace skinlab::viewer;
namespace fs = std::filesystem;

namespace {

void make_current() {
  static std::unique_ptr<gpu::GlContext> c = gpu::create_headless_context(64, 64);
  c->make_current();
}

void touch(const fs::path& p, const std::string& text = "x\n") { std::ofstream(p) << text; }

std::vector<ModelRequest> cylinder_only() {
  ModelRequest r;
  r.model = "cylinder";
  return {r};
}

const std::string kOwnCat = std::string(SKINLAB_SOURCE_DIR) + "/assets/cat";

// Opens `paths` as the window does, once a frame, until every open has ended:
// waits on each background load's own "finished" flag, never on time.
void open_all(ViewerApp& app, OpenQueue& queue, const std::vector<std::string>& paths, RecentFiles* recent,
              float aspect) {
  queue.add(app, paths);
  for (queue.poll(app, recent, aspect); !queue.idle(); queue.poll(app, recent, aspect)) {
    while (app.loading() && !app.loading()->finished()) std::this_thread::yield();
    app.poll_loading(aspect);
  }
}

}  // namespace

TEST_CASE("recent files: newest first, once each, at most 10, missing ones dropped, kept on disk", "[app][files]") {
  test::ScratchDir dir("recent");
  const std::string store = (dir.path() / "config" / "skinlab" / "recent").string();
  std::vector<std::string> files;
  for (int i = 0; i < 12; ++i) {
    std::string name = std::to_string(i);
    name += ".glb";  // (not "m" + ...: gcc 12 warns falsely about that concatenation)
    files.push_back((dir.path() / name).string());
    touch(files.back());
  }
  {
    RecentFiles recent(store);  // no file yet: empty, and the folders are made on the first save
    CHECK(recent.entries().empty());
    for (const std::string& f : files) recent.add(f);
    recent.add(files[5]);  // again: moves to the front, not listed twice
    CHECK(recent.save_error().empty());
    REQUIRE(recent.entries().size() == kMaxRecentFiles);
    CHECK(recent.entries()[0] == files[5]);
    CHECK(recent.entries()[1] == files[11]);
    CHECK(recent.entries()[9] == files[2]);  // after 5: 11 down to 2 without 5 (11..6, 4, 3, 2)
  }
  fs::remove(files[11]);
  RecentFiles again(store);  // read back; the file that went away is dropped
  REQUIRE(again.entries().size() == kMaxRecentFiles - 1);
  CHECK(again.entries()[0] == files[5]);
  CHECK(again.entries()[1] == files[10]);
  again.remove(files[10]);
  CHECK(RecentFiles(store).entries().size() == kMaxRecentFiles - 2);
}

TEST_CASE("recent files live in $XDG_CONFIG_HOME/skinlab, else ~/.config/skinlab", "[app][files]") {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string saved_xdg = xdg ? xdg : "";
  ::setenv("XDG_CONFIG_HOME", "/somewhere/config", 1);
  CHECK(recent_files_path() == "/somewhere/config/skinlab/recent");
  ::unsetenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  if (home) CHECK(recent_files_path() == std::string(home) + "/.config/skinlab/recent");
  if (!saved_xdg.empty()) ::setenv("XDG_CONFIG_HOME", saved_xdg.c_str(), 1);
}

TEST_CASE("a drop opens each path as a model: named by its file, the last that loads current", "[app][files]") {
  make_current();
  test::ScratchDir dir("drop");
  const std::string broken = (dir.path() / "garbage.fbx").string();
  touch(broken, "not an FBX\n");
  RecentFiles recent((dir.path() / "recent").string());
  ViewerApp app(make_slots(cylinder_only(), {}), ViewSettings{});
  app.select(0, 1.0f);
  OpenQueue queue;
  CHECK(queue.add(app, {kOwnCat, broken}) == 2);
  REQUIRE(app.slot_count() == 3);  // listed at once, before anything is read
  CHECK_FALSE(app.slot(1).tried);
  CHECK(app.current() == 0);
  open_all(app, queue, {}, &recent, 1.5f);
  CHECK(queue.opened == 1);
  CHECK(queue.failed == 1);
  CHECK(queue.cancelled == 0);
  REQUIRE(app.slot_count() == 3);
  CHECK(app.current() == 1);  // the cat: the last path that loaded
  REQUIRE(app.model());
  CHECK(app.model()->joint_count() == 37);
  CHECK(app.slot(1).label == "cat");            // assets/cat: the folder's name
  CHECK(app.slot(1).request.model == kOwnCat);  // the full path, for the tooltip
  CHECK(app.slot(2).label == "garbage.fbx");
  CHECK_FALSE(app.slot(2).model);
  // The loader's message names the file: shown once, not after the label again.
  CHECK(error_names_model(app.slot(2)));
  CHECK(slot_error_line(app.slot(2)).find(broken + ": " + broken) == std::string::npos);
  CHECK(slot_error_line(app.slot(2)).rfind(broken, 0) == 0);
  // Only what loaded is remembered.
  REQUIRE(recent.entries().size() == 1);
  CHECK(recent.entries()[0] == fs::path(kOwnCat).lexically_normal().string());
  // The same folder dropped again: selected, not listed twice.
  app.select(0, 1.0f);
  CHECK(queue.add(app, {kOwnCat + "/"}) == 0);
  open_all(app, queue, {}, &recent, 1.5f);
  CHECK(queue.opened == 2);
  CHECK(app.slot_count() == 3);
  CHECK(app.current() == 1);
}

// The cylinder as a binary glTF: an import, which the viewer reads on a worker thread.
static std::string cylinder_glb(const test::ScratchDir& dir, const char* name) {
  const std::string glb = (dir.path() / name).string();
  write_gltf(glb, make_cylinder(CylinderParams{}), {0});
  return glb;
}

TEST_CASE("opens queued: one background load at a time, each opened when read, the last current", "[app][files]") {
  make_current();
  test::ScratchDir dir("open-queue");
  const std::string a = cylinder_glb(dir, "a.glb"), b = cylinder_glb(dir, "b.glb");
  RecentFiles recent((dir.path() / "recent").string());
  ViewerApp app(make_slots(cylinder_only(), {}), ViewSettings{});
  app.select(0, 1.0f);
  OpenQueue queue;
  CHECK(queue.add(app, {a, b}) == 2);
  queue.poll(app, &recent, 1.0f);
  REQUIRE(app.loading());
  CHECK(app.loading()->slot() == &app.slot(1));  // a first; b waits, unread
  CHECK_FALSE(app.slot(2).tried);
  CHECK(app.current() == 0);  // the cylinder draws meanwhile
  CHECK(queue.opened == 0);   // nothing is opened before it is read
  open_all(app, queue, {}, &recent, 1.0f);
  CHECK(queue.opened == 2);
  CHECK(app.current() == 2);
  REQUIRE(app.model());
  REQUIRE(recent.entries().size() == 2);
  CHECK(recent.entries()[0] == b);
  CHECK(recent.entries()[1] == a);
}

TEST_CASE("opening a slow import keeps the current model, a cancel opens nothing and the queue goes on",
          "[app][files]") {
  make_current();
  test::ScratchDir dir("open-slow");
  const std::string slow = cylinder_glb(dir, "slow.glb");
  RecentFiles recent((dir.path() / "recent").string());
  ViewerApp app(make_slots(cylinder_only(), {}), ViewSettings{});
  app.select(0, 1.0f);
  const Model* cylinder = app.model();
  OpenQueue queue;
  ::setenv("SKINLAB_TEST_IMPORTER", "spin", 1);      // the importer never answers ...
  ::setenv("SKINLAB_IMPORT_CPU_SECONDS", "600", 1);  // ... for ten minutes
  CHECK(queue.add(app, {slow, kOwnCat}) == 2);
  for (int frame = 0; frame < 3; ++frame) {  // frames go by: the load is still under way
    app.poll_loading(1.0f);
    queue.poll(app, &recent, 1.0f);
    REQUIRE(app.loading());
    CHECK_FALSE(app.loading()->finished());
  }
  CHECK(app.model() == cylinder);
  CHECK(queue.opened == 0);
  app.cancel_loading();  // the panel's Cancel
  ::unsetenv("SKINLAB_TEST_IMPORTER");
  ::unsetenv("SKINLAB_IMPORT_CPU_SECONDS");
  open_all(app, queue, {}, &recent, 1.0f);  // the cat, next in the queue
  CHECK(queue.cancelled == 1);
  CHECK(queue.opened == 1);
  CHECK(app.current() == 2);
  CHECK_FALSE(app.slot(1).tried);  // listed, unread: choosing it starts over
  REQUIRE(recent.entries().size() == 1);
  CHECK(recent.entries()[0] == fs::path(kOwnCat).lexically_normal().string());
}

TEST_CASE("removing a model, current or failed, keeps a model current", "[app][files]") {
  make_current();
  test::ScratchDir dir("close");
  const std::string missing = (dir.path() / "missing.glb").string();
  ViewerApp app(make_slots(cylinder_only(), {}), ViewSettings{});
  OpenQueue queue;
  open_all(app, queue, {kOwnCat, missing}, nullptr, 1.0f);
  REQUIRE(app.slot_count() == 3);
  REQUIRE(app.current() == 1);
  close_model(app, 2, 1.0f);  // the failed one
  CHECK(app.slot_count() == 2);
  CHECK(app.current() == 1);
  close_model(app, 1, 1.0f);  // the current one: the cylinder takes over
  CHECK(app.slot_count() == 1);
  CHECK(app.current() == 0);
  CHECK(app.model());
}

TEST_CASE("remove offers undo for a while: the model back in its place, current again, not read again",
          "[app][files]") {
  make_current();
  ViewerApp app(make_slots(cylinder_only(), {}), ViewSettings{});
  OpenQueue queue;
  open_all(app, queue, {kOwnCat}, nullptr, 1.0f);  // [cylinder, cat], the cat current
  REQUIRE(app.slot_count() == 2);
  REQUIRE(app.current() == 1);
  const Model* cat = app.model();
  app.selection() = Selection{Selection::Kind::joint, 3, 1};  // joint 3 of the cat (slot 1)
  RemovedModel removed = remove_model(app, 1, 1.0f, 100.0);   // at 100 s
  CHECK(app.slot_count() == 1);
  CHECK(app.current() == 0);  // the cylinder took over
  CHECK(app.selection().kind == Selection::Kind::none);
  REQUIRE(removed.slot);
  CHECK(removed.slot->label == "cat");
  CHECK(removed.undoable(100.0 + kUndoRemoveSeconds - 0.01));
  CHECK_FALSE(removed.undoable(100.0 + kUndoRemoveSeconds));
  undo_remove(app, removed, 1.0f);
  CHECK_FALSE(removed.slot);
  REQUIRE(app.slot_count() == 2);
  CHECK(app.current() == 1);
  CHECK(app.slot(1).label == "cat");
  CHECK(app.model() == cat);  // the same model, at the same address: nothing read again
  CHECK(app.model()->joint_count() == 37);
  // A slot not current goes back before the current one, which moves up and stays current.
  RemovedModel first = remove_model(app, 0, 1.0f, 0.0);
  CHECK(app.current() == 0);
  CHECK(app.model() == cat);
  undo_remove(app, first, 1.0f);
  CHECK(app.slot(0).is_cylinder());
  CHECK(app.current() == 1);
  CHECK(app.model() == cat);
  // No such slot: nothing to undo.
  CHECK_FALSE(remove_model(app, 5, 1.0f, 0.0).slot);
}

TEST_CASE("opening a model during the lesson leaves it, at the step it was at", "[app][files]") {
  make_current();
  ViewerApp app(make_slots(cylinder_only(), {}), ViewSettings{});
  app.select(0, 1.0f);
  apply_lesson_step(app, 2, 1.0f);
  REQUIRE(app.lesson_step() == 2);
  OpenQueue queue;
  open_all(app, queue, {kOwnCat}, nullptr, 1.0f);
  REQUIRE(queue.opened == 1);
  CHECK(app.lesson_step() == -1);    // no step's words beside the new model
  CHECK(app.lesson_left_at() == 2);  // PageDown resumes there
}

TEST_CASE("model names: the file's name, the special names as they are", "[app][files]") {
  CHECK(model_display_name("/usr/share/assimp/models/X/BCN_Epileptic.X") == "BCN_Epileptic.X");
  CHECK(model_display_name("../shared/tp-cat/") == "tp-cat");
  CHECK(model_display_name("../shared/tp-cat") == "tp-cat");
  CHECK(model_display_name("cat") == "cat");
  CHECK(model_display_name("cylinder") == "cylinder");
  ModelSlot s;
  s.label = "x.glb";
  s.request.model = "dir/x.glb";
  s.error = "the model has no vertices";
  CHECK(slot_error_line(s) == "x.glb: the model has no vertices");
}

TEST_CASE("the file browser lists folders (course folders marked), then the files Skinlab opens", "[app][files]") {
  test::ScratchDir dir("browse");
  const fs::path d = dir.path();
  fs::create_directories(d / "plain");
  fs::create_directories(d / "course");
  touch(d / "course" / "cat.obj");
  touch(d / "course" / "cat.skeleton");
  fs::create_directories(d / ".hidden");
  for (const char* f : {"b.GLB", "a.fbx", "mesh.obj", "notes.txt", "shape.stl", ".secret.glb"}) touch(d / f);
  std::string error;
  const std::vector<DirectoryEntry> list = list_directory(d.string(), error);
  CHECK(error.empty());
  REQUIRE(list.size() == 5);
  CHECK(list[0].name == "course");
  CHECK(list[0].kind == DirectoryEntry::Kind::course_folder);
  CHECK(list[1].name == "plain");
  CHECK(list[1].kind == DirectoryEntry::Kind::folder);
  CHECK(list[2].name == "a.fbx");
  CHECK(list[3].name == "b.GLB");
  CHECK(list[4].name == "mesh.obj");
  CHECK(list[4].kind == DirectoryEntry::Kind::model_file);
  CHECK(list_directory((d / "nope").string(), error).empty());
  CHECK(error.find("nope") != std::string::npos);
}

TEST_CASE("a path typed in the Open window: from / as it is, from ~ at home, else in the window's folder",
          "[app][files]") {
  const std::string folder = "/data/FBX", home = "/home/ann";
  // The failure this answers: an absolute path typed over the folder is not appended to it.
  CHECK(resolve_typed_path("/usr/share/assimp/models/x.fbx", folder, home) == "/usr/share/assimp/models/x.fbx");
  CHECK(resolve_typed_path("  /usr/share\t", folder, home) == "/usr/share");  // blanks around it dropped
  CHECK(resolve_typed_path("~", folder, home) == "/home/ann");
  CHECK(resolve_typed_path("~/", folder, home) == "/home/ann");
  CHECK(resolve_typed_path("~/models/cat", folder, home) == "/home/ann/models/cat");
  CHECK(resolve_typed_path("~//models", folder, home) == "/home/ann/models");  // not the root's /models
  CHECK(resolve_typed_path("~ann/x", folder, home) == "/data/FBX/~ann/x");     // only ~ alone means home
  CHECK(resolve_typed_path("~/x", folder, "") == "/data/FBX/~/x");             // no $HOME: a name like any other
  CHECK(resolve_typed_path("walk.fbx", folder, home) == "/data/FBX/walk.fbx");
  CHECK(resolve_typed_path("../obj/cube.obj", "/data/FBX/", home) == "/data/FBX/../obj/cube.obj");
  CHECK(resolve_typed_path("/data/FBX", folder, home) == "/data/FBX");  // the folder as shown, unchanged
  CHECK(resolve_typed_path(" \t ", folder, home).empty());
}

TEST_CASE("a --clip the model lacks is answered with the clips it has, as skinlab-cli says", "[app][args]") {
  make_current();
  ViewerApp app(make_slots(cylinder_only(), {}), ViewSettings{});
  std::string message;
  try {
    apply_start(app, parse_viewer_args({"--clip", "sitt"}), 1.0f);
  } catch (const UsageError& e) {
    message = e.what();
  }
  CHECK(message == "--clip: cylinder has no clip 'sitt' (it has bend, twist)");
}

TEST_CASE("the viewer reads --show by skinlab-cli render's rule, the texture kept unless untextured", "[args]") {
  for (const char* list : {"mesh,ground", "mesh", "skeleton,weights", "mesh,untextured", "mesh,texture,bind"}) {
    gpu::DisplayOptions cli;
    read_show_list(list, kCommonShowItems, cli);  // what cmd_render.cpp calls
    const gpu::DisplayOptions viewer = parse_viewer_args({"--show", list}).view.display;
    INFO(list);
    CHECK(viewer.mesh == cli.mesh);
    CHECK(viewer.skeleton == cli.skeleton);
    CHECK(viewer.ground == cli.ground);
    CHECK(viewer.texture == cli.texture);
    CHECK(viewer.bind_ghost == cli.bind_ghost);
    CHECK(viewer.colouring == cli.colouring);
  }
  CHECK(parse_viewer_args({"--show", "mesh,ground"}).view.display.texture);
  CHECK_FALSE(parse_viewer_args({"--show", "mesh,untextured"}).view.display.texture);
  CHECK(parse_viewer_args({"--show", "mesh,panel"}).view.show_panel);
  CHECK_THROWS_AS(parse_viewer_args({"--show", "mesh,bones"}), UsageError);
}
