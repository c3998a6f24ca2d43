#include "app/viewer/view_settings.hpp"

#include "app/common/option_values.hpp"

namespace skinlab::viewer {

void apply_show_list(const std::string& list, ViewSettings& s) {
  ViewSettings out = s;
  out.show_panel = false;
  out.split = false;
  // skinlab-cli render's reading (option_values.hpp), plus the viewer's panel and split.
  read_show_list(list, std::string(kCommonShowItems) + ", panel, split", out.display, [&](std::string_view item) {
    if (item == "panel") out.show_panel = true;
    else if (item == "split") out.split = true;
    else return false;
    return true;
  });
  s = out;
}

}  // namespace skinlab::viewer
