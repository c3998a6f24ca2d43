#pragma once
// What the frame loop (ui/main.cpp) measures and reports, kept out of the loop so
// that it reads as the frame does: poll, new frame, update, windows, render, swap.
// Between those steps the loop calls lap(): the time since the last lap goes to a
// part of the panel's breakdown (frame_breakdown.hpp). The probe also counts each
// frame's C++ heap allocations, traces the first frame's steps (start_trace.hpp),
// prints what a scripted run asks for (script_output.hpp: --print-frames' view and
// frame lines, --frames' first-frame and allocation lines), knows when a --frames
// run ends and holds each frame to --min-frame-ms. No window: the tests drive it
// with a clock and an allocation counter of their own.
#include <cstdint>

#include "app/viewer/frame_breakdown.hpp"
#include "app/viewer/viewer_args.hpp"
#include "gpu/camera.hpp"

namespace skinlab::viewer {

// Seconds on the steady clock (CLOCK_MONOTONIC, as Python's time.monotonic).
double steady_seconds();

class FrameProbe {
 public:
  using Clock = double (*)();                   // seconds, never going back
  using AllocationCount = std::uint64_t (*)();  // the process's C++ heap allocations so far

  // `args`: --frames, --print-frames, --min-frame-ms. The viewer counts with
  // ui/allocation_counter.hpp (which only the executable has).
  FrameProbe(const ViewerArgs& args, AllocationCount allocations, Clock clock = steady_seconds);

  // Frame `frame` (from 0) starts, before it polls its events: that time is the one
  // --print-frames prints. Ends the breakdown's frame before it.
  void begin_frame(int frame);
  // The time since the last lap (or begin_frame) went to `part`; other: to no part
  // measured (the breakdown counts it as what is left). On the first frame,
  // `first_frame_step` (a literal, or null) names the start-up step that ended.
  void lap(FramePart part, const char* first_frame_step = nullptr);
  // The same for the scene's drawing, of which `skinning_seconds` (the renderer's
  // skinning and upload) go to skinning.
  void lap_scene(double skinning_seconds, const char* first_frame_step = nullptr);
  // The frame's own work is done: its allocations are counted, before a screenshot
  // (which allocates its path and its file) or the script output.
  void frame_work_done();
  // After the swap: the first frame's line (--frames), the view matrix when `camera`
  // moved and the frame's line (--print-frames).
  void end_frame(const gpu::OrbitCamera& camera);
  // The --frames N run's frames count from `frame` (the lab's first answers come some
  // frames in: skinlab --lab), its steady half then the last N / 2 from there.
  void count_frames_from(int frame) {
    counted_from_ = frame;
    steady_allocations_ = 0;
  }
  // Whether `frame` is the last of a --frames N run.
  bool ends_run(int frame) const { return frames_ > 0 && frame + 1 >= frames_; }
  // --min-frame-ms N: sleeps until the frame begun last has lasted N ms.
  void hold_min_frame() const;
  // After the loop: the allocations line of a --frames run.
  void finish() const;

  const FrameBreakdown& breakdown() const { return breakdown_; }
  // The C++ heap allocations of the last frame's own work (the panel's developer section).
  std::uint64_t allocations_last_frame() const { return allocations_last_frame_; }
  // Their sum over the second half of a --frames run (frames N / 2 to N - 1, from
  // count_frames_from's).
  std::uint64_t steady_allocations() const { return steady_allocations_; }

 private:
  int frames_ = -1;
  bool print_frames_ = false;
  int min_frame_ms_ = 0;
  AllocationCount allocations_;
  Clock clock_;
  FrameBreakdown breakdown_;
  int frame_ = -1, counted_from_ = 0;
  double frame_start_ = 0.0, lap_start_ = 0.0;
  std::uint64_t allocations_before_ = 0, allocations_last_frame_ = 0, steady_allocations_ = 0;
  glm::mat4 printed_view_{0.0f};  // the last view matrix printed (none yet: no view is 0)
};

}  // namespace skinlab::viewer
