#include "app/viewer/view_settings.hpp"

#include "app/common/option_values.hpp"

namespace skinlab::viewer {

ViewHalves view_halves(const ViewSettings& s) {
  const ViewHalf one{s.display.method, s.weights};
  ViewHalves v{{one, one}, s.split ? 2 : 1};
  if (!s.split) return v;
  switch (s.split_differs) {
    case SplitSetting::method:
      v.halves[0].method = s.split_left;
      v.halves[1].method = s.split_right;
      break;
    case SplitSetting::weights:
      v.halves[0].weights = s.split_weights[0];
      v.halves[1].weights = s.split_weights[1];
      break;
  }
  return v;
}

void apply_show_list(const std::string& list, ViewSettings& s) {
  ViewSettings out = s;
  out.show_panel = false;
  out.split = false;
  out.show_comparison = false;
  // skinlab-cli render's reading (option_values.hpp), plus the viewer's panel, split and
  // compare (the panel with its "methods compared" section open).
  read_show_list(list, viewer_show_items(), out.display, [&](std::string_view item) {
    if (item == "panel") out.show_panel = true;
    else if (item == "split") out.split = true;
    else if (item == "compare") out.show_comparison = out.show_panel = true;
    else return false;
    return true;
  });
  s = out;
}

std::string viewer_show_items() { return std::string(kCommonShowItems) + ", panel, split, compare"; }

}  // namespace skinlab::viewer
