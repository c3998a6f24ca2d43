#pragma once
// How vertices are deformed: the one list of skinning methods, with the names that the
// command line (--method), the JSON reports and the panel use for them.
#include <optional>
#include <string>
#include <string_view>

namespace skinlab {

enum class SkinningMethod {
  linear_blend,     // "lbs": the lab sheet's blend of skinning matrices, the reference
  dual_quaternion,  // "dqs": a blend of unit dual quaternions (rigid, keeps volume at twists)
  centres_of_rotation,  // "cor": quaternions blended about a per-vertex centre (Le and Hodgins 2016)
};

inline constexpr SkinningMethod kSkinningMethods[] = {SkinningMethod::linear_blend, SkinningMethod::dual_quaternion,
                                                      SkinningMethod::centres_of_rotation};

// "lbs", "dqs", "cor": what --method takes and what reports print.
const char* skinning_method_name(SkinningMethod method);
// "linear blend", "dual quaternion", "centres of rotation": for people (panel, labels).
const char* skinning_method_title(SkinningMethod method);
// The method named `name` (as skinning_method_name gives it), or nothing.
std::optional<SkinningMethod> parse_skinning_method(std::string_view name);
// "lbs, dqs or cor": the accepted names, for messages.
std::string skinning_method_names();

}  // namespace skinlab
