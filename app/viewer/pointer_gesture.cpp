#include "app/viewer/pointer_gesture.hpp"

namespace skinlab::viewer {

PointerAction PointerGesture::feed(const PointerEvent& e, bool ui_has_mouse) {
  using K = PointerEvent::Kind;
  PointerAction a;
  a.button = button_;
  a.position = e.position;
  switch (e.kind) {
    case K::wheel:
      if (ui_has_mouse) return {};
      a.kind = PointerAction::Kind::wheel;
      a.wheel = e.wheel;
      return a;
    case K::press:
      if (button_ >= 0) return {};  // a second button while one is held
      button_ = e.button;
      owned_by_ui_ = ui_has_mouse;
      dragging_ = false;
      press_ = last_ = e.position;
      return {};
    case K::move:
      if (button_ < 0 || owned_by_ui_) return {};
      if (!dragging_ && glm::length(e.position - press_) <= kClickPixels) return {};
      dragging_ = true;
      a.kind = PointerAction::Kind::drag;
      a.button = button_;
      a.delta = e.position - last_;
      last_ = e.position;
      return a;
    case K::release: {
      if (e.button != button_) return {};
      const bool click = !owned_by_ui_ && !dragging_ && glm::length(e.position - press_) <= kClickPixels;
      const bool moved_on = !owned_by_ui_ && !click && e.position != last_;
      button_ = -1;
      dragging_ = false;
      if (moved_on) {  // the motion since the last move event still turns the view
        a.kind = PointerAction::Kind::drag;
        a.button = e.button;
        a.delta = e.position - last_;
        return a;
      }
      if (!click) return {};
      a.kind = PointerAction::Kind::click;
      a.button = e.button;
      a.position = press_;  // where the user aimed
      return a;
    }
  }
  return {};
}

}  // namespace skinlab::viewer
