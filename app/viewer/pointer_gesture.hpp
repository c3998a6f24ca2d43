#pragma once
// The mouse as gestures, from the window's event positions (not the state polled
// once a frame): a press and release that moves at most kClickPixels is a click
// and never moves the camera; a held button becomes a drag only once it has moved
// past that threshold. No window here: the state machine is unit-tested alone.
#include <glm/glm.hpp>

namespace skinlab::viewer {

inline constexpr float kClickPixels = 4.0f;

// One mouse event as the window reports it, positions in window units (x right, y down).
struct PointerEvent {
  enum class Kind { move, press, release, wheel };
  Kind kind = Kind::move;
  int button = 0;  // 0 left, 1 right, 2 middle (GLFW's numbering)
  glm::vec2 position{0.0f};
  float wheel = 0.0f;  // notches, > 0 away from the user
};

// What a gesture asks of the view.
struct PointerAction {
  enum class Kind { none, click, drag, wheel };
  Kind kind = Kind::none;
  int button = 0;
  glm::vec2 position{0.0f};  // the click's, the drag's current or the wheel's
  glm::vec2 delta{0.0f};     // drag: since the last drag action (the first from the press)
  float wheel = 0.0f;
};

class PointerGesture {
 public:
  // `ui_has_mouse`: the interface owns this press (it fell on a panel window); the
  // gesture it starts then does nothing in the view. Only the first button held
  // counts; others pressed meanwhile are ignored until it is released.
  PointerAction feed(const PointerEvent& e, bool ui_has_mouse);
  bool held() const { return button_ >= 0; }
  bool dragging() const { return dragging_; }

 private:
  int button_ = -1;
  bool owned_by_ui_ = false;
  bool dragging_ = false;
  glm::vec2 press_{0.0f}, last_{0.0f};
};

}  // namespace skinlab::viewer
