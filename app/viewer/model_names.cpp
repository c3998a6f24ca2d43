#include "app/viewer/model_names.hpp"

#include <filesystem>

namespace skinlab::viewer {

std::string model_display_name(const std::string& model) {
  if (model == "cat" || model == "cylinder" || model.empty()) return model;
  std::filesystem::path p = std::filesystem::path(model).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "dir/" -> "dir"
  const std::string name = p.filename().string();
  return name.empty() || name == "." || name == ".." ? model : name;
}

bool error_names_model(const ModelSlot& slot) {
  const std::string& path = slot.request.model;
  if (!path.empty() && slot.error.find(path) != std::string::npos) return true;
  return slot.error.compare(0, slot.label.size(), slot.label) == 0 && slot.error.size() > slot.label.size() &&
         slot.error[slot.label.size()] == ':';
}

std::string slot_error_line(const ModelSlot& slot) {
  if (slot.error.empty() || error_names_model(slot)) return slot.error;
  return slot.label + ": " + slot.error;
}

}  // namespace skinlab::viewer
