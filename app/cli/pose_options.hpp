#pragma once
// The options that choose a pose, shared by export, render, measure and inspect:
// --clip NAME (default: the model's first clip), --frame F (inside the clip),
// --bind (the undeformed bind pose).
#include "app/cli/options.hpp"
#include "core/pose.hpp"

namespace skinlab::cli {

struct PoseChoice {
  bool bind = false;
  int clip = -1;
  double frame = 0.0;
};

// Throws UsageError for an unknown clip or a frame outside [0, keys - 1].
PoseChoice choose_pose(const Model& model, const Options& options);

// Fills `pose` for the choice.
void evaluate(const Model& model, const PoseChoice& choice, Pose& pose);

}  // namespace skinlab::cli
