#pragma once
// The first view the command line asks for: the first model that loaded, and
// --clip, --frame, --heat, --auto-blink and --script checked against it.
#include "app/viewer/viewer_app.hpp"
#include "app/viewer/viewer_args.hpp"

namespace skinlab::viewer {

// How the first model may load (ViewerApp::background_loading): in the
// background unless the command line asks something of it at once (--frames,
// --screenshot, --clip, --frame, --heat, --blink, --auto-blink, --script,
// --lesson, --select); with --print-frames, only an import.
ViewerApp::BackgroundLoading startup_background_loading(const ViewerArgs& args);

// Selects the first slot (the first that loaded, if any did) and applies the
// start options. A run that loads nothing in the background (a scripted one) has
// its computed weights computed before its first frame, whatever the model's size.
// Throws UsageError for a clip, frame or joint the model lacks,
// Error "FILE:LINE: message" for a script it cannot play.
void apply_start(ViewerApp& app, const ViewerArgs& args, float aspect);

}  // namespace skinlab::viewer
