#pragma once
// The command line's models made ready while the window opens: opening a window
// and its GL context takes the viewer's first fifth of a second (docs/performance.md,
// "Start-up"), and none of it needs the model, so a worker thread started before
// it builds the slots (make_slots, which reads the project's cat to know that it
// loads) and, when the first view does not read its model in the background
// (ViewerApp::background_loading), reads the slots in order up to the first that
// loads, as apply_start would, with that one's textures decoded.
#include <exception>
#include <optional>
#include <thread>
#include <vector>

#include "app/viewer/model_slots.hpp"
#include "app/viewer/viewer_app.hpp"
#include "app/viewer/viewer_args.hpp"
#include "core/io/load_control.hpp"
#include "core/model/model_textures.hpp"

namespace skinlab::viewer {

class StartupModels {
 public:
  // Starts the worker on a copy of what it needs from `args`.
  StartupModels(const ViewerArgs& args, ViewerApp::BackgroundLoading loading);
  // Without take(): cancels an import under way (its child is killed) and waits.
  ~StartupModels();
  StartupModels(const StartupModels&) = delete;
  StartupModels& operator=(const StartupModels&) = delete;

  struct Ready {
    std::vector<ModelSlot> slots;           // for ViewerApp's constructor
    std::optional<ModelTextures> textures;  // the first loaded slot's, for ViewerApp::use_decoded_textures
  };
  // Waits for the worker; once. Rethrows what escaped it.
  Ready take();

 private:
  LoadControl control_;
  Ready ready_;  // the worker's until it is joined
  std::exception_ptr failure_;
  std::thread worker_;
};

}  // namespace skinlab::viewer
