#pragma once
// Where a frame's time goes, for the panel: the pose (player and pose
// evaluation), the skinning (the CPU path's skinning and buffer upload, or the GPU
// path's joint upload), drawing (the rest of the scene's draw calls and the buffer
// swap, where llvmpipe rasterizes and, with vsync, the wait for the display), the interface (events, ImGui's frame, the
// panel, its draw) and what is left (other). The parts of a frame add up to its time by construction: `other` is the
// frame's time less the parts measured. Each part is smoothed the same way (an exponential moving average), so the
// smoothed parts add up to the smoothed frame time too.
#include <array>

namespace skinlab::viewer {

enum class FramePart { pose, skinning, drawing, interface, other };
inline constexpr int kFramePartCount = 5;
const char* frame_part_name(FramePart part);

class FrameBreakdown {
 public:
  // Ends the frame under way at `now_s` (seconds on any steady clock) and starts
  // the next; the first call only starts one.
  void next_frame(double now_s);
  // `seconds` of the frame under way spent on `part` (not `other`).
  void add(FramePart part, double seconds);
  // The smoothed milliseconds of each part, and of the whole frame; negative
  // before the first frame has ended.
  double ms(FramePart part) const { return smoothed_ms_[static_cast<std::size_t>(part)]; }
  double frame_ms() const { return smoothed_frame_ms_; }

 private:
  double frame_start_s_ = -1.0;
  std::array<double, kFramePartCount> current_s_{};
  std::array<double, kFramePartCount> smoothed_ms_{-1.0, -1.0, -1.0, -1.0, -1.0};
  double smoothed_frame_ms_ = -1.0;
};

}  // namespace skinlab::viewer
