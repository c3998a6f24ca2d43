#include "app/viewer/weights_precompute.hpp"

#include <exception>

namespace skinlab::viewer {

namespace {

constexpr std::size_t kResultsKept = 8;  // two halves' sets over a few models

}  // namespace

WeightsPrecompute::WeightsPrecompute(std::shared_ptr<const WeightsCache> cache) : cache_(std::move(cache)) {}

WeightsPrecompute::~WeightsPrecompute() {
  if (worker_.joinable()) worker_.join();
}

WeightsPrecompute::Known WeightsPrecompute::known_of(const Model& model, WeightMethod method) {
  return {&model, model.mesh.positions.data(), model.mesh.indices.data(), model.mesh.vertex_count(), method};
}

const WeightsPrecompute::Result* WeightsPrecompute::find(const Known& known) const {
  for (const Result& r : results_)
    if (r.known == known) return &r;
  return nullptr;
}

void WeightsPrecompute::keep(Result result, const std::string& label) {
  if (results_.size() == kResultsKept) results_.erase(results_.begin());
  events_.push_back(
      {result.weights ? Event::Kind::ready : Event::Kind::failed, result.known.method, label, result.error});
  results_.push_back(std::move(result));
}

void WeightsPrecompute::poll() {
  if (!worker_.joinable()) return;
  const bool finished = shared_->finished.load(std::memory_order_acquire);  // then the progress is final
  const WeightsProgress::State p = shared_->progress.state();
  // Every quarter passed since the last poll, each an event (a slow frame may see several at once).
  for (int next = percent_reported_ + kProgressStep; next <= 100 && p.fraction * 100.0f >= static_cast<float>(next);
       next += kProgressStep) {
    events_.push_back({Event::Kind::progress, computing_.method, computing_label_, {}, next, p.phase});
    percent_reported_ = next;
  }
  if (!finished) return;
  worker_.join();
  keep(std::move(shared_->result), computing_label_);
}

std::shared_ptr<const ComputedWeights> WeightsPrecompute::ready(const Model& model, WeightMethod method,
                                                                const std::string& label) {
  const Known known = known_of(model, method);
  if (const Result* r = find(known)) return r->weights;
  if (worker_.joinable()) return nullptr;          // under way (for this model or another: then this one next)
  if (auto found = cache_->find(model, method)) {  // computed on load (a mesh without weights of its own)
    keep({known, found, {}}, label);
    return found;
  }
  const auto compute = [cache = cache_, known](const Model& m, WeightsProgress* progress) {
    Result r{known, nullptr, {}};
    try {
      r.weights = computed_weights(m, known.method, cache.get(), progress);
    } catch (const std::exception& e) {
      r.error = std::string(weight_method_name(known.method)) + " weights: " + e.what();
    }
    return r;
  };
  if (model.mesh.vertex_count() < background_vertices) {
    keep(compute(model, nullptr), label);
    return results_.back().weights;
  }
  shared_ = std::make_shared<Shared>();
  computing_ = known;
  computing_label_ = label;
  started_ = std::chrono::steady_clock::now();
  percent_reported_ = 0;
  events_.push_back({Event::Kind::computing, method, label, {}});
  // The worker owns a copy of the model and a share of the state: nothing it touches is the caller's.
  worker_ = std::thread([shared = shared_, copy = std::make_shared<const Model>(model), compute] {
    shared->result = compute(*copy, &shared->progress);
    shared->finished.store(true, std::memory_order_release);
  });
  return nullptr;
}

std::optional<WeightMethod> WeightsPrecompute::running_method() const {
  return worker_.joinable() ? std::optional<WeightMethod>(computing_.method) : std::nullopt;
}

double WeightsPrecompute::running_seconds() const {
  return worker_.joinable() ? std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() : 0.0;
}

WeightsProgress::State WeightsPrecompute::running_progress() const {
  return worker_.joinable() ? shared_->progress.state() : WeightsProgress::State{};
}

const std::string& WeightsPrecompute::error(const Model& model, WeightMethod method) const {
  static const std::string none;
  const Result* r = find(known_of(model, method));
  return r ? r->error : none;
}

std::optional<WeightsPrecompute::Event> WeightsPrecompute::take_event() {
  if (events_.empty()) return std::nullopt;
  Event e = std::move(events_.front());
  events_.erase(events_.begin());
  return e;
}

}  // namespace skinlab::viewer
