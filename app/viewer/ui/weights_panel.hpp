#pragma once
// The panel's "weights: own | heat | geodesic" (Dear ImGui): the current model's
// weight set (settings().weights), what is being computed and for how long, and a
// computation that failed. Allocates nothing per frame.
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

void weights_choice(ViewerApp& app);

}  // namespace skinlab::viewer
