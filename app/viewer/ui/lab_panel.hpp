#pragma once
// The panel's lab section (skinlab --lab DIR; the logic is lab_session.hpp): the
// build (building, built, or its first error and the compiler's output), each
// lab function's state (yours, the reference standing in for one not started,
// or a fault with its message), the split and error views with the error's
// colour scale and numbers, and the questions as the grader sees them, each
// selectable (its scene, its diagnosis and hint) with a button that regrades.
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

void lab_section(ViewerApp& app, float aspect);

}  // namespace skinlab::viewer
