#pragma once
// Mouse and keyboard, for Dear ImGui and the viewer alike. GLFW's callbacks queue
// every key, character, button, move and wheel event as it comes (ImGui's backend
// installs none: its own would lose a tap shorter than a frame), and each frame
// takes its share of the queue (input_trickle.hpp: at most one transition per key
// or button a frame, a tap's release on the next): first into ImGui's input state,
// then through the viewer, the mouse through the click/drag gesture
// (pointer_gesture.hpp), the keys through the shortcut table (shortcuts.hpp).
// Nothing reaches the view while ImGui owns the press or has the keyboard.
#include "app/viewer/viewer_app.hpp"

struct GLFWwindow;

namespace skinlab::viewer {

// What a key asked for that the loop itself carries out.
struct KeyRequests {
  bool quit = false;        // Ctrl+Q
  bool screenshot = false;  // S
};

// Installs the window's input callbacks: key, character, mouse button, cursor and
// scroll into the queue; focus and the cursor's entering and leaving handed to
// ImGui's backend. Call after ImGui_ImplGlfw_InitForOpenGL(window, false).
void install_input_callbacks(GLFWwindow* window);

// Once a frame, between ImGui_ImplGlfw_NewFrame and ImGui::NewFrame: takes this
// frame's events from the queue and gives them to ImGui (keys, characters, wheel;
// the buttons and the cursor as those events leave them).
void feed_imgui_input();

// This frame's mouse events: a click picks, a drag past the click threshold
// orbits (left) or pans (right, middle), the wheel zooms toward the cursor.
void apply_mouse(ViewerApp& app);

// This frame's key events through the shortcut table (Esc: the innermost thing
// open closes, input.cpp). Prints "skinlab: text field active" / "inactive" when
// ImGui starts or stops taking text. `aspect`: the framebuffer's.
KeyRequests apply_keys(ViewerApp& app, float aspect);

}  // namespace skinlab::viewer
