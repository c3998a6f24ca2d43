#pragma once
// The panel's "weights: own | heat | geodesic" (Dear ImGui): the current model's
// weight set (settings().weights), what is being computed, for how long and how far
// (a bar with the phase and the percentage), and a computation that failed.
// Allocates nothing per frame.
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

void weights_choice(ViewerApp& app);

}  // namespace skinlab::viewer
