#include "app/viewer/input.hpp"

#define GLFW_INCLUDE_NONE  // GL comes from glad (gpu/gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/viewer/lesson.hpp"
#include "app/viewer/picking.hpp"

namespace skinlab::viewer {

void apply_mouse(ViewerApp& app) {
  const ImGuiIO& io = ImGui::GetIO();
  static bool press_in_view = false;  // the left button went down over the view, not over a window
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) press_in_view = !io.WantCaptureMouse;
  if (io.WantCaptureMouse) return;
  // A click (press and release without dragging past a few pixels) picks; a drag orbits.
  constexpr float kClickPixels = 4.0f;
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && press_in_view &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] <= kClickPixels * kClickPixels) {
    pick(app, glm::vec2(io.MousePos.x, io.MousePos.y), glm::vec2(io.DisplaySize.x, io.DisplaySize.y));
    print_selection(app);
  }
  const float dx = io.MouseDelta.x, dy = io.MouseDelta.y;
  const bool moved = dx != 0.0f || dy != 0.0f;  // ImGui reports 0 while the cursor is off the window
  if (moved && ImGui::IsMouseDown(ImGuiMouseButton_Left)) orbit_drag(app.camera, dx, dy);
  if (moved && (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle)))
    pan_drag(app.camera, dx, dy, io.DisplaySize.y);
  if (io.MouseWheel != 0.0f) zoom_wheel(app.camera, io.MouseWheel);
}

KeyRequests apply_keys(ViewerApp& app, float aspect) {
  KeyRequests r;
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.WantTextInput) return r;
  // ImGui 1.86 indexes keys by the backend's own codes (GLFW_KEY_*).
  auto pressed = [](int key, bool repeat = false) { return ImGui::IsKeyPressed(key, repeat); };
  Player* player = app.player();
  if (player && pressed(GLFW_KEY_SPACE)) toggle_play(*player);
  if (player && pressed(GLFW_KEY_RIGHT, true)) step_key(*player, +1);
  if (player && pressed(GLFW_KEY_LEFT, true)) step_key(*player, -1);
  if (pressed(GLFW_KEY_B)) app.blink();
  if (pressed(GLFW_KEY_F)) app.frame_model(aspect);
  if (pressed(GLFW_KEY_R)) app.reset_camera();
  if (pressed(GLFW_KEY_H)) app.settings.show_panel = !app.settings.show_panel;
  if (pressed(GLFW_KEY_PAGE_DOWN)) move_lesson(app, +1, aspect);
  if (pressed(GLFW_KEY_PAGE_UP)) move_lesson(app, -1, aspect);
  r.screenshot = pressed(GLFW_KEY_S);
  r.quit = pressed(GLFW_KEY_ESCAPE);
  return r;
}

}  // namespace skinlab::viewer
