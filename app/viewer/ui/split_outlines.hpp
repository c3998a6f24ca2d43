#pragma once
// The split view's outlines (ViewSettings::split_outlines): each half shows, over
// its own method's surface, the outline of the other half's method in that
// method's colour (the plots' colours), so that the two silhouettes can be read
// against each other where they differ: the DQS knob against the CoR round at a
// bent elbow. On ImGui's background list, as the split labels; the buffers are
// kept, so drawing allocates nothing from frame to frame.
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// Between ImGui::NewFrame and ImGui::Render; nothing unless split and split_outlines.
void draw_split_outlines(ViewerApp& app);

}  // namespace skinlab::viewer
