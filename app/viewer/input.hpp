#pragma once
// Mouse and keyboard, read from ImGui's IO (the GLFW backend feeds it), applied
// to the viewer. Nothing here runs while ImGui wants the mouse or the keyboard.
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// What a key asked for that the loop itself carries out.
struct KeyRequests {
  bool quit = false;        // Esc
  bool screenshot = false;  // S
};

// Left drag orbits, right or middle drag pans, the wheel zooms.
void apply_mouse(ViewerApp& app);

// Space, <- / ->, B, F, R, S, H, Esc. `aspect`: the framebuffer's, for F.
KeyRequests apply_keys(ViewerApp& app, float aspect);

}  // namespace skinlab::viewer
