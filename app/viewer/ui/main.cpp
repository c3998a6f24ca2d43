// skinlab: the interactive viewer. Dear ImGui example style: backends set up at
// the edge, then one short loop: events, ImGui's frame (input, windows), update,
// render, screenshots, swap. What the loop measures and prints for scripts is the
// probe's (frame_probe.hpp).
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <malloc.h>

#define GLFW_INCLUDE_NONE  // GL comes from glad (gpu/gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/viewer/ui/allocation_counter.hpp"
#include "app/viewer/ui/drop_target.hpp"
#include "app/viewer/ui/help_overlay.hpp"
#include "app/viewer/viewer_manual.hpp"
#include "app/viewer/ui/input.hpp"
#include "app/viewer/ui/model_slots_panel.hpp"
#include "app/viewer/ui/panel.hpp"
#include "app/viewer/ui/ui_font.hpp"
#include "app/viewer/frame_probe.hpp"
#include "app/viewer/pictures_folder.hpp"
#include "app/viewer/screenshot.hpp"
#include "app/viewer/script_output.hpp"
#include "app/viewer/start.hpp"
#include "app/viewer/start_trace.hpp"
#include "app/viewer/startup_models.hpp"
#include "app/viewer/viewer_app.hpp"
#include "app/viewer/viewer_args.hpp"
#include "gpu/glfw_context.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

// Dear ImGui with its GLFW and OpenGL 3 backends, for the lifetime of the window.
struct ImGuiBackends {
  explicit ImGuiBackends(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    use_ui_font();                                // DejaVu Sans, else ImGui's built-in font
    ImGui_ImplGlfw_InitForOpenGL(window, false);  // its input through the viewer's queue (input.hpp)
    ImGui_ImplOpenGL3_Init("#version 330");
  }
  ~ImGuiBackends() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiBackends(const ImGuiBackends&) = delete;
  ImGuiBackends& operator=(const ImGuiBackends&) = delete;
};

float aspect_of(glm::ivec2 size) { return size.x > 0 && size.y > 0 ? float(size.x) / float(size.y) : 1.0f; }

// The viewer's window, or null after saying on stderr why there is none.
std::unique_ptr<gpu::GlfwContext> open_window(const ViewerArgs& args) {
  try {
    return gpu::create_window_context("Skinlab", args.width, args.height, /*vsync=*/args.frames < 0);
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "skinlab: cannot open a window: %s\n"
                 "skinlab: without a display, render headless with `skinlab-cli render MODEL --out FILE.png`\n",
                 e.what());
    return nullptr;
  }
}

// The window's size in window units (GLFW's screen coordinates, ImGui's).
glm::vec2 window_units_of(GLFWwindow* window) {
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);
  return {static_cast<float>(width), static_cast<float>(height)};
}

// The animation's step each frame: --fps N's fixed 1 / N (none on the first
// frame, so frame i shows time i / N whatever the machine's speed), else the wall
// time since the frame before.
class AnimationStep {
 public:
  explicit AnimationStep(double fps) : fps_(fps), last_(glfwGetTime()) {}
  double next(int frame) {
    const double now = glfwGetTime();
    const double dt = fps_ > 0.0 ? (frame == 0 ? 0.0 : 1.0 / fps_) : now - last_;
    last_ = now;
    return dt;
  }

 private:
  double fps_, last_;
};

// Paths dropped on the window since the last frame, then the opens under way
// (File → Open, recent files, drops: one after the other, in the background).
void open_arrivals(ViewerApp& app, std::vector<std::string>& dropped, float aspect) {
  if (take_dropped_paths(dropped)) open_models(app, dropped, aspect);
  poll_open_models(app, aspect);
}

void new_imgui_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  feed_imgui_input();  // this frame's share of the queued events
  ImGui::NewFrame();
}

// This frame's mouse and keys (input.hpp); Ctrl+Q closes the window. What the
// keys asked of the loop.
KeyRequests apply_input(ViewerApp& app, GLFWwindow* window, float aspect) {
  apply_mouse(app);
  const KeyRequests keys = apply_keys(app, aspect);
  if (keys.quit) glfwSetWindowShouldClose(window, GLFW_TRUE);
  return keys;
}

// The panel and the windows it opens (H hides them all), docked in the window as
// it is now (layout.hpp), and the help overlay.
void draw_windows(ViewerApp& app, const FrameProbe& probe, const StatusLine& status, GLFWwindow* window, float aspect) {
  app.place_in_window(window_units_of(window));
  if (app.settings().show_panel) draw_panel(app, probe, status, aspect);
  draw_help_overlay(!app.settings().show_panel);
}

// S: the frame is read now and written off the render thread, its path printed
// (script_output.hpp) and shown in the panel for a few seconds once written.
// --screenshot FILE: the last frame, written before the viewer exits.
class Screenshots {
 public:
  explicit Screenshots(const ViewerArgs& args) : at_exit_(args.screenshot) {}
  // After the frame is drawn, before the swap shows it. False, after saying why on
  // stderr, when --screenshot has no frame to save (the window is minimized).
  bool take(bool key_pressed, glm::ivec2 size, bool last, StatusLine& status) {
    const bool drawable = size.x > 0 && size.y > 0;
    if (drawable && key_pressed) writer_.start(next_screenshot_path(screenshot_folder()), size);
    report_finished(status);
    if (!last || at_exit_.empty()) return true;
    if (!drawable) {
      std::fprintf(stderr, "skinlab: --screenshot %s: the window is minimized, there is no frame to save\n",
                   at_exit_.c_str());
      return false;
    }
    save_screenshot(at_exit_, size, scratch_);
    return true;
  }

 private:
  void report_finished(StatusLine& status) {
    const auto done = writer_.finished();
    if (!done) return;
    if (done->first) {
      report_saved(done->second);
      status.text = "saved " + done->second;
    } else {
      std::fprintf(stderr, "skinlab: %s\n", done->second.c_str());
      status.text = done->second;
    }
    status.until = ImGui::GetTime() + 4.0;
  }

  std::string at_exit_;
  ScreenshotWriter writer_;  // S
  gpu::Image scratch_;       // --screenshot's read-back
};

// The frame loop, Dear ImGui's example's: poll the events, start ImGui's frame
// (input, windows), update the pose, render the scene and the windows, swap; the
// probe's laps between the steps give each its part of the frame breakdown.
int run_frames(ViewerApp& app, gpu::GlfwContext& window, const ViewerArgs& args) {
  std::vector<std::string> dropped;          // files and folders dropped on the window, opened as models
  FrameProbe probe(args, allocation_count);  // the breakdown, allocations, --print-frames, --frames
  AnimationStep step(args.fps);
  Screenshots screenshots(args);
  StatusLine status;
  // --lab with --frames N: the N frames count from the lab's first answer drawn
  // and its first grade (or its first build's failure), so a scripted run shows
  // the student's code and the panel's questions.
  int frames_before_lab = 0;
  for (int frame = 0; !glfwWindowShouldClose(window.window()); ++frame) {
    probe.begin_frame(frame);
    glfwPollEvents();
    probe.lap(FramePart::interface);
    const glm::ivec2 size = window.framebuffer_size();  // 0 x 0 when minimized
    const float aspect = aspect_of(size);
    open_arrivals(app, dropped, aspect);
    const double dt = step.next(frame);
    app.poll_loading(aspect);  // a model read in the background, uploaded once ready
    app.poll_lab(aspect);      // --lab: builds finished, the worker's answers
    probe.lap(FramePart::other);

    new_imgui_frame();
    const KeyRequests keys = apply_input(app, window.window(), aspect);
    draw_windows(app, probe, status, window.window(), aspect);
    probe.lap(FramePart::interface);
    app.update(dt);
    probe.lap(FramePart::pose);
    ImGui::Render();
    probe.lap(FramePart::interface, "panel");

    const bool drawable = size.x > 0 && size.y > 0;
    if (drawable) {
      app.render(size);
      probe.lap_scene(app.skinning_seconds_last_render(), "scene drawn");
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      probe.lap(FramePart::interface, "panel drawn");
    }
    probe.frame_work_done();
    if (const LabSession* lab = app.lab(); lab && (!app.lab_drawable() || lab->grading() || lab->shader_pending()) &&
                                           lab->build_error().empty() && lab->worker_error().empty() &&
                                           app.lab_refusal().empty()) {
      frames_before_lab = frame + 1;
      probe.count_frames_from(frames_before_lab);
    }
    const bool last = glfwWindowShouldClose(window.window()) || probe.ends_run(frame - frames_before_lab);
    if (!screenshots.take(keys.screenshot, size, last, status)) return 2;
    probe.lap(FramePart::other);
    window.swap_buffers();
    probe.lap(FramePart::drawing);
    probe.end_frame(app.camera());

    if (!drawable) glfwWaitEventsTimeout(0.1);  // minimized: nothing to draw, do not spin
    if (last) break;
    probe.hold_min_frame();
  }
  probe.finish();
  return 0;
}

int run(const ViewerArgs& args) {
  const ViewerApp::BackgroundLoading loading = startup_background_loading(args);
  // GLFW's own start before the worker: it opens the input method, which reads the
  // locale's Compose table by getc, several times slower once a second thread
  // runs. create_window_context's glfwInit is then a no-op, or says why it failed.
  glfwInit();
  StartupModels startup_models(args, loading);  // read while the window opens
  const std::unique_ptr<gpu::GlfwContext> window = open_window(args);
  if (!window) return 2;
  trace_start("window");
  const ImGuiBackends imgui(window->window());
  trace_start("imgui");
  install_input_callbacks(window->window());  // ImGui's backend installed none
  StartupModels::Ready models = startup_models.take();
  trace_start("models read");
  ViewerApp app(std::move(models.slots), args.view, args.weights_cache);
  if (models.textures) app.use_decoded_textures(std::move(*models.textures));
  app.place_in_window(window_units_of(window->window()));
  app.set_background_loading(loading);
  if (!args.lab.empty()) app.start_lab(args.lab, lab_host::default_lab_build_settings());
  apply_start(app, args, aspect_of(window->framebuffer_size()));  // throws UsageError, after start_lab
  trace_start("first view");
  install_drop_target(window->window());
  return run_frames(app, *window, args);
}

}  // namespace

int main(int argc, char** argv) {
  trace_start("main");
  // One malloc arena for every thread: the start-up's worker (startup_models.hpp)
  // would otherwise allocate the model from fresh pages of an arena of its own,
  // whose freed memory the main thread never reuses (2,000 more page faults and
  // 8 MB more peak memory for the project's cat). The viewer's threads allocate
  // nothing per frame, so they do not contend for it.
  mallopt(M_ARENA_MAX, 1);
  ViewerArgs args;
  try {
    args = parse_viewer_args(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "skinlab: %s\n", e.what());
    return 2;
  }
  if (args.help || args.man) {
    std::fputs((args.man ? viewer_manual() : help_text(viewer_help())).c_str(), stdout);
    return 0;
  }
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinlab: %s\n", e.what());
    return 2;
  }
}
