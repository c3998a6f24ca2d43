#pragma once
// Every shortcut and mouse action of the viewer, in one table: the input code maps
// key events through it and the help overlay (F1 / ?) lists it, so the two cannot
// disagree. Keys are GLFW's codes and modifier bits; no window here.
#include <span>

namespace skinlab::viewer {

enum class Action {
  none,
  play_pause,
  step_back,
  step_forward,
  blink,
  frame_model,
  reset_camera,
  screenshot,
  toggle_panel,
  lesson_next,
  lesson_previous,
  escape,
  quit,
  help,
  view_front,
  view_side,
  view_top,
  view_three_quarter,
};

// One key event as GLFW's key callback reports it.
struct KeyEvent {
  int key = 0;
  int action = 0;  // GLFW_PRESS, GLFW_REPEAT or GLFW_RELEASE
  int mods = 0;    // GLFW_MOD_* bits
};

struct Shortcut {
  int key;       // GLFW_KEY_*; 0 for a mouse row (help text only)
  int mods;      // GLFW_MOD_* that must be held (Shift, Control)
  bool repeats;  // also on the system's key-repeat events
  Action action;
  const char* keys;  // as the help shows it
  const char* does;
};

std::span<const Shortcut> shortcuts();

// The action of a key event: a press of a listed key with exactly its modifiers
// (Shift, Control and Alt compared; Caps and Num Lock ignored), or a repeat of a
// key that repeats. none for releases and unlisted keys.
Action action_for(const KeyEvent& e);

}  // namespace skinlab::viewer
