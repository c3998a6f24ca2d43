#pragma once
// A model slot read on a worker thread, so that the window keeps drawing while a
// file loads: load_model (model_slots.hpp's load), then its textures decoded.
// Uploading it to the GPU stays with the caller, whose thread has the context.
// Progress comes from the loader's stages: an import's isolated reader reports
// assimp's read and post-processing up to 60% (assimp_import.cpp), the file read
// and checked is 70%, its textures 90%; the upload is the rest (the caller's).
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "app/viewer/model_slots.hpp"
#include "core/io/load_control.hpp"
#include "core/model/model_textures.hpp"

namespace skinlab::viewer {

class BackgroundLoad {
 public:
  // Starts reading a copy of `slot`'s label and request; `slot` itself is only
  // remembered, as which slot the load is for.
  explicit BackgroundLoad(const ModelSlot& slot);
  // Cancels the load if it still runs and waits for the worker (an import's child
  // process is killed at once; a course-format read runs to its end).
  ~BackgroundLoad();
  BackgroundLoad(const BackgroundLoad&) = delete;
  BackgroundLoad& operator=(const BackgroundLoad&) = delete;

  const ModelSlot* slot() const { return slot_; }
  const std::string& label() const { return label_; }  // as the panel lists it
  const std::string& path() const { return path_; }    // the MODEL as given, for the status lines
  // 0 to 100.
  int percent() const;
  bool finished() const;
  void cancel();
  bool cancelled() const;

  // Once finished(): the slot as loaded (model, or error), and its textures.
  struct Result {
    ModelSlot slot;
    ModelTextures textures;
  };
  Result take();

 private:
  struct Shared {
    LoadControl control;
    std::atomic<bool> finished{false};
    Result result;  // written by the worker before `finished`
  };
  const ModelSlot* slot_;
  std::string label_, path_;
  std::shared_ptr<Shared> shared_;
  std::thread worker_;
};

}  // namespace skinlab::viewer
