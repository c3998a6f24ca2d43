#pragma once
// The split view's vocabulary: its two halves draw the same pose with the same
// camera and differ in exactly one setting, chosen in one place (the panel's
// "halves differ in", or the command line's --split-methods / --split-weights):
// the skinning method (LBS | DQS, ...) or the weight set (own | heat, ...). Every
// other setting a half takes from the one view's (ViewSettings).
//
// A new kind of split (issue 32's student | reference) is one more SplitSetting with
// its row in kSplitSettings, its field in ViewHalf (what a half draws with), its pair
// of values in ViewSettings and its cases in the switches over SplitSetting, which
// the compiler's -Wswitch lists: view_halves (view_settings.cpp), split_half_label
// (below) and the panel's pair choice (ui/method_comparison_panel.cpp). What draws a
// half reads ViewHalf only.
#include <cstddef>
#include <string>
#include <vector>

#include "app/viewer/weight_set.hpp"
#include "core/skin/skinning_method.hpp"

namespace skinlab::viewer {

enum class SplitSetting { method, weights, lab };

struct SplitSettingInfo {
  SplitSetting setting;
  const char* name;    // the panel's "halves differ in" choice: "method", "weights"
  const char* option;  // the command line's form: "--split-methods"
};
inline constexpr SplitSettingInfo kSplitSettings[] = {
    {SplitSetting::method, "method", "--split-methods"},
    {SplitSetting::weights, "weights", "--split-weights"},
    {SplitSetting::lab, "code", "--lab"},  // yours | reference, in lab mode only
};
const SplitSettingInfo& split_setting_info(SplitSetting setting);

// What one view draws with: a half of the split view, or the one view.
struct ViewHalf {
  SkinningMethod method = SkinningMethod::linear_blend;
  WeightSet weights;
  int lab_side = -1;  // --lab: 0 the student's pipeline, 1 the reference's; -1 not the lab's
};

// A half's label over the split view, in the setting the halves differ in: what it
// draws (`drawn`) and, while that is a stand-in, what it will (`wanted`): "dual
// quaternion (dqs)", "linear blend (lbs), until cor is ready", "heat weights", "own
// weights, until heat is ready". Written into `out` (of `size` chars, cut to fit):
// no allocation, once a frame.
void split_half_label(SplitSetting differs, const ViewHalf& drawn, const ViewHalf& wanted, char* out, std::size_t size);

// The method pairs, left | right, as the panel offers them.
struct MethodPair {
  SkinningMethod left, right;
  const char* label;  // "LBS | DQS"
};
inline constexpr MethodPair kSplitPairs[] = {
    {SkinningMethod::linear_blend, SkinningMethod::dual_quaternion, "LBS | DQS"},
    {SkinningMethod::dual_quaternion, SkinningMethod::centres_of_rotation, "DQS | CoR"},
    {SkinningMethod::linear_blend, SkinningMethod::centres_of_rotation, "LBS | CoR"},
};

// --split-methods A,B: two different method names (skinning_method_name), left
// then right; UsageError otherwise.
MethodPair parse_split_methods(const std::string& text);

// The weight set pairs, left | right, as the panel offers them: every two of
// kWeightSets in its order ("own | heat", "own | geodesic", "heat | geodesic").
struct WeightSetPair {
  WeightSet left, right;
  std::string label;
};
const std::vector<WeightSetPair>& weight_set_pairs();

// --split-weights A,B: two different weight sets (own, heat, geodesic), left then
// right; UsageError otherwise.
WeightSetPair parse_split_weights(const std::string& text);

}  // namespace skinlab::viewer
