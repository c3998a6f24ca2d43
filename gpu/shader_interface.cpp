#include "gpu/shader_interface.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <span>
#include <vector>

#include "core/skin/dual_quaternion_skinning.hpp"

namespace skinlab::gpu {

namespace {

// Constants numbered from 0 in their list's order, and their macros' prefix.
struct ConstantGroup {
  const char* prefix;
  std::span<const char* const> names;
};

std::string make_defines() {
  const ConstantGroup groups[] = {
      {"A_", attribute::kNames}, {"A_OVERLAY_", overlay_attribute::kNames}, {"COLOURING_", colouring_mode::kNames}};
  std::string text;
  for (const ConstantGroup& group : groups)
    for (std::size_t i = 0; i < group.names.size(); ++i)
      text += "#define " + std::string(group.prefix) + uniform_macro(group.names[i]) + " " + std::to_string(i) + "\n";
  // The influences: their count, and the type of the attributes past the fourth.
  text += "#define MAX_INFLUENCES " + std::to_string(kMaxInfluences) + "\n";
  text += "#define JOINTS_B_TYPE ivec" + std::to_string(kInfluencesB) + "\n";
  text += "#define WEIGHTS_B_TYPE vec" + std::to_string(kInfluencesB) + "\n";
  // The hemisphere tie of the rotation blends (core's kHemisphereTie), exactly as a float.
  char tie[64];
  std::snprintf(tie, sizeof tie, "#define HEMISPHERE_TIE %.9e\n", static_cast<double>(kHemisphereTie));
  text += tie;
  // Each uniform once (programs share some names), in the order first declared.
  std::vector<std::string> uniforms(std::begin(kMeshUniformNames), std::end(kMeshUniformNames));
  uniforms.insert(uniforms.end(), std::begin(skinning_uniform::kAll), std::end(skinning_uniform::kAll));
  uniforms.insert(uniforms.end(), std::begin(ground_uniform::kAll), std::end(ground_uniform::kAll));
  uniforms.insert(uniforms.end(), std::begin(overlay_uniform::kAll), std::end(overlay_uniform::kAll));
  for (std::size_t i = 0; i < uniforms.size(); ++i)
    if (std::find(uniforms.begin(), uniforms.begin() + static_cast<std::ptrdiff_t>(i), uniforms[i]) ==
        uniforms.begin() + static_cast<std::ptrdiff_t>(i))
      text += "#define " + uniform_macro(uniforms[i].c_str()) + " " + uniforms[i] + "\n";
  return text;
}

}  // namespace

std::string uniform_macro(const char* name) {
  std::string macro(name);
  for (char& c : macro) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return macro;
}

const std::string& shader_interface_defines() {
  static const std::string defines = make_defines();
  return defines;
}

}  // namespace skinlab::gpu
