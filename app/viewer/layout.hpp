#pragma once
// Where the viewer's windows dock: the panel along the left edge, the timeline
// strip along the bottom, the lesson above it; the free area is what they leave,
// and every framing of the model (home view, F, lesson steps, model switches)
// stays inside it. The inspector, sized to its content, floats over the view at
// the top or bottom of the free area's right or left edge, or takes the bottom of
// the panel's column (the panel keeps the rest): where it opens is chosen by where
// it hides least of the model (inspector_placement.hpp), since a click never moves
// the camera. Window units (ImGui's and GLFW's screen
// coordinates, y down); no window or ImGui here.
#include <glm/glm.hpp>

#include "gpu/camera.hpp"

namespace skinlab::viewer {

struct Rect {
  glm::vec2 min{0.0f}, size{0.0f};  // top-left corner and extent
  glm::vec2 max() const { return min + size; }
  bool empty() const { return size.x <= 0.0f || size.y <= 0.0f; }
};

// Where the inspector opens: a column of the window, at its top or its bottom (the
// panel's column: its bottom, below the panel).
struct InspectorDock {
  enum class Column { right_edge, beside_panel, panel };
  Column column = Column::right_edge;
  bool bottom = false;
  bool operator==(const InspectorDock&) const = default;
};
inline constexpr InspectorDock kInspectorDocks[] = {
    {InspectorDock::Column::right_edge, false},   {InspectorDock::Column::right_edge, true},
    {InspectorDock::Column::beside_panel, false}, {InspectorDock::Column::beside_panel, true},
    {InspectorDock::Column::panel, true},
};

// Which windows are open, in a window of `window` units.
struct LayoutInput {
  glm::vec2 window{0.0f};
  bool panel = true;       // the panel (with it the timeline, lesson and inspector: H hides them all)
  bool timeline = true;    // a model with a player
  bool lesson = false;     // a lesson step is shown
  bool inspector = false;  // something is selected
  InspectorDock inspector_dock{};
  glm::vec2 inspector_size{0.0f};  // as last drawn (its content's size); 0 x 0: as large as it may be
};

struct Layout {
  Rect panel, timeline, lesson, inspector;  // empty when closed
  Rect inspector_bounds;                    // the most the inspector may take at its dock
  Rect free;                                // what the model is framed in
};

// The docked windows' sizes: the panel kPanelWidth wide, at most 40 % of the width;
// the timeline kTimelineHeight high; the lesson 28 % of the height, within
// [kLessonMinHeight, kLessonMaxHeight]. The inspector over the view at most
// kInspectorMaxWidth wide, 45 % of the width and the free area's width, as high as
// the free area; in the panel's column as wide as the panel and at most
// kInspectorPanelShare of the height, the panel above it taking the rest.
inline constexpr float kPanelWidth = 380.0f, kTimelineHeight = 64.0f, kLessonMinHeight = 130.0f,
                       kLessonMaxHeight = 220.0f, kInspectorMaxWidth = 480.0f, kInspectorPanelShare = 0.6f;

Layout dock_windows(const LayoutInput& in);

// The most the inspector may take at `dock` (empty without the panel).
Rect inspector_bounds(const LayoutInput& in, InspectorDock dock);

// `inner` (a part of `view`) in the normalized device coordinates of `view`
// (x right, y up, each -1 to 1), for gpu::frame_points.
gpu::ViewRegion region_of(const Rect& inner, const Rect& view);

}  // namespace skinlab::viewer
