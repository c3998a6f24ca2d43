#include "app/viewer/view_settings.hpp"

#include "app/common/option_values.hpp"

namespace skinlab::viewer {

void apply_show_list(const std::string& list, ViewSettings& s) {
  ViewSettings out = s;
  gpu::DisplayOptions& d = out.display;
  d.mesh = d.skeleton = d.joint_axes = d.wireframe = d.ground = d.texture = d.bind_ghost = false;
  d.colouring = gpu::Colouring::shaded;
  out.show_panel = false;
  out.split = false;
  out.show_comparison = false;
  for_each_show_item(list, "mesh, skeleton, weights, ground, bind, wireframe, axes, texture, panel, split, compare",
                     [&](std::string_view item) {
                       if (gpu::show_item(item, d)) return true;
                       if (item == "texture") d.texture = true;
                       else if (item == "panel") out.show_panel = true;
                       else if (item == "split") out.split = true;
                       else if (item == "compare") out.show_comparison = out.show_panel = true;
                       else return false;
                       return true;
                     });
  s = out;
}

}  // namespace skinlab::viewer
