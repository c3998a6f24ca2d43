#include "app/viewer/weight_set.hpp"

#include "app/common/usage_error.hpp"

namespace skinlab::viewer {

const char* weight_set_name(WeightSet set) { return set.method ? weight_method_name(*set.method) : "own"; }

std::size_t weight_set_index(WeightSet set) {
  for (std::size_t i = 0; i < kWeightSets.size(); ++i)
    if (kWeightSets[i] == set) return i;
  return 0;
}

std::string weight_set_names() { return "own, " + weight_method_names(); }

WeightSet parse_weight_set(const std::string& option, const std::string& text) {
  if (text == "own") return {};
  if (const auto method = parse_weight_method(text)) return {method};
  throw UsageError(option + ": '" + text + "' is not a weight set (" + weight_set_names() + ")");
}

}  // namespace skinlab::viewer
