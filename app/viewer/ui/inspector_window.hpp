#pragma once
// The inspector window (Dear ImGui): the selected joint's frames or the selected
// vertex's influences (core/analysis/inspection.hpp, the report `skinlab-cli inspect` writes as JSON), with a
// copy-to-clipboard button, and the selection marked in the view: the joint's x, y, z axes drawn thick, or a ring
// around the vertex.
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// Between ImGui::NewFrame and ImGui::Render. The inspector shows nothing while
// nothing is selected.
void draw_inspector(ViewerApp& app);

}  // namespace skinlab::viewer
