#include "app/viewer/ui/input.hpp"

#include <optional>
#include <span>

#define GLFW_INCLUDE_NONE  // GL comes from glad (gpu/gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_internal.h>  // ClosePopupToLevel (Esc closes a popup from outside it), WantTextInputNextFrame

#include "app/viewer/input_trickle.hpp"
#include "app/viewer/ui/help_overlay.hpp"
#include "app/viewer/ui/model_slots_panel.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/picking.hpp"
#include "app/viewer/pointer_gesture.hpp"
#include "app/viewer/script_output.hpp"
#include "app/viewer/shortcuts.hpp"

namespace skinlab::viewer {

namespace {

// The one window's input between frames (GLFW calls back on the main thread, in
// glfwPollEvents): every event queued in order, this frame's share taken once a
// frame for ImGui and the viewer alike.
struct InputState {
  InputTrickle trickle;
  std::span<const InputEvent> frame;     // this frame's, from feed_imgui_input
  std::optional<glm::vec2> last_cursor;  // the last move queued: where a button event happens
  PointerGesture gesture;
  bool text_field_active = false;  // as last printed
};

InputState& state() {
  static InputState s;
  return s;
}

void on_key(GLFWwindow*, int key, int /*scancode*/, int action, int mods) {
  state().trickle.push({.kind = InputEvent::Kind::key, .code = key, .action = action, .mods = mods});
}

void on_char(GLFWwindow*, unsigned int codepoint) {
  state().trickle.push({.kind = InputEvent::Kind::character, .code = static_cast<int>(codepoint)});
}

// Where the cursor is as the events come: the last move queued (glfwGetCursorPos
// would give where it is now, past moves still queued), or before any, GLFW's.
glm::vec2 cursor_of(GLFWwindow* window) {
  if (state().last_cursor) return *state().last_cursor;
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  return {static_cast<float>(x), static_cast<float>(y)};
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
  state().trickle.push({.kind = InputEvent::Kind::button,
                        .code = button,
                        .action = action,
                        .mods = mods,
                        .position = cursor_of(window)});
}

void on_cursor(GLFWwindow*, double x, double y) {
  const glm::vec2 at(static_cast<float>(x), static_cast<float>(y));
  state().last_cursor = at;
  state().trickle.push({.kind = InputEvent::Kind::cursor, .position = at});
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
  state().trickle.push({.kind = InputEvent::Kind::wheel,
                        .position = cursor_of(window),
                        .wheel = {static_cast<float>(dx), static_cast<float>(dy)}});
}

// Focus and the cursor entering or leaving: ImGui's backend's own handling.
void on_focus(GLFWwindow* window, int focused) { ImGui_ImplGlfw_WindowFocusCallback(window, focused); }
void on_enter(GLFWwindow* window, int entered) { ImGui_ImplGlfw_CursorEnterCallback(window, entered); }

// One event of this frame into ImGui's input state, as its GLFW backend would.
void give_imgui(ImGuiIO& io, const InputEvent& e) {
  using K = InputEvent::Kind;
  switch (e.kind) {
    case K::key:
      // ImGui makes its own repeats from how long a key is down.
      if (e.code >= 0 && e.code < IM_ARRAYSIZE(io.KeysDown) && e.action != GLFW_REPEAT)
        io.KeysDown[e.code] = e.action == GLFW_PRESS;
      break;
    case K::character: io.AddInputCharacter(static_cast<unsigned int>(e.code)); break;
    case K::wheel:
      io.MouseWheelH += e.wheel.x;
      io.MouseWheel += e.wheel.y;
      break;
    case K::button:  // the states below
    case K::cursor: break;
  }
}

// "skinlab: text field active" / "inactive" whenever ImGui starts or stops taking text.
void report_text_field_changes(const ImGuiIO& io) {
  InputState& s = state();
  if (io.WantTextInput == s.text_field_active) return;
  s.text_field_active = io.WantTextInput;
  report_text_field(s.text_field_active);
}

PointerEvent pointer_event(const InputEvent& e) {
  using K = PointerEvent::Kind;
  if (e.kind == InputEvent::Kind::wheel) return {.kind = K::wheel, .position = e.position, .wheel = e.wheel.y};
  if (e.kind == InputEvent::Kind::cursor) return {.kind = K::move, .position = e.position};
  return {.kind = e.action == GLFW_PRESS ? K::press : K::release, .button = e.code, .position = e.position};
}

// The wheel over the view under the cursor (in split view, its half).
void wheel_zoom(ViewerApp& app, glm::vec2 cursor, float notches, glm::vec2 window) {
  int count = 0;
  const auto views = app.views(glm::ivec2(window), count);
  for (int i = 0; i < count; ++i) {
    const gpu::FrameSettings& v = views[static_cast<std::size_t>(i)];
    const glm::vec2 origin(v.origin), size(v.size);
    if (size.x <= 0.0f || size.y <= 0.0f) continue;
    if (i + 1 < count && cursor.x >= origin.x + size.x) continue;
    const glm::vec2 ndc(2.0f * (cursor.x - origin.x) / size.x - 1.0f, 1.0f - 2.0f * cursor.y / size.y);
    zoom_toward(app.camera(), notches, ndc, size.x / size.y);
    return;
  }
}

void apply_pointer_action(ViewerApp& app, const PointerAction& a, glm::vec2 window) {
  using K = PointerAction::Kind;
  if (a.kind == K::click && a.button == GLFW_MOUSE_BUTTON_LEFT) {
    pick(app, a.position, window);
    print_selection(app);
  } else if (a.kind == K::drag && a.button == GLFW_MOUSE_BUTTON_LEFT) {
    orbit_drag(app.camera(), a.delta.x, a.delta.y);
  } else if (a.kind == K::drag) {
    pan_drag(app.camera(), a.delta.x, a.delta.y, window.y);
  } else if (a.kind == K::wheel) {
    wheel_zoom(app, a.position, a.wheel, window);
  }
}

// Esc: the innermost thing open closes (a text field's edit is ImGui's: the keys
// are the field's then); with nothing open, it leaves the lesson, which PageDown
// resumes at the step left. It never quits.
void escape(ViewerApp& app) {
  if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
    ImGui::ClosePopupToLevel(0, true);
    report_closed_popup();
  } else if (help_overlay_open()) {
    close_help_overlay();  // it prints that it closed, as the Open window does
  } else if (open_window_shown()) {
    close_open_window();
  } else if (app.selection().kind != Selection::Kind::none) {  // the inspector shows it
    app.selection() = Selection{};
    print_selection(app);
  } else {
    leave_lesson(app);
  }
}

void look_from(ViewerApp& app, gpu::ViewPreset preset, float aspect) {
  app.look_from(gpu::view_direction(preset), aspect);
}

void run_action(ViewerApp& app, Action a, float aspect, KeyRequests& r) {
  Player* player = app.player();
  switch (a) {
    case Action::play_pause:
      if (player) toggle_play(*player);
      break;
    case Action::step_back:
      if (player) step_key(*player, -1);
      break;
    case Action::step_forward:
      if (player) step_key(*player, +1);
      break;
    case Action::blink: app.blink(); break;
    case Action::frame_model: app.frame_model(aspect); break;
    case Action::reset_camera: app.reset_camera(); break;
    case Action::view_front: look_from(app, gpu::ViewPreset::front, aspect); break;
    case Action::view_side: look_from(app, gpu::ViewPreset::side, aspect); break;
    case Action::view_top: look_from(app, gpu::ViewPreset::top, aspect); break;
    case Action::view_three_quarter: look_from(app, gpu::ViewPreset::three_quarter, aspect); break;
    case Action::screenshot: r.screenshot = true; break;
    case Action::toggle_panel:
      app.settings().show_panel = !app.settings().show_panel;
      enable_panel_hint();
      break;
    case Action::lesson_next: move_lesson(app, +1, aspect); break;
    case Action::lesson_previous: move_lesson(app, -1, aspect); break;
    case Action::help: toggle_help_overlay(); break;
    case Action::escape: escape(app); break;
    case Action::quit: r.quit = true; break;
    case Action::none: break;
  }
}

}  // namespace

void install_input_callbacks(GLFWwindow* window) {
  glfwSetKeyCallback(window, on_key);
  glfwSetCharCallback(window, on_char);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetWindowFocusCallback(window, on_focus);
  glfwSetCursorEnterCallback(window, on_enter);
}

void feed_imgui_input() {
  ImGuiIO& io = ImGui::GetIO();
  InputState& s = state();
  // A text field had the keyboard last frame (what 1.87's queue asks too).
  const bool text_field = ImGui::GetCurrentContext()->WantTextInputNextFrame == 1;
  s.frame = s.trickle.next_frame(text_field);
  for (const InputEvent& e : s.frame) give_imgui(io, e);
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
  // The backend's NewFrame polled the buttons and the cursor as they are now; ImGui
  // gets them as of the events handed out instead.
  for (int b = 0; b < IM_ARRAYSIZE(io.MouseDown); ++b) io.MouseDown[b] = s.trickle.button_down(b);
  if (const auto at = s.trickle.cursor(); at && ImGui::IsMousePosValid(&io.MousePos))
    io.MousePos = ImVec2(at->x, at->y);
}

void apply_mouse(ViewerApp& app) {
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 window(io.DisplaySize.x, io.DisplaySize.y);
  for (const InputEvent& e : state().frame)
    if (e.kind != InputEvent::Kind::key && e.kind != InputEvent::Kind::character)
      apply_pointer_action(app, state().gesture.feed(pointer_event(e), io.WantCaptureMouse), window);
}

KeyRequests apply_keys(ViewerApp& app, float aspect) {
  KeyRequests r;
  const ImGuiIO& io = ImGui::GetIO();
  report_text_field_changes(io);
  const bool ui_has_keyboard = io.WantCaptureKeyboard || io.WantTextInput;
  for (const InputEvent& e : state().frame) {
    if (e.kind != InputEvent::Kind::key) continue;
    const Action a = action_for({.key = e.code, .action = e.action, .mods = e.mods});
    // Ctrl+Q quits even from a text field; everything else is the field's there.
    if (a == Action::quit || (!ui_has_keyboard && a != Action::none)) run_action(app, a, aspect, r);
  }
  return r;
}

}  // namespace skinlab::viewer
