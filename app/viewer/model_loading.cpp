#include "app/viewer/model_loading.hpp"

#include <exception>

#include "core/io/image_file.hpp"

namespace skinlab::viewer {

namespace {

constexpr int kReadPermille = 700;      // the file read, parsed and checked
constexpr int kTexturesPermille = 900;  // its textures decoded

}  // namespace

BackgroundLoad::BackgroundLoad(const ModelSlot& slot)
    : slot_(&slot), label_(slot.label), path_(slot.request.model), shared_(std::make_shared<Shared>()) {
  shared_->result.slot.label = slot.label;
  shared_->result.slot.request = slot.request;
  // The worker owns a share of the state: nothing it touches belongs to the caller.
  worker_ = std::thread([shared = shared_] {
    const ScopedLoadControl control(&shared->control);
    Result& r = shared->result;
    load(r.slot);  // catches the loader's errors into the slot
    if (r.slot.model && !load_cancelled()) {
      report_load_progress(kReadPermille);
      try {
        r.textures = load_model_textures(*r.slot.model);
      } catch (const std::exception& e) {  // an unreadable texture is a warning; anything else, the slot's error
        r.slot.error = e.what();
        r.slot.model.reset();
      }
      report_load_progress(kTexturesPermille);
    }
    shared->finished.store(true, std::memory_order_release);
  });
}

BackgroundLoad::~BackgroundLoad() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

int BackgroundLoad::percent() const { return shared_->control.permille.load(std::memory_order_relaxed) / 10; }

bool BackgroundLoad::finished() const { return shared_->finished.load(std::memory_order_acquire); }

void BackgroundLoad::cancel() { shared_->control.cancelled.store(true, std::memory_order_relaxed); }

bool BackgroundLoad::cancelled() const { return shared_->control.cancelled.load(std::memory_order_relaxed); }

BackgroundLoad::Result BackgroundLoad::take() {
  if (worker_.joinable()) worker_.join();  // finished(): returns at once
  return std::move(shared_->result);
}

}  // namespace skinlab::viewer
