#include "app/viewer/view_settings.hpp"

#include "app/common/option_values.hpp"

namespace skinlab::viewer {

ViewHalves view_halves(const ViewSettings& s) {
  const ViewHalf one{s.display.method, s.weights, s.lab ? 0 : -1};
  ViewHalves v{{one, one}, s.split ? 2 : 1};
  if (!s.split) return v;
  // A split by method or weights shows the project's methods: the student's code is one pipeline.
  v.halves[0].lab_side = v.halves[1].lab_side = -1;
  switch (s.split_differs) {
    case SplitSetting::method:
      v.halves[0].method = s.split_left;
      v.halves[1].method = s.split_right;
      break;
    case SplitSetting::weights:
      v.halves[0].weights = s.split_weights[0];
      v.halves[1].weights = s.split_weights[1];
      break;
    case SplitSetting::lab:
      v.halves[0].lab_side = s.lab ? 0 : -1;
      v.halves[1].lab_side = s.lab ? 1 : -1;
      break;
  }
  return v;
}

void apply_show_list(const std::string& list, ViewSettings& s) {
  ViewSettings out = s;
  out.show_panel = false;
  out.split = false;
  out.show_comparison = false;
  out.lab_error_view = false;
  // skinlab-cli render's reading (option_values.hpp), plus the viewer's panel, split,
  // compare (the panel with its "methods compared" section open) and error (--lab's error view).
  read_show_list(list, viewer_show_items(), out.display, [&](std::string_view item) {
    if (item == "panel") out.show_panel = true;
    else if (item == "split") out.split = true;
    else if (item == "compare") out.show_comparison = out.show_panel = true;
    else if (item == "error") out.lab_error_view = true;
    else return false;
    return true;
  });
  s = out;
}

std::string viewer_show_items() { return std::string(kCommonShowItems) + ", panel, split, compare, error"; }

}  // namespace skinlab::viewer
