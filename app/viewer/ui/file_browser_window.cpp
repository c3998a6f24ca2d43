#include "app/viewer/ui/file_browser_window.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <imgui.h>

#include "app/viewer/script_output.hpp"
#include "app/viewer/typed_path.hpp"

namespace skinlab::viewer {

namespace fs = std::filesystem;

void FileBrowser::show() {
  visible_ = true;
  if (dir_.empty()) {
    std::error_code ec;
    enter(fs::current_path(ec).string());
  } else {
    enter(dir_);  // listed again: files may have come or gone
  }
}

void FileBrowser::enter(const std::string& dir) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(dir, ec);
  dir_ = ec ? dir : canonical.string();
  entries_ = list_directory(dir_, error_);
  labels_.clear();
  for (const DirectoryEntry& e : entries_)
    labels_.push_back((e.kind == DirectoryEntry::Kind::folder          ? "[folder] "
                       : e.kind == DirectoryEntry::Kind::course_folder ? "[course model] "
                                                                       : "") +
                      e.name);
  selected_ = -1;
  std::snprintf(typed_, sizeof typed_, "%s", dir_.c_str());
}

void FileBrowser::hide() {
  if (!visible_) return;
  visible_ = false;
  report_closed_open_window();
}

std::string FileBrowser::entry_path(const DirectoryEntry& e) const { return (fs::path(dir_) / e.name).string(); }

std::string FileBrowser::draw() {
  if (!visible_) return "";
  std::string chosen;
  ImGui::SetNextWindowSize(ImVec2(520.0f, 420.0f), ImGuiCond_FirstUseEver);
  bool open = true;
  if (!ImGui::Begin("Open a model", &open)) {
    ImGui::End();
    if (!open) hide();
    return "";
  }
  if (ImGui::Button("up")) enter(fs::path(dir_).parent_path().string());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  // The folder, selected whole when clicked: what is typed replaces it (typed_path.hpp).
  if (ImGui::InputText("##path", typed_, sizeof typed_,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
    const char* home = std::getenv("HOME");
    const std::string path = resolve_typed_path(typed_, dir_, home ? home : "");
    std::error_code ec;
    if (path.empty()) enter(dir_);
    else if (fs::is_directory(path, ec) && !is_course_folder(path)) enter(path);
    else chosen = path;
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error_.c_str());
  ImGui::BeginChild("entries", ImVec2(0.0f, -ImGui::GetFrameHeightWithSpacing()), true);
  std::string enter_next;
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
    const DirectoryEntry& e = entries_[static_cast<std::size_t>(i)];
    ImGui::PushID(i);
    if (ImGui::Selectable(labels_[static_cast<std::size_t>(i)].c_str(), selected_ == i,
                          ImGuiSelectableFlags_AllowDoubleClick)) {
      selected_ = i;
      if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        if (e.kind == DirectoryEntry::Kind::folder) enter_next = entry_path(e);
        else chosen = entry_path(e);
      }
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
  if (!enter_next.empty()) enter(enter_next);
  const bool has_selection = selected_ >= 0 && selected_ < static_cast<int>(entries_.size());
  ImGui::BeginDisabled(!has_selection);
  if (ImGui::Button("open") && has_selection) chosen = entry_path(entries_[static_cast<std::size_t>(selected_)]);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled("folders, course models, .obj and imported files");
  ImGui::End();
  if (!chosen.empty()) visible_ = false;  // it closes by opening: that is printed ("opened PATH")
  else if (!open) hide();
  return chosen;
}

}  // namespace skinlab::viewer
