#pragma once
// What the mouse does to the renderer's orbit camera (gpu/camera.hpp): pixels of
// drag and wheel notches turned into its degrees, view fractions and zoom
// factors, plus F's framing from the direction the user turned to. No window or
// GL here, so the mapping is unit-tested on its own.
#include <glm/glm.hpp>

#include "gpu/camera.hpp"

namespace skinlab::viewer {

struct CameraSensitivity {
  float degrees_per_pixel = 0.4f;
  float zoom_per_notch = 0.9f;  // distance factor of one notch forward
};

// Left-button drag by (dx, dy) pixels (x right, y down, as GLFW reports them):
// the model turns with the cursor (dragging right shows its left side).
void orbit_drag(gpu::OrbitCamera& c, float dx_pixels, float dy_pixels, const CameraSensitivity& s = {});

// Right/middle-button drag: the point at the target's depth stays under the
// cursor. viewport_height in the same units as the drag (0: nothing happens).
void pan_drag(gpu::OrbitCamera& c, float dx_pixels, float dy_pixels, float viewport_height);

// Wheel: `notches` > 0 moves closer, each by zoom_per_notch.
void zoom_wheel(gpu::OrbitCamera& c, float notches, const CameraSensitivity& s = {});

// Wheel over the view: zooms as zoom_wheel, moving the target toward the point
// under the cursor at the target's depth, so that point stays under the cursor.
// `cursor_ndc`: the cursor in the view's normalized device coordinates (x right,
// y up, -1 to 1); `aspect`: the view's width over its height.
void zoom_toward(gpu::OrbitCamera& c, float notches, glm::vec2 cursor_ndc, float aspect,
                 const CameraSensitivity& s = {});

// F: looks at the centre of `bounds` from the current direction, at the distance
// where the box's bounding sphere fits the narrower field of view.
void frame_sphere(gpu::OrbitCamera& c, const Bounds& bounds, float aspect);

}  // namespace skinlab::viewer
