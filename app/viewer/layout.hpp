#pragma once
// Where the viewer's windows dock: the panel along the left edge, the timeline
// strip along the bottom, the lesson above it, the inspector along the right
// edge; the free area is what they leave, and every framing of the model (home
// view, F, lesson steps, model switches) stays inside it. Window units (ImGui's
// and GLFW's screen coordinates, y down); no window or ImGui here.
#include <glm/glm.hpp>

#include "gpu/camera.hpp"

namespace skinlab::viewer {

struct Rect {
  glm::vec2 min{0.0f}, size{0.0f};  // top-left corner and extent
  glm::vec2 max() const { return min + size; }
  bool empty() const { return size.x <= 0.0f || size.y <= 0.0f; }
};

// Which windows are open, in a window of `window` units.
struct LayoutInput {
  glm::vec2 window{0.0f};
  bool panel = true;      // the panel (with it the timeline, lesson and inspector: H hides them all)
  bool timeline = true;   // a model with a player
  bool lesson = false;    // a lesson step is shown
  bool inspector = false; // something is selected
  bool inspector_left = false;  // docked right of the panel instead of at the right edge
};

struct Layout {
  Rect panel, timeline, lesson, inspector;  // empty when closed
  Rect free;                                // what the model is framed in
};

// The docked windows' sizes: the panel kPanelWidth wide, at most 40 % of the width;
// the timeline kTimelineHeight high; the lesson 28 % of the height, within
// [kLessonMinHeight, kLessonMaxHeight]; the inspector kInspectorWidth, at most 32 %,
// on the side of the free area away from the selection (inspector_left).
inline constexpr float kPanelWidth = 380.0f, kTimelineHeight = 64.0f, kLessonMinHeight = 130.0f,
                       kLessonMaxHeight = 220.0f, kInspectorWidth = 400.0f;

Layout dock_windows(const LayoutInput& in);

// Where the inspector opens for a click at window x `click_x`: on the left (beside
// the panel) when the click falls in the right half of the free area it leaves closed.
bool inspector_on_left(const LayoutInput& in, float click_x);

// `inner` (a part of `view`) in the normalized device coordinates of `view`
// (x right, y up, each -1 to 1), for gpu::frame_points.
gpu::ViewRegion region_of(const Rect& inner, const Rect& view);

}  // namespace skinlab::viewer
