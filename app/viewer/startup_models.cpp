#include "app/viewer/startup_models.hpp"

#include <exception>

#include "core/io/image_file.hpp"

namespace skinlab::viewer {

namespace {

// The slots apply_start reads at once, in order, up to the first that loads
// (those it would read in the background are left to it); that one's textures.
std::optional<ModelTextures> read_first_model(std::vector<ModelSlot>& slots, ViewerApp::BackgroundLoading loading) {
  for (ModelSlot& slot : slots) {
    if (load_cancelled() || ViewerApp::reads_in_background(slot, loading)) return std::nullopt;
    load_if_untried(slot);      // make_slots read the project's cat already
    if (!slot.model) continue;  // apply_start says why, and goes on to the next
    try {
      return load_model_textures(*slot.model);
    } catch (const std::exception&) {
      return std::nullopt;  // ViewerApp::select decodes them again and keeps the error in the slot
    }
  }
  return std::nullopt;
}

}  // namespace

StartupModels::StartupModels(const ViewerArgs& args, ViewerApp::BackgroundLoading loading) {
  worker_ = std::thread([this, models = args.models, cylinder = args.cylinder, loading] {
    const ScopedLoadControl control(&control_);
    try {
      ready_.slots = make_slots(models, cylinder);
      ready_.textures = read_first_model(ready_.slots, loading);
    } catch (...) {  // the loaders catch their own errors; anything else, such as bad_alloc, for take()
      failure_ = std::current_exception();
    }
  });
}

StartupModels::~StartupModels() {
  control_.cancelled.store(true, std::memory_order_relaxed);
  if (worker_.joinable()) worker_.join();
}

StartupModels::Ready StartupModels::take() {
  if (worker_.joinable()) worker_.join();
  if (failure_) std::rethrow_exception(failure_);
  return std::move(ready_);
}

}  // namespace skinlab::viewer
