#include "app/viewer/ui/lab_panel.hpp"

#include <cstdio>
#include <string>
#include <string_view>

#include <imgui.h>

#include "app/viewer/lab_questions.hpp"
#include "gpu/palette.hpp"

namespace skinlab::viewer {

namespace {

const ImVec4 kRed(1.0f, 0.45f, 0.4f, 1.0f), kGreen(0.5f, 0.9f, 0.5f, 1.0f), kGrey(0.65f, 0.65f, 0.65f, 1.0f);

// The compiler's quotes (‘’, UTF-8) as ', which the panel's font has.
std::string plain_quotes(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool quote = text.compare(i, 3, "\u2018") == 0 || text.compare(i, 3, "\u2019") == 0;
    out.push_back(quote ? '\'' : text[i]);
    if (quote) i += 2;
  }
  return out;
}

void build_lines(const LabSession& lab) {
  ImGui::TextWrapped("lab: %s", lab.dir().c_str());
  if (lab.building()) {
    ImGui::TextColored(kGrey, "building...");
  } else if (!lab.build_error().empty()) {
    ImGui::TextColored(kRed, lab.builds() > 0 ? "build failed, the last good code runs:"
                                              : "build failed, none of your code runs yet:");
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", plain_quotes(lab.build_error()).c_str());
    ImGui::PopStyleColor();
  } else if (lab.builds() > 0) {
    ImGui::TextColored(kGreen, "built: your code is in use");
  }
  if (!lab.worker_error().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", lab.worker_error().c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::TreeNode("compiler output")) {
    ImGui::BeginChild("##output", ImVec2(-1.0f, 8.0f * ImGui::GetTextLineHeightWithSpacing()), true,
                      ImGuiWindowFlags_HorizontalScrollbar);
    for (const std::string& line : lab.build_output()) ImGui::TextUnformatted(plain_quotes(line).c_str());
    ImGui::EndChild();
    ImGui::TreePop();
  }
}

// What the lab's pipeline runs on: the cylinder, which the student's Q3-Q20 make,
// or the model shown, as its files give it (Q24-25).
void scene_line(const ViewerApp& app) {
  if (!app.lab_refusal().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", app.lab_refusal().c_str());
    ImGui::PopStyleColor();
    return;
  }
  const lab_host::LabScene* scene = app.lab()->scene();
  if (!scene || !app.lab_scene_current()) return;
  if (!scene->from_model) {
    ImGui::TextWrapped("on the cylinder: yours from Q3 on");
    return;
  }
  ImGui::TextWrapped("on %s (Q24-25): its mesh, weights, %zu joints and %zu keys as its files give them",
                     app.current() >= 0 ? app.slot(app.current()).label.c_str() : "the model",
                     scene->student.parents.size(), scene->student.animation.size());
}

// Q28: which program the GPU path's student half draws with.
void shader_line(const ViewerApp& app) {
  ImGui::Text("Q28  skinning.vert:");
  ImGui::SameLine();
  if (app.lab()->shader_not_started())
    ImGui::TextColored(kGrey, "not started (GPU path: your apply_skinning stands in)");
  else if (app.lab_shader_in_use()) ImGui::TextColored(kGreen, "yours, on the GPU path");
  else ImGui::TextColored(kGrey, "not in use yet");
  if (!app.lab_shader_error().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s%s", app.lab_shader_error().c_str(),
                       app.lab_shader_in_use() ? " (the last good program draws)" : "");
    ImGui::PopStyleColor();
  }
}

void function_rows(const ViewerApp& app) {
  const LabSession& lab = *app.lab();
  if (!ImGui::TreeNodeEx("your functions", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (int i = 0; i < lab_host::kLabFunctionCount; ++i) {
    const lab_host::FunctionState& f = lab.states()[static_cast<std::size_t>(i)];
    ImGui::Text("%-4s %s:", lab_host::lab_function_question(i), lab_host::lab_function_name(i));
    ImGui::SameLine();
    switch (f.provenance) {
      case lab_host::Provenance::student: ImGui::TextColored(kGreen, "yours"); break;
      case lab_host::Provenance::not_started: ImGui::TextColored(kGrey, "reference (not started)"); break;
      case lab_host::Provenance::unused: ImGui::TextColored(kGrey, "not used yet"); break;
      case lab_host::Provenance::fault:
        ImGui::TextColored(kRed, "reference (fault)");
        ImGui::PushStyleColor(ImGuiCol_Text, kRed);
        ImGui::TextWrapped("  %s", f.fault.c_str());
        ImGui::PopStyleColor();
        break;
    }
  }
  shader_line(app);
  ImGui::TreePop();
}

void view_controls(ViewerApp& app, float aspect) {
  ViewSettings& v = app.settings();
  bool split = v.split && v.split_differs == SplitSetting::lab;
  if (ImGui::Checkbox("yours | reference", &split)) {
    if (split) v.split_differs = SplitSetting::lab;
    app.set_split(split, aspect);
  }
  ImGui::SameLine();
  ImGui::Checkbox("error view", &v.lab_error_view);
  const LabSession& lab = *app.lab();
  if (!lab.pose() || !app.lab_scene_current()) return;
  ImGui::Text("max error %.4g on %d of %zu vertices", static_cast<double>(lab.max_error()), lab.vertices_off(),
              lab.errors().size());
  if (!v.lab_error_view) return;
  // The scale: the heat ramp from 0 to its top, with its numbers.
  const float scale = lab.error_scale();
  for (int i = 0; i <= 4; ++i) {
    const float t = static_cast<float>(i) / 4.0f;
    const glm::vec3 c = gpu::heat_colour(t);
    if (i > 0) ImGui::SameLine();
    ImGui::ColorButton("##scale", ImVec4(c.r, c.g, c.b, 1.0f), ImGuiColorEditFlags_NoTooltip,
                       ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
    ImGui::SameLine();
    ImGui::Text("%.3g", static_cast<double>(t * scale));
  }
  ImGui::TextColored(kGrey, "equal within rounding: %.2g", static_cast<double>(lab.rounding()));
}

// The grader's statuses as its table writes them, in words (the panel's font has no ✔ / ✘).
const char* status_word(const std::string& status) {
  if (status == "pass") return "right";
  if (status == "fail") return "WRONG";
  if (status == "not_started") return "not started";
  if (status == "crashed") return "crashed";
  if (status == "timeout") return "timed out";
  return status.c_str();
}

// The selected question's smallest failing case, the mistake named and its hint.
void diagnosis(const GradedQuestion& q) {
  ImGui::Text("%s: %s", q.id.c_str(), status_word(q.status));
  if (!q.case_name.empty()) ImGui::TextWrapped("case: %s", q.case_name.c_str());
  if (!q.input.empty()) ImGui::TextWrapped("input: %s", q.input.c_str());
  if (!q.at.empty()) ImGui::TextWrapped("at: %s", q.at.c_str());
  if (!q.expected.empty()) ImGui::TextWrapped("expected: %s", q.expected.c_str());
  if (!q.got.empty()) ImGui::TextWrapped("got: %s", q.got.c_str());
  if (!q.mistake.empty()) ImGui::TextColored(kRed, "diagnosis: %s", q.mistake.c_str());
  if (!q.hint.empty()) ImGui::TextWrapped("hint: %s", q.hint.c_str());
  ImGui::Separator();
}

void question_list(ViewerApp& app, float aspect) {
  LabSession& lab = *app.lab();
  ImGui::BeginDisabled(lab.grading());
  if (ImGui::Button(lab.grading() ? "grading..." : "regrade")) lab.regrade();
  ImGui::EndDisabled();
  if (!lab.last_grade_error().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", lab.last_grade_error().c_str());
    ImGui::PopStyleColor();
  }
  if (!lab.last_grade()) return;
  const LabGradeReport& report = *lab.last_grade();
  ImGui::SameLine();
  ImGui::Text("%d of %d pass", report.passed, report.total);
  // The selected question's diagnosis first, where it shows without scrolling.
  for (const GradedQuestion& q : report.questions)
    if (lab.selected_question == q.id) diagnosis(q);
  for (const GradedQuestion& q : report.questions) {
    char label[64];
    std::snprintf(label, sizeof label, "%-4s %s", q.id.c_str(), status_word(q.status));
    ImGui::PushStyleColor(ImGuiCol_Text, q.status == "pass" ? kGreen : q.status == "not_started" ? kGrey : kRed);
    if (ImGui::Selectable(label, lab.selected_question == q.id)) apply_lab_question(app, q.id, aspect);
    ImGui::PopStyleColor();
  }
}

}  // namespace

void lab_section(ViewerApp& app, float aspect) {
  if (!app.lab()) return;
  if (!ImGui::CollapsingHeader("lab", ImGuiTreeNodeFlags_DefaultOpen)) return;
  build_lines(*app.lab());
  scene_line(app);
  view_controls(app, aspect);
  function_rows(app);
  if (ImGui::TreeNodeEx("questions", ImGuiTreeNodeFlags_DefaultOpen)) {
    question_list(app, aspect);
    ImGui::TreePop();
  }
}

}  // namespace skinlab::viewer
