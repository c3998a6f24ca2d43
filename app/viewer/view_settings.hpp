#pragma once
// What the viewer draws and how: the renderer's display options (the panel's
// toggles) plus the viewer's own choices, also settable from the command line
// (--show, --heat, --skinning, --bind) so tests can take screenshots of each.
#include <array>
#include <string>

#include "app/viewer/split_view.hpp"
#include "app/viewer/weight_set.hpp"
#include "core/skin/centres_of_rotation.hpp"
#include "gpu/display_options.hpp"

namespace skinlab::viewer {

struct ViewSettings {
  gpu::DisplayOptions display = default_display();
  bool bind_pose = false;  // the undeformed bind pose instead of the animation
  bool show_panel = true;
  // The current model's weights (the panel's "weights: own | heat | geodesic",
  // --weights): its own, or computed from its mesh and skeleton (ViewerApp).
  WeightSet weights;
  // The split view (split_view.hpp): the same pose drawn twice side by side (gpu::split_view),
  // the halves differing in `split_differs` alone, each taking the rest from the one view.
  bool split = false;
  SplitSetting split_differs = SplitSetting::method;
  // The two methods, left | right, when the halves differ in method: any two different
  // ones (--split-methods A,B); the panel offers LBS | DQS, DQS | CoR and LBS | CoR (kSplitPairs).
  SkinningMethod split_left = SkinningMethod::linear_blend;
  SkinningMethod split_right = SkinningMethod::dual_quaternion;
  // Each half also outlines the other half's surface (ui/split_outlines.hpp).
  bool split_outlines = false;
  // The two weight sets, left | right, when they differ in weights (--split-weights A,B).
  std::array<WeightSet, 2> split_weights{WeightSet{}, WeightSet{WeightMethod::heat}};
  // --lab (lab_session.hpp): the one view draws the student's pipeline, and a split
  // may differ in the code (SplitSetting::lab: yours | the reference's); the error
  // view colours the student's surface by its distance to the reference's.
  bool lab = false;
  bool lab_error_view = false;
  // The panel's "methods compared" section opens at start (--show ...,compare).
  bool show_comparison = false;
  // --cor-sigma: the sigma of cor's centres, taken by the ViewerApp when it is made
  // (its centres_precompute keeps the centres for it).
  float cor_sigma = kDefaultCorSigma;

  static gpu::DisplayOptions default_display() {
    return {.mesh = true, .skeleton = true, .ground = true, .texture = true};
  }
};

// What the views draw with, as asked (ViewerApp draws a stand-in for what is not
// ready yet): with `split`, its two halves, left and right, the setting they differ
// in from the split's pair and every other from the one view's; else the one view.
struct ViewHalves {
  std::array<ViewHalf, 2> halves;
  int count = 1;
};
ViewHalves view_halves(const ViewSettings& s);

// Applies a --show list as skinlab-cli render reads it (read_show_list of
// app/common/option_values.hpp: the named items on, every other one off, the
// texture on unless `untextured`) plus the viewer's own "panel", "split" and
// "compare" (the panel with its methods compared section open).
// An unknown item is refused (UsageError naming it), leaving `s` unchanged.
void apply_show_list(const std::string& list, ViewSettings& s);
// Every item apply_show_list takes, for messages and the help.
std::string viewer_show_items();

}  // namespace skinlab::viewer
