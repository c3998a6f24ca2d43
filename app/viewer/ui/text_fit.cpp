#include "app/viewer/ui/text_fit.hpp"

#include <array>

#include <imgui.h>
#include <imgui_internal.h>  // the window's scroll range and the table's column edges

#include "app/viewer/script_output.hpp"

namespace skinlab::viewer {

namespace {

struct Watched {
  const char* what = nullptr;
  int frame = -1;             // the last frame that checked it
  bool cut_in_frame = false;  // in that frame, some item of that name was cut
  int run_before = 0;         // consecutive frames cut before that frame
  bool reported = false;
};

std::array<Watched, 32>& watched() {
  static std::array<Watched, 32> w;
  return w;
}

// How far right the last item may reach and still be seen whole.
float reachable_right() {
  const ImGuiWindow* window = ImGui::GetCurrentWindow();
  float right = window->InnerClipRect.Max.x;
  if (window->Flags & ImGuiWindowFlags_HorizontalScrollbar) right += window->ScrollMax.x - window->Scroll.x;
  if (const ImGuiTable* table = ImGui::GetCurrentTable(); table && table->CurrentColumn >= 0) {
    const ImGuiTableColumn& column = table->Columns[table->CurrentColumn];
    right = std::min(right + (table->Flags & ImGuiTableFlags_ScrollX ? 1e9f : 0.0f), column.MaxX);
  }
  return right;
}

}  // namespace

void check_text_fits(const char* what) { check_fits(what, ImGui::GetItemRectMax().x > reachable_right() + 0.5f); }

void check_fits(const char* what, bool cut) {
  const ImGuiWindow* window = ImGui::GetCurrentWindow();
  if (window->Appearing || window->Hidden || window->Collapsed || window->SkipItems) return;
  Watched* slot = nullptr;
  for (Watched& w : watched())
    if (w.what == what || (!slot && !w.what)) slot = &w;
  if (!slot) return;  // more watched texts than slots: not checked
  slot->what = what;
  const int frame = ImGui::GetFrameCount();
  if (slot->frame != frame) {  // the first item of that name this frame
    slot->run_before = slot->frame == frame - 1 && slot->cut_in_frame ? slot->run_before + 1 : 0;
    slot->frame = frame;
    slot->cut_in_frame = false;
  }
  slot->cut_in_frame |= cut;
  if (slot->cut_in_frame && slot->run_before + 1 >= 3 && !slot->reported) {
    slot->reported = true;
    report_cut_off(what);
  }
}

}  // namespace skinlab::viewer
