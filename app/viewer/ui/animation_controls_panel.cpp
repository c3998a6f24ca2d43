#include "app/viewer/ui/animation_controls_panel.hpp"

#include <imgui.h>

#include <cfloat>
#include <cstdio>

#include "app/viewer/ui/text_fit.hpp"

#include "app/viewer/ui/method_comparison_panel.hpp"

namespace skinlab::viewer {

namespace {

// List getters for ImGui::Combo: no strings are built per frame.
bool clip_name(void* data, int i, const char** out) {
  *out = static_cast<const Model*>(data)->clips[static_cast<std::size_t>(i)].name.c_str();
  return true;
}
constexpr int kEasings = static_cast<int>(Easing::ease_in_out_cubic) + 1;
bool easing_name(void*, int i, const char** out) {
  *out = to_string(static_cast<Easing>(i));
  return true;
}
const char* clip_label(const Model& m, int clip) {
  return clip >= 0 && clip < static_cast<int>(m.clips.size()) ? m.clips[static_cast<std::size_t>(clip)].name.c_str()
                                                              : "bind pose";
}

}  // namespace

bool script_controls(ViewerApp& app) {
  ScriptPlayback* s = app.script();
  if (!s) return false;
  const Player& p = s->player();
  ImGui::TextWrapped("script %s", s->file().c_str());
  ImGui::ProgressBar(s->duration() > 0.0 ? static_cast<float>(s->time() / s->duration()) : 0.0f, ImVec2(-1.0f, 0.0f));
  ImGui::Text("%.2f s of %.2f s (then it starts over)", s->time(), s->duration());
  if (p.in_transition())
    ImGui::Text("%s, fading in: %.0f %%", clip_label(p.model(), p.clip()), 100.0f * p.transition_weight());
  else ImGui::Text("%s, frame %.2f", clip_label(p.model(), p.clip()), p.frame());
  ImGui::Text("speed %.2f, %s%s, %d layer(s)", p.speed(), to_string(p.loop_mode()), p.playing() ? "" : ", paused",
              p.active_layers());
  if (ImGui::Button("restart")) s->seek(0.0);
  ImGui::SameLine();
  if (ImGui::Button("stop script")) {
    app.stop_script();  // the player's controls take over from here
    return false;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("hand the script's clip, time and fade to the playback controls");
  return true;
}

void clip_controls(Player& p, ClipTransition& t) {
  const Model& m = p.model();
  if (m.clips.size() > 1) {
    int clip = p.clip();
    if (ImGui::Combo("clip", &clip, clip_name, const_cast<Model*>(&m), static_cast<int>(m.clips.size())))
      change_clip(p, clip, t);
    ImGui::SliderFloat("fade (s)", &t.seconds, 0.0f, 3.0f, t.seconds > 0.0f ? "%.2f" : "0: cut");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a new clip fades in over this long; 0 cuts to it");
    int easing = static_cast<int>(t.easing);
    ImGui::BeginDisabled(t.seconds <= 0.0f);
    if (ImGui::Combo("easing", &easing, easing_name, nullptr, kEasings)) t.easing = static_cast<Easing>(easing);
    ImGui::EndDisabled();
  }
  if (p.in_transition()) {
    // The words above the bar, wrapped: beside it they ran past the panel's edge.
    ImGui::TextWrapped("%s fading in: %.0f %%", clip_label(m, p.clip()), 100.0f * p.transition_weight());
    check_text_fits("crossfade progress");
    ImGui::ProgressBar(p.transition_weight(), ImVec2(-FLT_MIN, 0.0f), "");
  }
}

void auto_blink_controls(AutoBlink& b) {
  if (ImGui::Checkbox("blink every", &b.enabled)) b.next = -1.0;  // counts from now
  ImGui::SameLine();
  float interval = static_cast<float>(b.interval);
  ImGui::SetNextItemWidth(120.0f);
  if (ImGui::SliderFloat("##interval", &interval, static_cast<float>(kMinAutoBlinkInterval), 10.0f, "%.2f s")) {
    b.interval = interval;
    b.next = -1.0;
  }
}

void split_controls(ViewerApp& app, float aspect) {
  bool split = app.settings().split;
  if (ImGui::Checkbox("split view", &split)) app.set_split(split, aspect);
  ImGui::SameLine();
  split_pair_controls(app.settings());
  if (app.settings().split && app.settings().split_differs == SplitSetting::method) {  // outlines by method
    ImGui::SameLine();
    ImGui::Checkbox("outlines", &app.settings().split_outlines);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("each half outlines the other half's surface, in its method's colour");
  }
  if (!app.draw_refusal().empty())
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "not drawn: %s", app.draw_refusal().c_str());
}

void split_labels(const ViewerApp& app) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  int count = 0;
  const auto views = app.views(glm::ivec2(static_cast<int>(size.x), static_cast<int>(size.y)), count);
  if (count < 2) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();  // under the panel
  const float middle = static_cast<float>(views[1].origin.x);
  draw->AddLine(ImVec2(middle, 0.0f), ImVec2(middle, size.y), IM_COL32(200, 200, 200, 120), 1.0f);
  // Either side of the line, at the top: the timeline and the lesson dock at the bottom.
  // What each half draws in the setting the halves differ in: the method shown before
  // cor while its centres are computed, the own weights while others are.
  const ViewHalves wanted = view_halves(app.settings()), drawn = app.drawn_halves();
  char labels[2][96];
  for (std::size_t i = 0; i < 2; ++i)
    split_half_label(app.settings().split_differs, drawn.halves[i], wanted.halves[i], labels[i], sizeof labels[i]);
  const char* left = labels[0];
  const char* right = labels[1];
  const float y = 8.0f;
  draw->AddText(ImVec2(middle - ImGui::CalcTextSize(left).x - 8.0f, y), IM_COL32(255, 255, 255, 220), left);
  draw->AddText(ImVec2(middle + 8.0f, y), IM_COL32(255, 255, 255, 220), right);
}

}  // namespace skinlab::viewer
