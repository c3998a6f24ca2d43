#pragma once
// F1 / ?: a window over the view listing every shortcut and mouse action, from
// the one table the input code uses (shortcuts.hpp). With the panel hidden, a
// small "H: panel" hint in a corner says how to get it back.
namespace skinlab::viewer {

// F1 / ?: opens or closes it; Esc closes it (input.cpp). Each change is printed
// for scripts ("skinlab: showed the help", "skinlab: closed the help").
void toggle_help_overlay();
bool help_overlay_open();
void close_help_overlay();
// H was pressed: from now on the hint shows while the panel is hidden.
void enable_panel_hint();
// Draws the overlay while it is open, and the hint when `panel_hidden`.
void draw_help_overlay(bool panel_hidden);

}  // namespace skinlab::viewer
