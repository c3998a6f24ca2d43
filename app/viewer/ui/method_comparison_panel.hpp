#pragma once
// The panel's pieces for comparing the skinning methods (Dear ImGui, at the
// viewer's edge): the split view's pair of methods, and the "methods compared"
// section, with the current pose's measures for the method(s) on screen and a
// plot of one measure over the clip with a marker at the current time. The
// numbers come from MethodComparison (method_comparison.hpp).
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// What the split view's halves differ in (method or weights: split_view.hpp) and
// their pair, left | right: "LBS | DQS", "DQS | CoR", "LBS | CoR" (kSplitPairs), or
// "own | heat", ... (weight_set_pairs). A pair from the command line that is none of
// them shows as the first until one is chosen.
void split_pair_controls(ViewSettings& settings);

// "computing centres of rotation... N%" while the centres are computed on the
// worker thread (centres_precompute.hpp), nothing otherwise.
void centres_progress_line(const CentresPrecompute& centres);

// The "methods compared" section (closed until opened: the clip's measures are
// computed the first time it opens for a model and clip, about a second for a cat).
void method_comparison_section(ViewerApp& app);

}  // namespace skinlab::viewer
