#include "app/viewer/ui/input.hpp"

#define GLFW_INCLUDE_NONE  // GL comes from glad (gpu/gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // ClosePopupToLevel: Esc closes a popup from outside it

#include "app/viewer/event_queue.hpp"
#include "app/viewer/ui/help_overlay.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/picking.hpp"
#include "app/viewer/pointer_gesture.hpp"
#include "app/viewer/script_output.hpp"
#include "app/viewer/shortcuts.hpp"

namespace skinlab::viewer {

namespace {

// The one window's input between frames (GLFW calls back on the main thread, in
// glfwPollEvents).
struct InputState {
  EventQueue<KeyEvent> keys;
  EventQueue<PointerEvent> pointer;
  PointerGesture gesture;
  GLFWkeyfun previous_key = nullptr;
  GLFWmousebuttonfun previous_button = nullptr;
  GLFWcursorposfun previous_cursor = nullptr;
  GLFWscrollfun previous_scroll = nullptr;
};

InputState& state() {
  static InputState s;
  return s;
}

glm::vec2 cursor_of(GLFWwindow* window) {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  return {static_cast<float>(x), static_cast<float>(y)};
}

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
  if (state().previous_key) state().previous_key(window, key, scancode, action, mods);
  state().keys.push({.key = key, .action = action, .mods = mods});
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
  if (state().previous_button) state().previous_button(window, button, action, mods);
  using K = PointerEvent::Kind;
  state().pointer.push({.kind = action == GLFW_PRESS ? K::press : K::release, .button = button,
                        .position = cursor_of(window)});
}

void on_cursor(GLFWwindow* window, double x, double y) {
  if (state().previous_cursor) state().previous_cursor(window, x, y);
  state().pointer.push({.kind = PointerEvent::Kind::move,
                        .position = {static_cast<float>(x), static_cast<float>(y)}});
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
  if (state().previous_scroll) state().previous_scroll(window, dx, dy);
  state().pointer.push({.kind = PointerEvent::Kind::wheel, .position = cursor_of(window),
                        .wheel = static_cast<float>(dy)});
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

// Esc: the innermost thing open goes; it never quits.
void escape(ViewerApp& app) {
  if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
    ImGui::ClosePopupToLevel(0, true);
    report_closed_popup();
  } else if (app.lesson_step() >= 0) {
    app.leave_lesson();
    report_left_lesson();
  } else if (app.selection().kind != Selection::Kind::none) {
    app.selection() = Selection{};
    print_selection(app);
  }
}

void look_from(ViewerApp& app, gpu::ViewPreset preset, float aspect) {
  app.look_from(gpu::view_direction(preset), aspect);
}

void run_action(ViewerApp& app, Action a, float aspect, KeyRequests& r) {
  Player* player = app.player();
  switch (a) {
    case Action::play_pause: if (player) toggle_play(*player); break;
    case Action::step_back: if (player) step_key(*player, -1); break;
    case Action::step_forward: if (player) step_key(*player, +1); break;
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
  InputState& s = state();
  s.previous_key = glfwSetKeyCallback(window, on_key);
  s.previous_button = glfwSetMouseButtonCallback(window, on_button);
  s.previous_cursor = glfwSetCursorPosCallback(window, on_cursor);
  s.previous_scroll = glfwSetScrollCallback(window, on_scroll);
}

void apply_mouse(ViewerApp& app) {
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 window(io.DisplaySize.x, io.DisplaySize.y);
  PointerEvent e;
  while (state().pointer.pop(e)) apply_pointer_action(app, state().gesture.feed(e, io.WantCaptureMouse), window);
}

KeyRequests apply_keys(ViewerApp& app, float aspect) {
  KeyRequests r;
  const ImGuiIO& io = ImGui::GetIO();
  const bool ui_has_keyboard = io.WantCaptureKeyboard || io.WantTextInput;
  KeyEvent e;
  while (state().keys.pop(e)) {
    const Action a = action_for(e);
    // Ctrl+Q quits even from a text field; everything else is the field's there.
    if (a == Action::quit || (!ui_has_keyboard && a != Action::none)) run_action(app, a, aspect, r);
  }
  return r;
}

}  // namespace skinlab::viewer
