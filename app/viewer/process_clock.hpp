#pragma once
// Seconds since this process started, by the kernel's record of its start
// (/proc/self/stat, in clock ticks: 10 ms steps) against the boot clock: what
// the viewer reports as its time to the first frame, loader and libraries included.
namespace skinlab::viewer {

// -1 when /proc cannot say.
double seconds_since_process_start();

}  // namespace skinlab::viewer
