#include "app/viewer/input.hpp"

#define GLFW_INCLUDE_NONE  // GL comes from glad (gpu/gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace skinlab::viewer {

void apply_mouse(ViewerApp& app) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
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
  r.screenshot = pressed(GLFW_KEY_S);
  r.quit = pressed(GLFW_KEY_ESCAPE);
  return r;
}

}  // namespace skinlab::viewer
