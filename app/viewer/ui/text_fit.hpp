#pragma once
// Whether a text the viewer draws fits where it is drawn: the last item's right
// edge within what its window shows and can scroll to, and, in a table cell, within
// its column. One that does not, for three frames running (a window's first frames
// are still sizing themselves), prints `skinlab: cut off WHAT` once (script_output.hpp):
// the tests run the viewer's windows at small sizes and look for that line.

namespace skinlab::viewer {

// After the item; `what` is a string literal naming it (its address identifies it).
// Allocates nothing.
void check_text_fits(const char* what);
// The same where the caller knows whether a text is cut (one drawn inside an item,
// as ImGui draws a plot's label, clipped to the plot's frame).
void check_fits(const char* what, bool cut);

}  // namespace skinlab::viewer
