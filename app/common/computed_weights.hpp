#pragma once
// --weights as skinlab-cli reads it, for every model: `own` (the default: the
// model's own weights, the cylinder's the mode --band and its default choose), an
// automatic method (core/rig/weight_method.hpp: heat, geodesic), or one of the
// cylinder's modes (rigid, linear, smooth; the cylinder only). And the one function
// that computes a model's weights on load.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/model_loader.hpp"
#include "core/model/cylinder.hpp"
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

// `request` set up to give its model `choice`'s weights: a cylinder mode sets the
// cylinder's (UsageError for another model), a method computes them on load.
void apply_weights_choice(ModelRequest& request, const WeightsChoice& choice);

// The weights of `model` by `method`, computed now on the machine's threads. Every
// command that computes weights comes here: the explicit cache that holds the
// centres of rotation is to hold these too, under this function.
ComputedWeights computed_weights(const Model& model, WeightMethod method);

}  // namespace skinlab
