#include "app/viewer/ui/method_comparison_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "app/viewer/ui/text_fit.hpp"

namespace skinlab::viewer {

namespace {

// The cylinder's cross-section at its middle joint, as `measure` takes it.
std::optional<float> section_height(const ViewerApp& app) {
  if (app.current() < 0 || !app.slot(app.current()).is_cylinder()) return std::nullopt;
  return 0.5f * app.cylinder_params().length;
}

ImU32 method_colour(SkinningMethod m) {
  const glm::vec3 c = skinning_method_info(m).colour;  // the CLI plot's colours
  return IM_COL32(static_cast<int>(255 * c.r), static_cast<int>(255 * c.g), static_cast<int>(255 * c.b), 255);
}

// The three measures of the current pose, one column per method on screen.
void current_table(ViewerApp& app, const Model& model, int clip, double frame, double now) {
  const ScreenMethods shown = methods_on_screen(app.settings());
  if (!ImGui::BeginTable("##current", static_cast<int>(shown.size()) + 1, ImGuiTableFlags_SizingFixedFit)) return;
  ImGui::TableSetupColumn("this pose");
  for (const SkinningMethod m : shown) ImGui::TableSetupColumn(skinning_method_name(m));
  ImGui::TableHeadersRow();
  const std::optional<float> height = section_height(app);
  for (const Measure measure : kMeasures) {
    if (measure == Measure::radius_ratio && !height) continue;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(measure_name(measure));
    for (const SkinningMethod m : shown) {
      ImGui::TableNextColumn();
      try {
        const DeformationMeasures& d =
            app.comparison().current(model, app.pose(), m, clip, frame, height, app.centres_precompute().source(), now);
        if (const auto v = measure_value(d, measure)) ImGui::Text("%.4f", *v);
      } catch (const std::exception&) {
        ImGui::TextUnformatted("refused");
      }
    }
  }
  ImGui::EndTable();
}

// The chosen measure over the clip, one PlotLines per method on screen on one
// scale, with a line at the current frame.
void clip_plots(ViewerApp& app, const Model& model, int clip, double frame) {
  static int chosen = 0;
  const std::optional<float> height = section_height(app);
  const int measures = height ? 3 : 2;
  chosen = std::min(chosen, measures - 1);
  const char* names[] = {measure_name(Measure::edge_change), measure_name(Measure::volume_ratio),
                         measure_name(Measure::radius_ratio)};
  ImGui::Combo("over the clip", &chosen, names, measures);
  const auto measure = static_cast<Measure>(chosen);
  const ClipComparison& c = app.comparison().over_clip(model, clip, height, app.centres_precompute().source());
  const std::array<float, 2> range = app.comparison().range(measure);
  for (const SkinningMethod m : methods_on_screen(app.settings())) {
    const std::vector<float>& values = app.comparison().curve(m, measure);
    if (values.empty()) continue;
    // The data's least and greatest (the plot's scale, shared by the methods, is padded).
    const std::array<float, 2> extent = app.comparison().extent(m, measure);
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%s  %.4g .. %.4g", skinning_method_name(m), extent[0], extent[1]);
    // The panel's width, the method named in the label over the plot (a label beside
    // it would take the plot's room); ImGui centres that label and clips it to the plot.
    ImGui::PushStyleColor(ImGuiCol_PlotLines, method_colour(m));
    ImGui::PushID(static_cast<int>(m));
    // The width given, not -FLT_MIN: PlotLines (1.86) takes a negative width as none.
    ImGui::PlotLines("##over the clip", values.data(), static_cast<int>(values.size()), 0, overlay, range[0], range[1],
                     ImVec2(ImGui::GetContentRegionAvail().x, 60.0f));
    ImGui::PopID();
    ImGui::PopStyleColor();
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const ImVec2 pad = ImGui::GetStyle().FramePadding;
    check_fits("methods compared plot label", ImGui::CalcTextSize(overlay).x > hi.x - lo.x - 2.0f * pad.x);
    // The marker: where the current frame falls along the plot (its inner width).
    const float t = c.frame_count > 1 ? static_cast<float>(frame / (c.frame_count - 1)) : 0.0f;
    const float x = lo.x + pad.x + std::clamp(t, 0.0f, 1.0f) * (hi.x - lo.x - 2.0f * pad.x);
    ImGui::GetWindowDrawList()->AddLine(ImVec2(x, lo.y), ImVec2(x, hi.y), IM_COL32(255, 255, 255, 200), 1.5f);
  }
  ImGui::TextWrapped("%s, %d frames; marker: frame %.2f", measure_axis_label(measure), c.frame_count, frame);
  check_text_fits("methods compared caption");
}

}  // namespace

namespace {

// ImGui::Combo's getter for the weight set pairs: no strings built per frame.
bool weight_pair_label(void*, int i, const char** out) {
  *out = weight_set_pairs()[static_cast<std::size_t>(i)].label.c_str();
  return true;
}

}  // namespace

void split_pair_controls(ViewSettings& settings) {
  ImGui::SetNextItemWidth(130.0f);
  switch (settings.split_differs) {
    case SplitSetting::method: {
      int current = 0;
      for (int i = 0; i < static_cast<int>(std::size(kSplitPairs)); ++i)
        if (kSplitPairs[i].left == settings.split_left && kSplitPairs[i].right == settings.split_right) current = i;
      const char* labels[std::size(kSplitPairs)];
      for (std::size_t i = 0; i < std::size(kSplitPairs); ++i) labels[i] = kSplitPairs[i].label;
      if (ImGui::Combo("##split pair", &current, labels, static_cast<int>(std::size(kSplitPairs)))) {
        settings.split_left = kSplitPairs[current].left;
        settings.split_right = kSplitPairs[current].right;
      }
      break;
    }
    case SplitSetting::weights: {
      const std::vector<WeightSetPair>& pairs = weight_set_pairs();
      int current = 0;
      for (int i = 0; i < static_cast<int>(pairs.size()); ++i)
        if (pairs[static_cast<std::size_t>(i)].left == settings.split_weights[0] &&
            pairs[static_cast<std::size_t>(i)].right == settings.split_weights[1])
          current = i;
      if (ImGui::Combo("##split weights", &current, weight_pair_label, nullptr, static_cast<int>(pairs.size())))
        settings.split_weights = {pairs[static_cast<std::size_t>(current)].left,
                                  pairs[static_cast<std::size_t>(current)].right};
      break;
    }
    case SplitSetting::lab: ImGui::TextUnformatted("yours | reference"); break;
  }
  // The one setting the halves differ in; every other they share.
  ImGui::PushID("split differs");
  ImGui::TextUnformatted("halves differ in:");
  for (const SplitSettingInfo& info : kSplitSettings) {
    if (info.setting == SplitSetting::lab && !settings.lab) continue;  // --lab only
    ImGui::SameLine();
    if (ImGui::RadioButton(info.name, settings.split_differs == info.setting)) settings.split_differs = info.setting;
  }
  ImGui::PopID();
}

void centres_progress_line(const CentresPrecompute& centres) {
  if (!centres.running()) return;
  ImGui::Text("computing centres of rotation... %d%%", centres.percent());
}

void method_comparison_section(ViewerApp& app) {
  if (app.settings().show_comparison) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("methods compared")) return;

  const Model* model = app.model();
  Player* player = app.player();
  if (!model || !player || model->clips.empty()) {
    ImGui::TextUnformatted("no clip to compare over");
    return;
  }
  // Every method's measures over the clip, cor's too, need the centres: computed
  // on the worker (on this thread below 20k vertices), meanwhile the progress.
  if (!app.centres_precompute().ready(*model, app.slot(app.current()).request.model)) {
    centres_progress_line(app.centres_precompute());
    return;
  }
  const int clip = player->clip();
  const double frame = player->frame();
  try {
    current_table(app, *model, clip, frame, ImGui::GetTime());
    clip_plots(app, *model, clip, frame);
  } catch (const std::exception& e) {
    ImGui::TextWrapped("not compared: %s", e.what());
  }
}

}  // namespace skinlab::viewer
