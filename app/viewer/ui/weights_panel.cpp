#include "app/viewer/ui/weights_panel.hpp"

#include <cstdio>

#include <imgui.h>

namespace skinlab::viewer {

void weights_choice(ViewerApp& app) {
  const int current = app.current();
  if (current < 0 || !app.slot(current).model) return;
  const Model& own = *app.slot(current).model;
  ViewSettings& s = app.settings();
  ImGui::PushID("weight sets");
  ImGui::TextUnformatted("weights:");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "own: the model's (the cylinder's: its mode below); computed from its mesh and skeleton: "
        "heat, bone heat (Baran and Popovic 2007); geodesic, geodesic voxel binding (Dionne and de Lasa "
        "2013)");
  for (const WeightSet set : kWeightSets) {
    ImGui::SameLine();
    if (ImGui::RadioButton(weight_set_name(set), s.weights == set)) s.weights = set;
  }
  ImGui::PopID();
  // The views draw the own weights meanwhile (ViewerApp::drawn_halves).
  const WeightsPrecompute& w = app.weights_precompute();
  if (const auto method = w.running_method()) {
    ImGui::Text("computing %s weights (%zu vertices)... %.1f s", weight_method_name(*method), w.running_vertices(),
                w.running_seconds());
    const WeightsProgress::State p = w.running_progress();
    char overlay[64];  // on the stack: the panel allocates nothing per frame
    std::snprintf(overlay, sizeof overlay, "%s %.0f%%", weights_phase_name(p.phase),
                  static_cast<double>(p.fraction) * 100.0);
    ImGui::ProgressBar(p.fraction, ImVec2(-1.0f, 0.0f), overlay);
  }
  for (const WeightMethod method : kWeightMethods)
    if (const std::string& error = w.error(own, method); !error.empty())
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error.c_str());
}

}  // namespace skinlab::viewer
