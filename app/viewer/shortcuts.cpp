#include "app/viewer/shortcuts.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace skinlab::viewer {

namespace {

constexpr int kShift = GLFW_MOD_SHIFT, kCtrl = GLFW_MOD_CONTROL;

constexpr Shortcut kShortcuts[] = {
    {0, 0, false, Action::none, "left drag", "orbit (starts past 4 pixels of motion)"},
    {0, 0, false, Action::none, "right / middle drag", "pan"},
    {0, 0, false, Action::none, "wheel", "zoom toward the point under the cursor"},
    {0, 0, false, Action::none, "click", "inspect the joint or vertex under the cursor"},
    {GLFW_KEY_SPACE, 0, false, Action::play_pause, "Space", "play / pause"},
    {GLFW_KEY_LEFT, 0, true, Action::step_back, "Left", "step one key back"},
    {GLFW_KEY_RIGHT, 0, true, Action::step_forward, "Right", "step one key forward"},
    {GLFW_KEY_B, 0, false, Action::blink, "B", "blink (models with eyelids)"},
    {GLFW_KEY_F, 0, false, Action::frame_model, "F", "frame the model, same direction"},
    {GLFW_KEY_R, 0, false, Action::reset_camera, "R", "reset the camera"},
    {GLFW_KEY_1, 0, false, Action::view_front, "1 (or keypad 1)", "front view"},
    {GLFW_KEY_KP_1, 0, false, Action::view_front, "", "front view"},
    {GLFW_KEY_3, 0, false, Action::view_side, "3 (or keypad 3)", "side view"},
    {GLFW_KEY_KP_3, 0, false, Action::view_side, "", "side view"},
    {GLFW_KEY_7, 0, false, Action::view_top, "7 (or keypad 7)", "top view"},
    {GLFW_KEY_KP_7, 0, false, Action::view_top, "", "top view"},
    {GLFW_KEY_5, 0, false, Action::view_three_quarter, "5 (or keypad 5)", "three-quarter view"},
    {GLFW_KEY_KP_5, 0, false, Action::view_three_quarter, "", "three-quarter view"},
    {GLFW_KEY_S, 0, false, Action::screenshot, "S", "save a screenshot"},
    {GLFW_KEY_H, 0, false, Action::toggle_panel, "H", "hide / show the panel"},
    {GLFW_KEY_PAGE_DOWN, 0, false, Action::lesson_next, "PageDown", "lesson: next step (outside it: the step left)"},
    {GLFW_KEY_PAGE_UP, 0, false, Action::lesson_previous, "PageUp", "lesson: previous step"},
    {GLFW_KEY_F1, 0, false, Action::help, "F1", "this help"},
    {GLFW_KEY_SLASH, kShift, false, Action::help, "?", "this help"},
    // The order: a text edit (ImGui's), a popup, this help, the Open window, the inspector (input.cpp).
    {GLFW_KEY_ESCAPE, 0, false, Action::escape, "Esc",
     "close the innermost window or popup; with none, leave the lesson"},
    {GLFW_KEY_Q, kCtrl, false, Action::quit, "Ctrl+Q", "quit (or the window's close button)"},
};

}  // namespace

std::span<const Shortcut> shortcuts() { return kShortcuts; }

Action action_for(const KeyEvent& e) {
  if (e.action != GLFW_PRESS && e.action != GLFW_REPEAT) return Action::none;
  const int mods = e.mods & (GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT);
  for (const Shortcut& s : kShortcuts)
    if (s.key != 0 && s.key == e.key && s.mods == mods && (e.action == GLFW_PRESS || s.repeats)) return s.action;
  return Action::none;
}

}  // namespace skinlab::viewer
