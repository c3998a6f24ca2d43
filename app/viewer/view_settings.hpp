#pragma once
// What the viewer draws and how: the renderer's display options (the panel's
// toggles) plus the viewer's own choices, also settable from the command line
// (--show, --heat, --skinning, --bind) so tests can take screenshots of each.
#include <string>

#include "core/skin/centres_of_rotation.hpp"
#include "gpu/display_options.hpp"

namespace skinlab::viewer {

struct ViewSettings {
  gpu::DisplayOptions display = default_display();
  bool bind_pose = false;  // the undeformed bind pose instead of the animation
  bool show_panel = true;
  // The split view: the same pose drawn by two methods side by side, split_left on
  // the left half and split_right on the right (gpu::split_view), whatever
  // display.method says.
  bool split = false;
  // The split view's two methods, left | right: any two different ones (--split-methods
  // A,B); the panel offers LBS | DQS, DQS | CoR and LBS | CoR (kSplitPairs).
  SkinningMethod split_left = SkinningMethod::linear_blend;
  SkinningMethod split_right = SkinningMethod::dual_quaternion;
  // Each half also outlines the other half's surface (ui/split_outlines.hpp).
  bool split_outlines = false;
  // The panel's "methods compared" section opens at start (--show ...,compare).
  bool show_comparison = false;
  // --cor-sigma: the sigma of cor's centres, taken by the ViewerApp when it is made
  // (its centres_precompute keeps the centres for it).
  float cor_sigma = kDefaultCorSigma;

  static gpu::DisplayOptions default_display() {
    return {.mesh = true, .skeleton = true, .ground = true, .texture = true};
  }
};

// Applies a --show list as skinlab-cli render reads it (read_show_list of
// app/common/option_values.hpp: the named items on, every other one off, the
// texture on unless `untextured`) plus the viewer's own "panel", "split" and
// "compare" (the panel with its methods compared section open).
// An unknown item is refused (UsageError naming it), leaving `s` unchanged.
void apply_show_list(const std::string& list, ViewSettings& s);

}  // namespace skinlab::viewer
