#pragma once
// The weight sets the viewer offers every model (the panel's "weights: own | heat |
// geodesic", --weights, --split-weights): the model's own (the cylinder's: its
// rigid, linear or smooth mode), or those an automatic method computes from its
// mesh and skeleton (core/rig/weight_method.hpp), one set per method.
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "core/rig/weight_method.hpp"

namespace skinlab::viewer {

struct WeightSet {
  std::optional<WeightMethod> method;  // empty: the model's own
  bool own() const { return !method; }
  constexpr bool operator==(const WeightSet&) const = default;
};

// own, then each method of kWeightMethods in its order.
inline constexpr auto kWeightSets = [] {
  std::array<WeightSet, 1 + std::size(kWeightMethods)> sets{};
  for (std::size_t i = 0; i < std::size(kWeightMethods); ++i) sets[i + 1].method = kWeightMethods[i];
  return sets;
}();

// "own", "heat", "geodesic".
const char* weight_set_name(WeightSet set);
// Its place in kWeightSets.
std::size_t weight_set_index(WeightSet set);
// "own, heat or geodesic": for messages.
std::string weight_set_names();
// A name of kWeightSets; UsageError naming `option` otherwise.
WeightSet parse_weight_set(const std::string& option, const std::string& text);

}  // namespace skinlab::viewer
