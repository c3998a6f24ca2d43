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
  float left = panel_w, right = w;
  if (in.inspector) {
    const float iw = std::min(kInspectorWidth, 0.32f * w);
    out.inspector = {{in.inspector_left ? panel_w : w - iw, 0.0f}, {iw, bottom}};
    (in.inspector_left ? left : right) += in.inspector_left ? iw : -iw;
  }
  out.free = {{left, 0.0f}, {std::max(right - left, 0.0f), std::max(bottom, 0.0f)}};
  return out;
}

bool inspector_on_left(const LayoutInput& in, float click_x) {
  LayoutInput closed = in;
  closed.inspector = false;
  const Rect free = dock_windows(closed).free;
  return click_x > free.min.x + 0.5f * free.size.x;
}

gpu::ViewRegion region_of(const Rect& inner, const Rect& view) {
  if (view.empty()) return {};
  auto nx = [&](float x) { return -1.0f + 2.0f * (x - view.min.x) / view.size.x; };
  auto ny = [&](float y) { return 1.0f - 2.0f * (y - view.min.y) / view.size.y; };
  return {.left = nx(inner.min.x), .right = nx(inner.max().x), .bottom = ny(inner.max().y), .top = ny(inner.min.y)};
}

}  // namespace skinlab::viewer
