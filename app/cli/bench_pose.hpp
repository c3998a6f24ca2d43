#pragma once
// `skinlab-cli bench pose [--json]`: the CPU cost of one frame's pose on the GPU
// path, for the project's cat (37 joints) and a synthetic 1,000-joint skeleton
// (core/anim/synthetic_model.hpp): sampling the clip, local to global with the
// skinning matrices S_j and their dual quaternions (finish_pose), and the
// uniform upload's CPU side (glUniformMatrix4fv of the S_j on an OSMesa context,
// the skinning program in use). Each the median over 10,000 evaluations at
// frames spread over the clip; the total is each evaluation's sum, its median.
#include "app/common/options.hpp"

namespace skinlab::cli {

int bench_pose(const Options& o);

}  // namespace skinlab::cli
