#include "app/viewer/lesson_window.hpp"

#include <algorithm>

#include <imgui.h>

#include "app/viewer/lesson.hpp"

namespace skinlab::viewer {

void draw_lesson_window(ViewerApp& app, float aspect) {
  if (app.lesson_step < 0) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(400.0f, io.DisplaySize.y - 230.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::max(300.0f, io.DisplaySize.x - 850.0f), 220.0f), ImGuiCond_FirstUseEver);
  ImGui::Begin("Lesson");
  const LessonStep& step = lesson_step(app.lesson_step);
  ImGui::Text("Step %d of %d: %s   (lab sheet %s)", app.lesson_step + 1, lesson_step_count(), step.title,
              step.questions);
  ImGui::Separator();
  ImGui::TextWrapped("%s", step.explanation);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.86f, 0.45f, 1.0f));
  ImGui::TextWrapped("%s", step.formula);
  ImGui::PopStyleColor();
  ImGui::BeginDisabled(app.lesson_step == 0);
  if (ImGui::Button("< previous (PageUp)")) move_lesson(app, -1, aspect);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(app.lesson_step + 1 >= lesson_step_count());
  if (ImGui::Button("next (PageDown) >")) move_lesson(app, +1, aspect);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("leave the lesson")) app.lesson_step = -1;
  ImGui::End();
}

}  // namespace skinlab::viewer
