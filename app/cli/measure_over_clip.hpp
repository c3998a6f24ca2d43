#pragma once
// `skinlab-cli measure MODEL --clip C --method lbs,dqs,cor --over-clip [--csv FILE]
// [--plot FILE.png]`: every frame of the clip by each method (core's
// compare_over_clip), the worst and mean of each measure per method printed,
// one CSV row per frame, and the curves drawn by the headless renderer.
#include "app/common/options.hpp"

namespace skinlab::cli {

int measure_over_clip(const Options& o);

}  // namespace skinlab::cli
