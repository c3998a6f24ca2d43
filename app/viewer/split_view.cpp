#include "app/viewer/split_view.hpp"

#include <array>
#include <cstdio>

#include "app/common/option_values.hpp"
#include "app/common/usage_error.hpp"

namespace skinlab::viewer {

namespace {

// `text` as "left,right", each read by `parse`, two different values of `option`
// (`example` shows one).
template <class Parse>
auto two_values(const char* option, const std::string& text, const char* what, const char* example, Parse parse) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw UsageError(std::string(option) + " expects two " + what + ", left,right (such as " + example + "), not '" +
                     text + "'");
  const std::array values{parse(text.substr(0, comma)), parse(text.substr(comma + 1))};
  if (values[0] == values[1])
    throw UsageError(std::string(option) + " expects two different " + what + ", not '" + text + "'");
  return values;
}

}  // namespace

const SplitSettingInfo& split_setting_info(SplitSetting setting) {
  for (const SplitSettingInfo& info : kSplitSettings)
    if (info.setting == setting) return info;
  return kSplitSettings[0];
}

void split_half_label(SplitSetting differs, const ViewHalf& drawn, const ViewHalf& wanted, char* out,
                      std::size_t size) {
  switch (differs) {
    case SplitSetting::method:
      std::snprintf(out, size, "%s (%s)%s", skinning_method_title(drawn.method), skinning_method_name(drawn.method),
                    drawn.method == wanted.method ? "" : ", until cor is ready");
      return;
    case SplitSetting::weights:
      if (drawn.weights == wanted.weights) std::snprintf(out, size, "%s weights", weight_set_name(drawn.weights));
      else
        std::snprintf(out, size, "%s weights, until %s is ready", weight_set_name(drawn.weights),
                      weight_set_name(wanted.weights));
      return;
    case SplitSetting::lab: std::snprintf(out, size, "%s", drawn.lab_side == 0 ? "yours" : "reference"); return;
  }
}

MethodPair parse_split_methods(const std::string& text) {
  const auto v = two_values("--split-methods", text, "methods", "dqs,cor", parse_method);
  return {v[0], v[1], ""};
}

const std::vector<WeightSetPair>& weight_set_pairs() {
  static const std::vector<WeightSetPair> pairs = [] {
    std::vector<WeightSetPair> out;
    for (std::size_t i = 0; i < kWeightSets.size(); ++i)
      for (std::size_t j = i + 1; j < kWeightSets.size(); ++j)
        out.push_back({kWeightSets[i], kWeightSets[j],
                       std::string(weight_set_name(kWeightSets[i])) + " | " + weight_set_name(kWeightSets[j])});
    return out;
  }();
  return pairs;
}

WeightSetPair parse_split_weights(const std::string& text) {
  const auto v = two_values("--split-weights", text, "weight sets", "own,heat",
                            [](const std::string& name) { return parse_weight_set("--split-weights", name); });
  return {v[0], v[1], std::string(weight_set_name(v[0])) + " | " + weight_set_name(v[1])};
}

}  // namespace skinlab::viewer
