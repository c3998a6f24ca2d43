#include "app/viewer/ui/timeline.hpp"

#include <algorithm>

#include <imgui.h>

#include "app/viewer/playback.hpp"

namespace skinlab::viewer {

namespace {

constexpr ImGuiWindowFlags kDocked = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar |
                                     ImGuiWindowFlags_NoSavedSettings;

// The strip itself: ticks at each key, the current frame's marker, drag to scrub.
void scrub_strip(Player& p, float width) {
  const double last = last_frame(p);
  const float height = ImGui::GetFrameHeight();
  const ImVec2 a = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##scrub", ImVec2(std::max(width, 10.0f), height));
  const bool active = ImGui::IsItemActive();
  const float w = ImGui::GetItemRectSize().x;
  if (active && last > 0.0) {
    const float u = std::clamp((ImGui::GetIO().MousePos.x - a.x) / w, 0.0f, 1.0f);
    p.set_playing(false);
    p.seek_frame(u * last);
  }
  ImDrawList* d = ImGui::GetWindowDrawList();
  d->AddRectFilled(a, ImVec2(a.x + w, a.y + height), ImGui::GetColorU32(ImGuiCol_FrameBg), 3.0f);
  const int keys = key_count(p);
  for (int k = 0; k < keys && last > 0.0; ++k) {
    const float x = a.x + w * static_cast<float>(k / last);
    d->AddLine(ImVec2(x, a.y + 0.55f * height), ImVec2(x, a.y + height), ImGui::GetColorU32(ImGuiCol_Text), 1.0f);
  }
  const float x = a.x + (last > 0.0 ? w * static_cast<float>(std::clamp(p.frame() / last, 0.0, 1.0)) : 0.0f);
  d->AddRectFilled(ImVec2(x - 2.0f, a.y), ImVec2(x + 2.0f, a.y + height),
                   ImGui::GetColorU32(active ? ImGuiCol_SliderGrabActive : ImGuiCol_SliderGrab));
}

}  // namespace

void draw_timeline(const Rect& r, Player& p) {
  if (r.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(r.min.x, r.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.size.x, r.size.y), ImGuiCond_Always);
  ImGui::Begin("##timeline", nullptr, kDocked);
  if (ImGui::Button(p.playing() ? "pause" : "play", ImVec2(56.0f, 0.0f))) toggle_play(p);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##key back", ImGuiDir_Left)) step_key(p, -1);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##key forward", ImGuiDir_Right)) step_key(p, +1);
  ImGui::SameLine();
  char text[160];
  format_timeline(p, text, sizeof text);
  ImGui::TextUnformatted(text);
  scrub_strip(p, ImGui::GetContentRegionAvail().x);
  ImGui::End();
}

}  // namespace skinlab::viewer
