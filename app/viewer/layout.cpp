#include "app/viewer/layout.hpp"

#include <algorithm>

namespace skinlab::viewer {

Layout dock_windows(const LayoutInput& in) {
  const float w = std::max(in.window.x, 0.0f), h = std::max(in.window.y, 0.0f);
  Layout out;
  if (!in.panel) {
    out.free = {{0.0f, 0.0f}, {w, h}};
    return out;
  }
  const float panel_w = std::min(kPanelWidth, 0.4f * w);
  out.panel = {{0.0f, 0.0f}, {panel_w, h}};
  const float right_w = w - panel_w;  // everything else lies right of the panel
  float bottom = h;                   // the free area's bottom edge so far
  if (in.timeline) {
    const float th = std::min(kTimelineHeight, 0.25f * h);
    out.timeline = {{panel_w, h - th}, {right_w, th}};
    bottom -= th;
  }
  if (in.lesson) {
    const float lh = std::min(std::clamp(0.28f * h, kLessonMinHeight, kLessonMaxHeight), 0.4f * h);
    out.lesson = {{panel_w, bottom - lh}, {right_w, lh}};
    bottom -= lh;
  }
  out.free = {{panel_w, 0.0f}, {std::max(right_w, 0.0f), std::max(bottom, 0.0f)}};
  if (in.inspector) {
    // At the column's top or bottom end, towards the column's outer side, sized to
    // what was drawn last (within the bounds: beyond them it scrolls).
    const Rect b = inspector_bounds(in, in.inspector_dock);
    out.inspector_bounds = b;
    const glm::vec2 size =
        in.inspector_size.x > 0.0f && in.inspector_size.y > 0.0f ? glm::min(in.inspector_size, b.size) : b.size;
    glm::vec2 at = b.min;
    if (in.inspector_dock.column == InspectorDock::Column::right_edge) at.x = b.max().x - size.x;
    if (in.inspector_dock.bottom) at.y = b.max().y - size.y;
    out.inspector = {at, size};
    if (in.inspector_dock.column == InspectorDock::Column::panel) out.panel.size.y = at.y;  // the panel above it
  }
  return out;
}

Rect inspector_bounds(const LayoutInput& in, InspectorDock dock) {
  if (!in.panel) return {};
  LayoutInput closed = in;
  closed.inspector = false;
  const Layout l = dock_windows(closed);
  const float width = std::min({kInspectorMaxWidth, 0.45f * in.window.x, l.free.size.x});
  switch (dock.column) {
    case InspectorDock::Column::right_edge: return {{l.free.max().x - width, 0.0f}, {width, l.free.size.y}};
    case InspectorDock::Column::beside_panel: return {l.free.min, {width, l.free.size.y}};
    case InspectorDock::Column::panel:
      return {{0.0f, (1.0f - kInspectorPanelShare) * l.panel.size.y},
              {l.panel.size.x, kInspectorPanelShare * l.panel.size.y}};
  }
  return {};
}

gpu::ViewRegion region_of(const Rect& inner, const Rect& view) {
  if (view.empty()) return {};
  auto nx = [&](float x) { return -1.0f + 2.0f * (x - view.min.x) / view.size.x; };
  auto ny = [&](float y) { return 1.0f - 2.0f * (y - view.min.y) / view.size.y; };
  return {.left = nx(inner.min.x), .right = nx(inner.max().x), .bottom = ny(inner.max().y), .top = ny(inner.min.y)};
}

}  // namespace skinlab::viewer
