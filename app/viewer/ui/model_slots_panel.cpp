#include "app/viewer/ui/model_slots_panel.hpp"

#include <imgui.h>

#include "app/viewer/ui/file_browser_window.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/model_names.hpp"
#include "app/viewer/open_models.hpp"

namespace skinlab::viewer {

namespace {

// Paths chosen this frame (a recent file), opened once the panel is drawn.
std::vector<std::string>& pending_open() {
  static std::vector<std::string> paths;
  return paths;
}

// The viewer's opens under way (a drop of several paths queues them all).
OpenQueue& open_queue() {
  static OpenQueue queue;
  return queue;
}

// The model "remove" took last, while "undo" is offered.
RemovedModel& last_removed() {
  static RemovedModel removed;
  return removed;
}

FileBrowser& browser() {
  static FileBrowser b;
  return b;
}

// The failures' block, hidden by "dismiss" until another model fails.
struct ErrorBlock {
  bool dismissed = false;
  int failures_seen = 0;
};
ErrorBlock& error_block() {
  static ErrorBlock e;
  return e;
}

int failure_count(const ViewerApp& app) {
  int n = 0;
  for (int i = 0; i < app.slot_count(); ++i) n += !app.slot(i).error.empty();
  return n;
}

void errors_section(ViewerApp& app, float aspect) {
  ErrorBlock& block = error_block();
  const int failures = failure_count(app);
  if (failures > block.failures_seen) block.dismissed = false;  // a new failure shows again
  block.failures_seen = failures;
  if (failures == 0 || block.dismissed) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
  for (int i = 0; i < app.slot_count(); ++i) {
    const ModelSlot& failed = app.slot(i);
    if (failed.error.empty()) continue;
    ImGui::PushID(i);
    const bool remove = ImGui::SmallButton("remove");
    ImGui::PopID();
    ImGui::SameLine();
    if (error_names_model(failed)) ImGui::TextWrapped("%s", failed.error.c_str());
    else ImGui::TextWrapped("%s: %s", failed.label.c_str(), failed.error.c_str());
    if (remove) {
      close_model(app, i, aspect);
      break;  // the indices after it moved
    }
  }
  ImGui::PopStyleColor();
  if (ImGui::SmallButton("dismiss")) block.dismissed = true;
}

}  // namespace

RecentFiles& viewer_recent_files() {
  static RecentFiles recent(recent_files_path());
  return recent;
}

void open_models(ViewerApp& app, const std::vector<std::string>& paths, float aspect) {
  open_queue().add(app, paths);
  poll_open_models(app, aspect);  // the first load starts at once
}

void poll_open_models(ViewerApp& app, float aspect) { open_queue().poll(app, &viewer_recent_files(), aspect); }

void file_menu() {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("Open...")) browser().show();
  RecentFiles& recent = viewer_recent_files();
  if (ImGui::BeginMenu("Open recent", !recent.entries().empty())) {
    for (const std::string& path : recent.entries()) {
      // The file's name, its full path on hover.
      const std::string name = model_display_name(path);
      if (ImGui::MenuItem(name.c_str())) pending_open().push_back(path);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
    }
    ImGui::EndMenu();
  }
  if (!recent.save_error().empty()) ImGui::TextDisabled("recent files not saved: %s", recent.save_error().c_str());
  ImGui::EndMenu();
}

void model_picker(ViewerApp& app, float aspect) {
  const int current = app.current();
  const char* shown = current >= 0 ? app.slot(current).label.c_str() : "(none)";
  if (ImGui::BeginCombo("model", shown)) {
    for (int i = 0; i < app.slot_count(); ++i) {
      const ModelSlot& s = app.slot(i);
      ImGui::PushID(i);
      if (ImGui::Selectable(s.label.c_str(), i == current) && i != current) {
        leave_lesson(app);  // another model than the step's: its words no longer apply
        app.select_in_background(i, aspect);
      }
      ImGui::PopID();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s.request.model.c_str());
    }
    ImGui::EndCombo();
  }
  if (current >= 0 && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", app.slot(current).request.model.c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(current < 0 || app.slot_count() <= 1);
  RemovedModel& removed = last_removed();
  if (ImGui::SmallButton("remove")) removed = remove_model(app, current, aspect, ImGui::GetTime());
  ImGui::EndDisabled();
  if (removed.undoable(ImGui::GetTime())) {
    ImGui::TextDisabled("removed %s", removed.slot->label.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("undo")) undo_remove(app, removed, aspect);
  } else if (removed.slot) {
    removed = RemovedModel{};  // the offer is over: the model goes
  }
  errors_section(app, aspect);
}

bool open_window_shown() { return browser().visible(); }
void close_open_window() { browser().hide(); }

void draw_open_window(ViewerApp& app, float aspect) {
  std::vector<std::string>& pending = pending_open();
  const std::string chosen = browser().draw();
  if (!chosen.empty()) pending.push_back(chosen);
  if (pending.empty()) return;
  std::vector<std::string> paths;
  paths.swap(pending);
  open_models(app, paths, aspect);
}

}  // namespace skinlab::viewer
