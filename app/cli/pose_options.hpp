#pragma once
// The options that choose a pose, shared by export, render, measure and inspect:
// --clip NAME (default: the model's first clip), --frame F (inside the clip),
// --time SECONDS (instead of --frame: that time of the clip, wrapping around at
// its end with the clip's one loop period, clip.hpp's loop_period), --bind (the
// undeformed bind pose). One rule for all: none of the three is frame 0.
#include <initializer_list>
#include <memory>
#include <vector>

#include "app/common/option_values.hpp"
#include "core/anim/blink.hpp"
#include "core/anim/pose.hpp"
#include "core/anim/timeline_script.hpp"

namespace skinlab::cli {

struct PoseChoice {
  bool bind = false;
  int clip = -1;
  double frame = 0.0;
  // --time T (without --script): frame T * fps. Times up to the clip's duration sample
  // it directly (T = duration is the last key); later ones wrap around with the
  // clip's loop period (or are held at the last key with --clip-end clamp).
  ClipEnd end = ClipEnd::clamp;
  // --script FILE (with --time T for a single pose): the timeline's pose at T.
  std::shared_ptr<const TimelineScript> script;
  double time = 0.0;
  // --blink AMOUNT: the eyelids closed that far on top of the pose (0 open, 1 shut).
  float blink = 0.0f;
  std::shared_ptr<const BlinkRig> blink_rig;  // set with --blink (and --script)
};

// The choice's script playing on `model` (nullptr when the choice has none),
// for a command that evaluates many times (render's frames). `model` and
// `choice` must outlive it.
std::unique_ptr<Timeline> make_timeline(const Model& model, const PoseChoice& choice);

// The options among --frame, --time, --bind and --script that a command takes
// (`names`, in that order) as one group of alternatives: its usage line shows
// "[--frame F (default 0)|--time T|...]", frame 0 being what none of them gives.
std::vector<OptionUse> pose_options(std::initializer_list<const char*> names);

// Throws UsageError for an unknown clip or a frame outside [0, keys - 1].
PoseChoice choose_pose(const Model& model, const Options& options);

// Fills `pose` for the choice.
void evaluate(const Model& model, const PoseChoice& choice, Pose& pose);
// The same for a script's pose at `seconds`, from make_timeline(model, choice).
void evaluate(const Model& model, const PoseChoice& choice, Timeline& timeline, double seconds, Pose& pose);

}  // namespace skinlab::cli
