#include "app/viewer/ui/lesson_window.hpp"

#include <algorithm>

#include <imgui.h>

#include "app/viewer/lesson.hpp"

namespace skinlab::viewer {

void draw_lesson_window(ViewerApp& app, float aspect) {
  if (app.lesson_step() < 0) return;
  // Docked above the timeline (layout.hpp), under the free area the model is framed in.
  const Rect docked = app.layout().lesson;
  ImGui::SetNextWindowPos(ImVec2(docked.min.x, docked.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(docked.size.x, docked.size.y), ImGuiCond_Always);
  ImGui::Begin("Lesson", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const LessonStep& step = lesson_step(app.lesson_step());
  const bool sheet = step.questions[0] == 'Q';  // lab sheet questions, or a note such as "beyond the sheet"
  ImGui::TextWrapped("Step %d of %d: %s (%s%s)", app.lesson_step() + 1, lesson_step_count(), step.title,
                     sheet ? "lab sheet " : "", step.questions);
  ImGui::Separator();
  if (!app.lesson_note().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.6f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", app.lesson_note().c_str());
    ImGui::PopStyleColor();
  }
  ImGui::TextWrapped("%s", step.explanation);
  // The formula one piece a line, each piece whole: it breaks only between pieces.
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.86f, 0.45f, 1.0f));
  // Pieces share a line while they fit in the window's width.
  const float width = ImGui::GetContentRegionAvail().x, gap = 2.0f * ImGui::CalcTextSize("  ").x;
  float line = -1.0f;  // the width used on the current line, < 0 before the first piece
  for_each_formula_piece(step.formula, [&](std::string_view piece) {
    const float w = ImGui::CalcTextSize(piece.data(), piece.data() + piece.size()).x;
    if (line >= 0.0f && line + gap + w <= width) {
      ImGui::SameLine(0.0f, gap);
      line += gap + w;
    } else {
      line = w;
    }
    ImGui::TextUnformatted(piece.data(), piece.data() + piece.size());
  });
  ImGui::PopStyleColor();
  ImGui::BeginDisabled(app.lesson_step() == 0);
  if (ImGui::Button("< previous (PageUp)")) move_lesson(app, -1, aspect);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(app.lesson_step() + 1 >= lesson_step_count());
  if (ImGui::Button("next (PageDown) >")) move_lesson(app, +1, aspect);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("leave the lesson (Esc)")) leave_lesson(app);
  ImGui::End();
}

}  // namespace skinlab::viewer
