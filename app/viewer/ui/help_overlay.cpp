#include "app/viewer/ui/help_overlay.hpp"

#include <imgui.h>

#include "app/viewer/script_output.hpp"
#include "app/viewer/shortcuts.hpp"

namespace skinlab::viewer {

namespace {

bool help_open = false;
bool panel_hint = false;

void draw_hint() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(8.0f, io.DisplaySize.y - 8.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.55f);
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing |
                                      ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
  ImGui::Begin("##panel hint", nullptr, kFlags);
  // Grey, not white: the tests find the skeleton's white joint points by colour.
  ImGui::TextColored(ImVec4(0.75f, 0.75f, 0.75f, 1.0f), "H: panel   F1: help");
  ImGui::End();
}

// Every opening and closing is printed (script_output.hpp), whatever did it.
void set_help_open(bool open) {
  if (open == help_open) return;
  help_open = open;
  if (open) report_showed_help();
  else report_closed_help();
}

}  // namespace

void toggle_help_overlay() { set_help_open(!help_open); }
bool help_overlay_open() { return help_open; }
void close_help_overlay() { set_help_open(false); }
void enable_panel_hint() { panel_hint = true; }

void draw_help_overlay(bool panel_hidden) {
  if (panel_hidden && panel_hint) draw_hint();
  if (!help_open) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0.5f * io.DisplaySize.x, 0.5f * io.DisplaySize.y), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  bool open = true;
  if (!ImGui::Begin("Help (F1, ? or Esc to close)", &open,
                    ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    if (!open) close_help_overlay();
    return;
  }
  if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (const Shortcut& s : shortcuts()) {
      if (*s.keys == 0) continue;  // the same action on another key (the keypad)
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.does);
    }
    ImGui::EndTable();
  }
  ImGui::End();
  if (!open) close_help_overlay();  // its close button
}

}  // namespace skinlab::viewer
