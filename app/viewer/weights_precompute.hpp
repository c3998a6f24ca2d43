#pragma once
// A model's automatic weights (app/common/computed_weights.hpp) computed for the
// views on a worker thread: choosing heat on a large model does not freeze the
// window. Until they are there the views draw the model's own weights
// (ViewerApp), the panel says what is computed and for how long, and once done the
// viewer prints "skinlab: weights ready METHOD MODEL". The results land in the
// viewer's cache of weights, which this object holds, per model and method.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/common/computed_weights.hpp"
#include "core/model/model.hpp"

namespace skinlab::viewer {

class WeightsPrecompute {
 public:
  // Computes into `cache` (shared with whatever else computes into it: the loads' hooks).
  explicit WeightsPrecompute(std::shared_ptr<const WeightsCache> cache = std::make_shared<const WeightsCache>());
  ~WeightsPrecompute();  // waits for the worker (the computation cannot be interrupted)
  WeightsPrecompute(const WeightsPrecompute&) = delete;
  WeightsPrecompute& operator=(const WeightsPrecompute&) = delete;

  // The viewer's weights cache, shared with whatever computes into it beside this
  // object (a load's hook for a mesh without weights of its own: ViewerApp::add_slot).
  const std::shared_ptr<const WeightsCache>& cache() const { return cache_; }

  // `model`'s weights by `method` when they are computed. If not, starts computing
  // them unless a computation is under way (then they come next) and returns null:
  // on a worker thread (on a copy of the model) from background_vertices vertices,
  // else at once on this thread. Allocates nothing once ready (a known model is
  // recognised by address, buffers and size). A computation that failed stays
  // failed for that model (error()), returning null.
  // `label` names the model in the lines printed (the MODEL as given).
  std::shared_ptr<const ComputedWeights> ready(const Model& model, WeightMethod method, const std::string& label);
  // Takes in the worker's result once it has finished (then ready() gives it): once
  // a frame, before the frame's ready() calls, so that a computation started in a
  // frame is announced ready in a later one.
  void poll();
  // Past this many vertices, on the worker (the cats take 0.04 to 0.2 s at once).
  std::size_t background_vertices = 20000;

  // The computation under way (until the poll() after it finished): its method,
  // how long it has run, and the model's vertices.
  bool running() const { return worker_.joinable(); }
  std::optional<WeightMethod> running_method() const;
  double running_seconds() const;
  std::size_t running_vertices() const { return running() ? computing_.vertices : 0; }

  // Why `model`'s weights by `method` could not be computed, or empty.
  const std::string& error(const Model& model, WeightMethod method) const;

  // What happened since the last call, in order, once each: a computation started on
  // the worker, or weights became ready (computed, or found computed on load), or a
  // computation failed (`error` says why).
  struct Event {
    enum class Kind { computing, ready, failed };
    Kind kind;
    WeightMethod method;
    std::string label;
    std::string error;
  };
  std::optional<Event> take_event();

 private:
  struct Known {
    const Model* model = nullptr;
    const void* positions = nullptr;
    const void* indices = nullptr;
    std::size_t vertices = 0;
    WeightMethod method = WeightMethod::heat;
    bool operator==(const Known&) const = default;
  };
  struct Result {
    Known known;
    std::shared_ptr<const ComputedWeights> weights;  // null when it failed
    std::string error;
  };
  static Known known_of(const Model& model, WeightMethod method);
  const Result* find(const Known& known) const;
  void keep(Result result, const std::string& label);

  struct Shared {
    std::atomic<bool> finished{false};
    Result result;  // written by the worker before `finished`
  };
  std::shared_ptr<const WeightsCache> cache_;
  std::vector<Result> results_;  // the latest last, a few kept
  std::vector<Event> events_;
  std::shared_ptr<Shared> shared_;
  std::thread worker_;
  Known computing_;
  std::string computing_label_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace skinlab::viewer
