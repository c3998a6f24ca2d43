#pragma once
// SKINLAB_TRACE_START=1: one stderr line per step of the start-up, "skinlab: start
// STEP at S s" (seconds since the process started, as the first-frame line), so a
// slow start says where its time went without a profiler. Silent otherwise.
namespace skinlab::viewer {

// Prints the line when the variable is set; `step` is a literal.
void trace_start(const char* step);

}  // namespace skinlab::viewer
