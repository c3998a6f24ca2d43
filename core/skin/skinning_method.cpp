#include "core/skin/skinning_method.hpp"

namespace skinlab {

const char* skinning_method_name(SkinningMethod method) {
  switch (method) {
    case SkinningMethod::linear_blend: return "lbs";
    case SkinningMethod::dual_quaternion: return "dqs";
    case SkinningMethod::centres_of_rotation: return "cor";
  }
  return "?";
}

const char* skinning_method_title(SkinningMethod method) {
  switch (method) {
    case SkinningMethod::linear_blend: return "linear blend";
    case SkinningMethod::dual_quaternion: return "dual quaternion";
    case SkinningMethod::centres_of_rotation: return "centres of rotation";
  }
  return "?";
}

std::optional<SkinningMethod> parse_skinning_method(std::string_view name) {
  for (const SkinningMethod m : kSkinningMethods)
    if (name == skinning_method_name(m)) return m;
  return std::nullopt;
}

std::string skinning_method_names() {
  std::string names;
  const std::size_t n = std::size(kSkinningMethods);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) names += i + 1 == n ? " or " : ", ";
    names += skinning_method_name(kSkinningMethods[i]);
  }
  return names;
}

}  // namespace skinlab
