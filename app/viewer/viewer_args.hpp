#pragma once
// The viewer's command line: `skinlab [MODEL ...] [OPTIONS]`. MODEL and the file
// options mean what they mean to skinlab-cli; the rest set the first view and
// make the viewer scriptable for tests (--frames, --screenshot).
#include <memory>
#include <string>
#include <vector>

#include "app/common/computed_weights.hpp"
#include "app/common/help_text.hpp"
#include "app/common/usage_error.hpp"
#include "app/viewer/view_settings.hpp"
#include "core/io/model_loader.hpp"

namespace skinlab::viewer {

struct ViewerArgs {
  // One per MODEL, in order; the file options (--mesh, --skeleton, --animation,
  // --texture, --names) belong to the MODEL before them (or the first, when they
  // come before any). --weights rigid|linear|smooth and --band set the cylinder's
  // weights; --weights own|heat|geodesic, every model's weight set (view.weights).
  std::vector<ModelRequest> models;
  // Under --weights heat|geodesic a MODEL without weights of its own (an OBJ without sk
  // lines) takes that method's when it loads (own_weights_or), computed into this
  // cache, which the ViewerApp of the run takes over (one cache: the views find them there).
  std::shared_ptr<const WeightsCache> weights_cache;
  CylinderParams cylinder;
  ViewSettings view;
  std::string heat_joint;  // --heat NAME|INDEX, resolved once the model is loaded
  std::string clip;        // --clip NAME
  double frame = -1.0;     // --frame F: start paused at F (< 0: play from 0)
  float blink = 0.0f;      // --blink AMOUNT: eyelids held that far shut, 0 open to 1 closed
  // --bind: start in the bind pose (in `view`).
  int width = 1280, height = 800;  // --size WxH, in screen units
  int frames = -1;                 // --frames N: run N frames, then exit 0 (< 0: until closed)
  std::string screenshot;          // --screenshot FILE: the last frame as PNG
  int lesson = 0;                  // --lesson NAME|N: start at that step of the lesson (1-based; 0: no lesson)
  // --select joint:NAME|INDEX or vertex:INDEX: start with it in the inspector, as a click would.
  std::string select;
  // --script FILE: a timeline script (skinlab-cli's format) plays on the first model.
  std::string script;
  // --fps N: a fixed time step, each frame moves the animation on by 1 / N s
  // (frame i shows time i / N, as skinlab-cli render --script --fps N); 0: wall time.
  double fps = 0.0;
  double auto_blink = 0.0;  // --auto-blink SECONDS: blink every SECONDS (0: off)
  // --split (or `split` in --show): the split view (in `view`), LBS | DQS unless
  // --split-methods A,B names its two methods or --split-weights A,B its two weight
  // sets (the halves then differ in that alone).
  // --print-frames: after each frame, print `skinlab: frame N at T`, T the monotonic clock
  // (CLOCK_MONOTONIC, seconds) when that frame read its input, so that a script driving
  // the viewer knows when an event it sent has been seen.
  bool print_frames = false;
  // --min-frame-ms N (for tests): each frame lasts at least N ms, holding the frame
  // rate low as software rendering does, so input handling is tested at 3 fps.
  int min_frame_ms = 0;
  // --lab DIR: the lab mode on the student's code in DIR (docs/lab.md), on the
  // cylinder; --question Q (with --lab): start with question Q's scene and panel entry.
  std::string lab;
  std::string lab_question;
  bool help = false;  // --help: print the help
  bool man = false;   // --man: print the manual page
};

// Throws UsageError with a one-line message naming the option at fault. The
// options are those of skinlab-cli's table (app/common/options.hpp), read by the
// same rules (app/common/option_values.hpp).
ViewerArgs parse_viewer_args(const std::vector<std::string>& args);

// The viewer's options (rows of the option table, with what the viewer says
// differently of them): what parse_viewer_args accepts and --help explains.
std::vector<OptionUse> viewer_options();
// The usage, the summary, MODEL and the options, for --help and the manual page.
CommandHelp viewer_help();

}  // namespace skinlab::viewer
