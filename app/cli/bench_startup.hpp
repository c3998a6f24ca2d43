#pragma once
// `skinlab-cli bench startup [--model M] [--json]`: the viewer started on the
// current display with `--frames 1`, five times: from the process's start to its
// first frame swapped (the "first frame after" line it prints), and its peak
// resident memory (getrusage's ru_maxrss of the child); beside the same figures of
// skinlab-bare-viewer (tools/bare_viewer: GLFW + glad + ImGui and nothing else),
// the floor. Medians of the five. Needs a display (DISPLAY): without one, a
// UsageError (exit 2) that says to run it under xvfb-run.
#include "app/common/options.hpp"

namespace skinlab::cli {

int bench_startup(const Options& o);

}  // namespace skinlab::cli
