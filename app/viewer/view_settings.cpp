#include "app/viewer/view_settings.hpp"

#include <sstream>

namespace skinlab::viewer {

std::string apply_show_list(const std::string& list, ViewSettings& s) {
  ViewSettings out = s;
  gpu::DisplayOptions& d = out.display;
  d.mesh = d.skeleton = d.joint_axes = d.wireframe = d.ground = d.texture = d.bind_ghost = false;
  d.colouring = gpu::Colouring::shaded;
  out.show_panel = false;
  out.split = false;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (gpu::show_item(item, d)) continue;
    if (item == "texture") d.texture = true;
    else if (item == "panel") out.show_panel = true;
    else if (item == "split") out.split = true;
    else if (!item.empty()) return item;
  }
  s = out;
  return {};
}

}  // namespace skinlab::viewer
