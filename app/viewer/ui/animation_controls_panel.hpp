#pragma once
// The panel's animation and comparison controls (Dear ImGui), called from
// panel.cpp's sections: a running timeline script, the clip choice with its
// transition (seconds, easing), the automatic blink, and the split view (two
// methods or two weight sets side by side) with its labels. Nothing here allocates per frame.
#include "app/viewer/animation_controls.hpp"
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// While a script plays: its file, clock and player state, with "restart" and
// "stop" (which hands the state to the player's controls). True when a script
// plays, and the player's own controls are then left out.
bool script_controls(ViewerApp& app);

// The clip combo of `player` (changing it cuts or crossfades as `transition`
// says), the transition's seconds and easing, and the running fade's progress.
void clip_controls(Player& player, ClipTransition& transition);

// "blink every" checkbox and its interval (for a model that can blink).
void auto_blink_controls(AutoBlink& blink);

// The split view's checkbox, what its halves differ in and their pair, and why a
// method could not draw; `aspect`: the framebuffer's, for re-framing.
void split_controls(ViewerApp& app, float aspect);

// What each half of the split view draws ("Linear blend (lbs)", with ", until cor
// is ready" while the centres are computed; "heat weights"), either side of the line between them
// (ImGui's background list, under the panel; drawn with it, hidden by H).
void split_labels(const ViewerApp& app);

}  // namespace skinlab::viewer
