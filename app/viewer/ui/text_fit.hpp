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

}  // namespace skinlab::viewer
