#include "app/viewer/input_trickle.hpp"

namespace skinlab::viewer {

struct InputTrickle::FrameMarks {
  std::bitset<GLFW_KEY_LAST + 1> keys;  // the keys that changed
  unsigned buttons = 0;                 // the buttons that changed
  bool key_changed = false, edit_key_pressed = false, typed = false, moved = false, wheeled = false;
};

bool types_character(int key) {
  return (key >= GLFW_KEY_SPACE && key <= GLFW_KEY_GRAVE_ACCENT) || key == GLFW_KEY_WORLD_1 ||
         key == GLFW_KEY_WORLD_2 || (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_ADD) || key == GLFW_KEY_KP_EQUAL;
}

bool is_modifier(int key) { return key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER; }

namespace {

using Kind = InputEvent::Kind;

bool tracked_key(int key) { return key >= 0 && key <= GLFW_KEY_LAST; }
bool tracked_button(int button) { return button >= 0 && button <= GLFW_MOUSE_BUTTON_LAST; }
unsigned bit(int button) { return 1u << button; }

// A press that acts on a text field's text beyond typing a character into it.
bool edits_text(const InputEvent& e) {
  constexpr int kShortcutMods = GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER;
  return e.action == GLFW_PRESS && !is_modifier(e.code) && (!types_character(e.code) || (e.mods & kShortcutMods));
}

}  // namespace

bool InputTrickle::changes(const InputEvent& e) const {
  if (e.action != GLFW_PRESS && e.action != GLFW_RELEASE) return false;  // a repeat
  const bool down = e.action == GLFW_PRESS;
  if (e.kind == Kind::key) return tracked_key(e.code) && key_down(e.code) != down;
  if (e.kind == Kind::button) return tracked_button(e.code) && button_down(e.code) != down;
  return false;
}

bool InputTrickle::waits(const InputEvent& e, const FrameMarks& f, bool text_field_active) const {
  switch (e.kind) {
    case Kind::key:
      if (!changes(e)) return false;
      if (f.keys.test(static_cast<std::size_t>(e.code)) || f.buttons != 0) return true;
      return text_field_active && is_modifier(e.code) && f.typed;
    case Kind::character: return f.buttons != 0 || f.moved || f.wheeled || (text_field_active && f.edit_key_pressed);
    case Kind::button: return changes(e) && ((f.buttons & bit(e.code)) != 0 || f.wheeled);
    case Kind::cursor: return e.position != cursor_ && (f.buttons != 0 || f.wheeled || f.key_changed || f.typed);
    case Kind::wheel: return f.moved || f.buttons != 0;
  }
  return false;
}

void InputTrickle::apply(const InputEvent& e, FrameMarks& f) {
  switch (e.kind) {
    case Kind::key:
      if (!changes(e)) return;
      keys_down_.set(static_cast<std::size_t>(e.code), e.action == GLFW_PRESS);
      f.keys.set(static_cast<std::size_t>(e.code));
      f.key_changed = true;
      f.edit_key_pressed = f.edit_key_pressed || edits_text(e);
      return;
    case Kind::character: f.typed = true; return;
    case Kind::button:
      if (!changes(e)) return;
      buttons_down_ = e.action == GLFW_PRESS ? buttons_down_ | bit(e.code) : buttons_down_ & ~bit(e.code);
      f.buttons |= bit(e.code);
      return;
    case Kind::cursor:
      f.moved = f.moved || e.position != cursor_;
      cursor_ = e.position;
      return;
    case Kind::wheel: f.wheeled = true; return;
  }
}

std::span<const InputEvent> InputTrickle::next_frame(bool text_field_active) {
  FrameMarks marks;
  std::size_t count = 0;
  for (const InputEvent* e = queue_.front(); e && !waits(*e, marks, text_field_active); e = queue_.front()) {
    apply(*e, marks);
    queue_.pop(frame_[count++]);
  }
  return {frame_.data(), count};
}

}  // namespace skinlab::viewer
