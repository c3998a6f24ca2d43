#include "gpu/view_preset.hpp"

#include "core/names.hpp"

namespace skinlab::gpu {

namespace {
struct PresetRow {
  ViewPreset preset;
  std::string_view name;
  ViewDirection direction;
};
constexpr PresetRow kRows[] = {
    {ViewPreset::front, "front", {0.0f, 0.0f}},
    {ViewPreset::side, "side", {90.0f, 0.0f}},
    {ViewPreset::top, "top", {0.0f, 89.0f}},
    {ViewPreset::three_quarter, "three-quarter", {45.0f, 25.0f}},
};
const PresetRow& row_of(ViewPreset p) { return kRows[static_cast<int>(p)]; }
}  // namespace

ViewDirection view_direction(ViewPreset preset) { return row_of(preset).direction; }
std::string_view view_preset_name(ViewPreset preset) { return row_of(preset).name; }

std::optional<ViewPreset> parse_view_preset(std::string_view name) {
  for (const PresetRow& r : kRows)
    if (r.name == name) return r.preset;
  return std::nullopt;
}

std::string view_preset_names(std::string_view separator) {
  std::vector<std::string_view> names;
  for (const PresetRow& r : kRows) names.push_back(r.name);
  return joined_names(names, separator);
}

}  // namespace skinlab::gpu
