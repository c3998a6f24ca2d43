#include "gpu/shader_interface.hpp"

#include <utility>

namespace skinlab::gpu {

namespace {

std::string make_defines() {
  // Grouped by what they are; each name beside its C++ constant.
  const std::pair<const char*, long> constants[] = {
      {"A_POSITION", attribute::position},   {"A_NORMAL", attribute::normal},       {"A_UV", attribute::uv},
      {"A_JOINTS_A", attribute::joints_a},   {"A_JOINTS_B", attribute::joints_b},   {"A_WEIGHTS_A", attribute::weights_a},
      {"A_WEIGHTS_B", attribute::weights_b}, {"A_OVERLAY_POSITION", overlay_attribute::position},
      {"A_OVERLAY_COLOUR", overlay_attribute::colour},
      {"COLOURING_SHADED", colouring_mode::shaded}, {"COLOURING_WEIGHTS", colouring_mode::weights},
      {"COLOURING_HEATMAP", colouring_mode::heatmap}, {"COLOURING_FLAT", colouring_mode::flat},
  };
  std::string text;
  for (const auto& [name, value] : constants) text += "#define " + std::string(name) + " " + std::to_string(value) + "\n";
  return text;
}

}  // namespace

const std::string& shader_interface_defines() {
  static const std::string defines = make_defines();
  return defines;
}

}  // namespace skinlab::gpu
