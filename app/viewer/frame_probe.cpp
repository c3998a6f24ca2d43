#include "app/viewer/frame_probe.hpp"

#include <chrono>
#include <thread>

#include "app/viewer/process_clock.hpp"
#include "app/viewer/script_output.hpp"
#include "app/viewer/start_trace.hpp"

namespace skinlab::viewer {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

FrameProbe::FrameProbe(const ViewerArgs& args, AllocationCount allocations, Clock clock)
    : frames_(args.frames),
      print_frames_(args.print_frames),
      min_frame_ms_(args.min_frame_ms),
      allocations_(allocations),
      clock_(clock) {}

void FrameProbe::begin_frame(int frame) {
  frame_ = frame;
  allocations_before_ = allocations_();
  frame_start_ = lap_start_ = clock_();
  breakdown_.next_frame(frame_start_);
}

void FrameProbe::lap(FramePart part, const char* first_frame_step) {
  const double now = clock_();
  breakdown_.add(part, now - lap_start_);
  lap_start_ = now;
  if (frame_ == 0 && first_frame_step) trace_start(first_frame_step);
}

void FrameProbe::lap_scene(double skinning_seconds, const char* first_frame_step) {
  const double now = clock_();
  breakdown_.add(FramePart::skinning, skinning_seconds);
  breakdown_.add(FramePart::drawing, now - lap_start_ - skinning_seconds);
  lap_start_ = now;
  if (frame_ == 0 && first_frame_step) trace_start(first_frame_step);
}

void FrameProbe::frame_work_done() {
  allocations_last_frame_ = allocations_() - allocations_before_;
  if (frames_ > 0 && 2 * (frame_ - counted_from_) >= frames_) steady_allocations_ += allocations_last_frame_;
}

void FrameProbe::end_frame(const gpu::OrbitCamera& camera) {
  if (frame_ == 0 && frames_ > 0) report_first_frame(seconds_since_process_start());  // what bench startup reads
  if (!print_frames_) return;
  // Whenever the view changed since the last frame, so a test sees whether input moved the camera.
  const glm::mat4 view = gpu::view_matrix(camera);
  if (view != printed_view_) {
    printed_view_ = view;
    report_view(view);
  }
  report_frame(frame_, frame_start_);
}

void FrameProbe::hold_min_frame() const {
  if (min_frame_ms_ <= 0) return;
  // A slow frame, as software rendering gives (events pile up meanwhile).
  const double left = frame_start_ + 1e-3 * min_frame_ms_ - clock_();
  if (left > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
}

void FrameProbe::finish() const {
  if (frames_ > 0) report_allocations(frames_, allocations_(), steady_allocations_, frames_ / 2);
}

}  // namespace skinlab::viewer
