#pragma once
// The window's input events, queued in the order they came and handed out a frame
// at a time so that no transition is lost: Dear ImGui 1.86 reads the keys and
// buttons as states once a frame, so a press and release inside one frame would
// leave it nothing (a tapped Return that does not end a text edit). Each frame takes
// the events from the front of the queue up to the first that must wait for the
// next frame, by the rules later ImGui versions apply to their own queue
// (io.ConfigInputTrickleEventQueue, 1.87). An event waits when, earlier in the frame:
//   - a key:       the same key changed, or a mouse button did;
//                  while a text field has the keyboard, a modifier (Shift, Control,
//                  Alt, Super) waits after a character, as ImGui reads them once a
//                  frame for all the frame's characters;
//   - a character: a mouse button changed, the cursor moved or the wheel turned;
//                  while a text field has the keyboard, a key that edits text was
//                  pressed (one that types nothing, as Return or Backspace, or any
//                  key with Control, Alt or Super held), as ImGui takes a frame's
//                  characters before its keys;
//   - a button:    the same button changed, or the wheel turned;
//   - a move:      a button changed, the wheel turned, a key changed or a character came;
//   - the wheel:   the cursor moved or a button changed.
// A press of a key already down and a key repeat change nothing and never wait; the
// first event of a frame never waits, so every frame takes at least one while any
// are queued. No window here (GLFW's codes only): unit-tested alone; no allocation.
#include <array>
#include <bitset>
#include <cstddef>
#include <optional>
#include <span>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glm/vec2.hpp>

#include "app/viewer/event_queue.hpp"

namespace skinlab::viewer {

// One event as GLFW's callbacks report it.
struct InputEvent {
  enum class Kind { key, character, button, cursor, wheel };
  Kind kind = Kind::key;
  int code = 0;    // key: GLFW_KEY_* (GLFW_KEY_UNKNOWN too); button: GLFW_MOUSE_BUTTON_*; character: the code point
  int action = 0;  // key, button: GLFW_PRESS or GLFW_RELEASE (a key also GLFW_REPEAT)
  int mods = 0;    // key, button: the GLFW_MOD_* bits held
  glm::vec2 position{0.0f};  // cursor: where it moved to; button, wheel: where the cursor was (window units)
  glm::vec2 wheel{0.0f};     // wheel: the offsets, x and y
};

class InputTrickle {
 public:
  static constexpr std::size_t kCapacity = 1024;

  // Queues `e`; false (the event dropped and counted) when kCapacity are waiting.
  bool push(const InputEvent& e) { return queue_.push(e); }
  // This frame's events, in order, each applied to the states below; the rest
  // stay queued. `text_field_active`: a text field had the keyboard last frame.
  // The span holds until the next call.
  std::span<const InputEvent> next_frame(bool text_field_active);

  // The states after the events handed out so far.
  bool key_down(int key) const {
    return key >= 0 && key <= GLFW_KEY_LAST && keys_down_.test(static_cast<std::size_t>(key));
  }
  bool button_down(int button) const {
    return button >= 0 && button <= GLFW_MOUSE_BUTTON_LAST && (buttons_down_ >> button & 1u);
  }
  // Where the last move handed out put the cursor; none before the first.
  std::optional<glm::vec2> cursor() const { return cursor_; }

  std::size_t waiting() const { return queue_.size(); }
  std::size_t dropped() const { return queue_.dropped(); }

 private:
  struct FrameMarks;  // what changed so far this frame (input_trickle.cpp)
  bool changes(const InputEvent& e) const;
  bool waits(const InputEvent& e, const FrameMarks& f, bool text_field_active) const;
  void apply(const InputEvent& e, FrameMarks& f);

  EventQueue<InputEvent, kCapacity> queue_;
  std::array<InputEvent, kCapacity> frame_{};
  std::bitset<GLFW_KEY_LAST + 1> keys_down_;
  unsigned buttons_down_ = 0;
  std::optional<glm::vec2> cursor_;
};

// A key whose press types a character when no Control, Alt or Super is held (the
// printable keys and the keypad's digits and operators), by GLFW's codes.
bool types_character(int key);
// Shift, Control, Alt or Super, left or right.
bool is_modifier(int key);

}  // namespace skinlab::viewer
