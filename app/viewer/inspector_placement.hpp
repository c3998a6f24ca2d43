#pragma once
// Where the inspector opens: a click never moves the camera, so the inspector
// makes room instead, at the dock (layout.hpp) where it hides least of the model as
// the view shows it now (its projected surface, screen_footprint.hpp).
#include <optional>

#include <glm/glm.hpp>

#include "app/viewer/layout.hpp"
#include "app/viewer/screen_footprint.hpp"

namespace skinlab::viewer {

class ViewerApp;

// The dock whose inspector rectangle (dock_windows of `in` at that dock: its last
// size, or its bounds) covers the fewest cells of `model`. The panel's column costs
// a tenth of the model's cells more (it takes room from the panel's controls); a dock whose rectangle holds `selection`
// (the picked joint's or vertex's window point) is taken only when every dock's does; ties go to the first of
// kInspectorDocks.
InspectorDock choose_inspector_dock(const LayoutInput& in, const ScreenFootprint& model,
                                    std::optional<glm::vec2> selection);

// The current model's surface as the app's views draw it now (each view's method,
// the current pose), over a grid of the window's units. Allocates: for a click.
ScreenFootprint model_footprint(const ViewerApp& app);

}  // namespace skinlab::viewer
