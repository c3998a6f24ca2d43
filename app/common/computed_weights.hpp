#pragma once
// --weights as skinlab-cli reads it, for every model: `own` (the default: the
// model's own weights, the cylinder's the mode --band and its default choose), an
// automatic method (core/rig/weight_method.hpp: heat, geodesic), or one of the
// cylinder's modes (rigid, linear, smooth; the cylinder only). And the one function
// that computes a model's weights, with the explicit cache that keeps them.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/model_loader.hpp"
#include "core/model/cylinder.hpp"
#include "core/model/derived_cache.hpp"
#include "core/rig/weight_method.hpp"

namespace skinlab {

struct WeightsChoice {
  std::string name = "own";                 // as given
  std::optional<CylinderWeights> cylinder;  // a cylinder mode
  std::optional<WeightMethod> computed;     // an automatic method
};

// "own", "heat", "geodesic", "rigid", "linear" or "smooth"; UsageError naming --weights otherwise.
WeightsChoice parse_weights_choice(const std::string& text);
// A comma-separated list of them, each once, in the order given.
std::vector<WeightsChoice> parse_weights_list(const std::string& text);
// "own, heat, geodesic (the cylinder also rigid, linear, smooth)", for messages; or
// joined by `separator` ("own|heat|geodesic|rigid|linear|smooth"), for usage lines.
std::string weights_choice_names(std::string_view separator = {});

// Weights computed for models, kept by what they come from: the mesh's positions and
// triangles, the skeleton's parents and bind frames, and the method (the thread count
// changes nothing). A DerivedCache (core/model/derived_cache.hpp), as the centres of
// rotation's CentresCache is: an object its owner holds and passes down (the
// viewer, per model and method; a command's run), never process-wide. Thread-safe.
class WeightsCache {
 public:
  explicit WeightsCache(std::size_t capacity = 8) : cache_(capacity) {}
  // The weights kept for `model` by `method`, or null; never computes.
  std::shared_ptr<const ComputedWeights> find(const Model& model, WeightMethod method) const;
  // How many lookups so far (each fingerprints the mesh): for the tests.
  std::size_t lookups() const { return cache_.lookups(); }

 private:
  friend std::shared_ptr<const ComputedWeights> computed_weights(const Model&, WeightMethod, const WeightsCache*);
  DerivedCache<ComputedWeights> cache_;
};

// The weights of `model` by `method`: those `cache` keeps (when given), else computed
// now on the machine's threads (and kept there). Every command and the viewer
// compute weights here. Throws Error as core/rig does.
std::shared_ptr<const ComputedWeights> computed_weights(const Model& model, WeightMethod method,
                                                        const WeightsCache* cache = nullptr);

// The model's own weights where it has them (a row per vertex), else `method`'s,
// computed and kept in `cache`: a mesh without weights of its own (an OBJ without sk
// lines, with --skeleton) as the viewer loads it under --weights METHOD.
WeightsFromModel own_weights_or(WeightMethod method, std::shared_ptr<const WeightsCache> cache);

// `request` set up to give its model `choice`'s weights: a cylinder mode sets the
// cylinder's (UsageError for another model), a method computes them on load (kept
// in `cache` when given).
void apply_weights_choice(ModelRequest& request, const WeightsChoice& choice, const WeightsCache* cache = nullptr);

}  // namespace skinlab
