#include "app/common/computed_weights.hpp"

#include "app/common/usage_error.hpp"
#include "core/model/fingerprint.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab {

namespace {

// Every input of compute_weights that changes its result.
std::uint64_t weights_key(const Model& model, WeightMethod method) {
  Fingerprint f(0x3e1647);  // not a centres key
  f.add(model.mesh.positions).add(model.mesh.indices).add(model.skeleton.parents).add(model.bind_global);
  return f.add(weight_method_name(method)).value();
}

}  // namespace

WeightsChoice parse_weights_choice(const std::string& text) {
  WeightsChoice c;
  c.name = text;
  if (text == "own") return c;
  if ((c.computed = parse_weight_method(text))) return c;
  for (const CylinderWeights w : kCylinderWeights)
    if (text == to_string(w)) {
      c.cylinder = w;
      return c;
    }
  throw UsageError("--weights: unknown weights '" + text + "' (expected " + weights_choice_names() + ")");
}

std::vector<WeightsChoice> parse_weights_list(const std::string& text) {
  std::vector<WeightsChoice> list;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    WeightsChoice c = parse_weights_choice(text.substr(start, comma - start));
    for (const WeightsChoice& seen : list)
      if (seen.name == c.name) throw UsageError("--weights names " + c.name + " twice");
    list.push_back(std::move(c));
    start = comma + 1;
  }
  return list;
}

std::string weights_choice_names(std::string_view separator) {
  if (!separator.empty())
    return "own" + std::string(separator) + weight_method_names(separator) + std::string(separator) +
           cylinder_weights_names(separator);
  return "own, " + weight_method_names(", ") + " (the cylinder also " + cylinder_weights_names(", ") + ")";
}

void apply_weights_choice(ModelRequest& request, const WeightsChoice& choice, const WeightsCache* cache) {
  request.weights = nullptr;
  if (choice.cylinder) {
    if (request.model != "cylinder")
      throw UsageError("--weights " + choice.name + " is one of the cylinder's modes: " +
                       (request.model.empty() ? std::string("this model") : request.model) + " takes own, " +
                       weight_method_names());
    request.cylinder.weights = *choice.cylinder;
  }
  if (choice.computed) {
    const WeightMethod method = *choice.computed;
    request.weights = [method, cache](const Model& model) { return computed_weights(model, method, cache)->weights; };
  }
}

WeightsFromModel own_weights_or(WeightMethod method, std::shared_ptr<const WeightsCache> cache) {
  return [method, cache = std::move(cache)](const Model& model) {
    if (model.weights.vertex_count() == model.mesh.vertex_count()) return model.weights;
    return computed_weights(model, method, cache.get())->weights;
  };
}

std::shared_ptr<const ComputedWeights> WeightsCache::find(const Model& model, WeightMethod method) const {
  return cache_.find(weights_key(model, method));
}

std::shared_ptr<const ComputedWeights> computed_weights(const Model& model, WeightMethod method,
                                                        const WeightsCache* cache, WeightsProgress* progress) {
  const auto compute = [&] {
    return compute_weights(model.mesh, model.skeleton.parents, model.bind_global, method,
                           ThreadPool::hardware_threads(), progress);
  };
  if (!cache) return std::make_shared<const ComputedWeights>(compute());
  auto weights = cache->cache_.get(weights_key(model, method), compute);
  if (progress) progress->finish();  // found in the cache: nothing left to do
  return weights;
}

}  // namespace skinlab
