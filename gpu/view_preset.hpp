#pragma once
// The named directions a camera looks from (Blender's numpad views: 1 front,
// 3 side, 7 top, 5 here the three-quarter view), for the viewer's keys and
// buttons and `skinlab-cli render --view`: one table, one parser.
#include <optional>
#include <string>
#include <string_view>

namespace skinlab::gpu {

enum class ViewPreset { front, side, top, three_quarter };
inline constexpr ViewPreset kViewPresets[] = {ViewPreset::front, ViewPreset::side, ViewPreset::top,
                                              ViewPreset::three_quarter};

// The camera's turn (OrbitCamera's yaw about +y and pitch, in degrees).
struct ViewDirection {
  float yaw_degrees = 45.0f;
  float pitch_degrees = 25.0f;
};

// front: from +z (yaw 0, pitch 0); side: from +x (yaw 90); top: from above
// (pitch 89, the orbit camera's limit, so "up" stays defined); three_quarter:
// yaw 45, pitch 25, the home view.
ViewDirection view_direction(ViewPreset preset);
std::string_view view_preset_name(ViewPreset preset);  // "front", "side", "top", "three-quarter"
std::optional<ViewPreset> parse_view_preset(std::string_view name);
// "front, side, top or three-quarter", or joined by `separator` ("front|side|top|three-quarter").
std::string view_preset_names(std::string_view separator = {});

}  // namespace skinlab::gpu
