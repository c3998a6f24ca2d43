#include "app/common/option_table.hpp"

#include <cstdio>

#include "app/common/computed_weights.hpp"
#include "app/common/option_values.hpp"
#include "core/model/cylinder.hpp"
#include "core/names.hpp"
#include "core/skin/centres_of_rotation.hpp"
#include "core/skin/skinning_method.hpp"
#include "gpu/view_preset.hpp"

namespace skinlab {

namespace {

// A default as the help prints it: 0.1, 10, 1.
std::string shown(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

// "lbs (linear blend), dqs (dual quaternion) or cor (centres of rotation)".
std::string methods_with_titles() {
  std::vector<std::string> parts;
  for (const SkinningMethod m : kSkinningMethods)
    parts.push_back(std::string(skinning_method_name(m)) + " (" + skinning_method_title(m) + ")");
  return joined_names(std::vector<std::string_view>(parts.begin(), parts.end()));
}

std::vector<OptionRow> make_table() {
  const std::string methods = skinning_method_names("|");
  return {
      // The model: MODEL's files one by one, its weights.
      {"--mesh", "FILE", "the mesh, an OBJ with the course's sk lines (in place of MODEL's)", ""},
      {"--skeleton", "FILE", "the skeleton, a .skeleton file (in place of MODEL's)", ""},
      {"--animation", "FILE", "the clip, an .animations file (in place of all of MODEL's clips)", ""},
      {"--texture", "FILE", "the texture, a PNG (in place of MODEL's)", ""},
      {"--names", "FILE", "the joints' names, a .names file, one a line (in place of MODEL's)", ""},
      {"--weights", weights_choice_names("|"),
       "the weights: the model's own, computed (" + weight_method_names() + "), or the cylinder's " +
           cylinder_weights_names(),
       "own"},
      {"--band", "W", "the width of the cylinder's smooth band, centred on its middle joint",
       shown(CylinderParams{}.band)},
      // The pose.
      {"--frame", "F", "the pose at frame F of the clip, a real number from 0 to its last key", "0"},
      {"--clip", "C", "the clip, by name (default: the model's first)", ""},
      {"--time", "T", "the pose at T seconds into the clip (past its end: see --clip-end)", ""},
      {"--clip-end", "loop|clamp", "a --time past the clip's end: wrapped around the clip's loop, or its last key",
       "loop"},
      {"--bind", "", "the bind pose, undeformed", ""},
      {"--blink", "AMOUNT", "the eyelids shut that far on top of the pose: 0 open to 1 closed", ""},
      {"--script", "FILE", "a timeline script plays (docs/formats.md); not with --frame, --clip or --bind", ""},
      {"--fps", "N", "a script's frames per second", ""},
      // How it is drawn.
      {"--skinning", "gpu|cpu", "where the vertices are skinned: in the vertex shader, or on the CPU", ""},
      {"--method", methods, "the skinning method: " + methods_with_titles(),
       skinning_method_name(SkinningMethod::linear_blend)},
      {"--cor-sigma", "S", "the centres of rotation's sigma, the width of their weights' similarity, > 0",
       shown(kDefaultCorSigma)},
      {"--size", "WxH", "the picture's width and height in pixels, 16 to 8192 each", ""},
      {"--show", "LIST", std::string("what is drawn, a comma-separated list of ") + kCommonShowItems, ""},
      {"--heat", "JOINT", "one joint's weights as a heat map, dark blue (0) to red (1); a name or an index", ""},
      {"--view", gpu::view_preset_names("|"), "where the camera looks from",
       std::string(gpu::view_preset_name(gpu::ViewPreset::three_quarter))},
      {"--focus", "JOINT", "frame the skin that joint moves (its weighted vertices, skinned); a name or an index", ""},
      {"--zoom", "FACTOR", "the camera FACTOR times closer to what it frames (0.5: twice as far)", "1"},
      // The outputs and the subjects of skinlab-cli's commands.
      {"--out", "FILE", "the file written", ""},
      {"--json", "", "print the report as one JSON object", ""},
      {"--joint", "JOINT", "the joint reported, by name or index", ""},
      {"--vertex", "INDEX", "the vertex reported, by index", ""},
      {"--model", "M", "the model benchmarked, in place of the benchmark's own", ""},
      {"--vertices", "N", "the model tiled to at least N vertices", ""},
      {"--over-clip", "", "measure every frame of the clip by each method listed: each measure's worst and mean", ""},
      {"--large", "", "also the project's cat subdivided, four and sixteen times as dense", ""},
      {"--candidates", "", "also the candidate methods not offered by --weights", ""},
      {"--csv", "FILE.csv", "with --over-clip: one row per frame", ""},
      {"--plot", "FILE.png", "with --over-clip: the measures' curves, one colour per method", ""},
      {"--quiet", "", "print nothing on success (not the paths written)", ""},
      // skinlab-cli grade's (docs/lab.md).
      {"--lab", "DIR",
       "the lab folder built and graded: lab/student, lab/solution, or a copy of either, anywhere (default: the "
       "lab's own lab/student)",
       ""},
      {"--question", "Q",
       "a question graded, Q10 or 10, or a comma-separated list (Q10,Q17); also as words after grade (default: "
       "every graded question)",
       ""},
      // The viewer's own.
      {"--frames", "N", "run N frames, then exit 0 (for scripts and tests)", ""},
      {"--screenshot", "FILE", "with --frames: the last frame saved as a PNG", ""},
      {"--lesson", "NAME|N", "start the lesson at the step named NAME, or at its step N (from 1)", ""},
      {"--select", "joint:JOINT|vertex:INDEX", "start with that joint or vertex in the inspector, as a click would",
       ""},
      {"--auto-blink", "SECONDS", "blink every SECONDS, at least 0.25 apart", ""},
      {"--split", "", "the split view: one model drawn twice side by side, by two methods (or weight sets)", ""},
      {"--split-methods", "A,B",
       "the split view's two methods, two of " + skinning_method_names() + " (implies --split)",
       std::string(skinning_method_name(SkinningMethod::linear_blend)) + "," +
           skinning_method_name(SkinningMethod::dual_quaternion)},
      {"--split-weights", "A,B",
       "the split view's two weight sets, left then right, two of own, " + weight_method_names() +
           " (implies --split; not with --split-methods)",
       ""},
      {"--print-frames", "", "print a line after each frame (docs/viewer.md), for scripts that send input", ""},
      {"--min-frame-ms", "N", "each frame lasts at least N ms, as slow software rendering does (for tests)", ""},
      // Every program's.
      {"--help", "", "this help", ""},
      {"--man", "", "the manual page, in roff (man -l - reads it)", ""},
  };
}

}  // namespace

const std::vector<OptionRow>& option_table() {
  static const std::vector<OptionRow> table = make_table();
  return table;
}

const OptionRow* find_option(std::string_view name) {
  for (const OptionRow& row : option_table())
    if (row.name == name) return &row;
  return nullptr;
}

}  // namespace skinlab
