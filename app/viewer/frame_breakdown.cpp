#include "app/viewer/frame_breakdown.hpp"

namespace skinlab::viewer {

namespace {

constexpr double kKeep = 0.9;  // the smoothing: 90% of the old value, 10% of the new frame

void smooth(double& value, double sample) { value = value < 0.0 ? sample : kKeep * value + (1.0 - kKeep) * sample; }

}  // namespace

const char* frame_part_name(FramePart part) {
  switch (part) {
    case FramePart::pose: return "pose";
    case FramePart::skinning: return "skinning";
    case FramePart::drawing: return "drawing";
    case FramePart::interface: return "interface";
    case FramePart::other: return "other";
  }
  return "?";
}

void FrameBreakdown::next_frame(double now_s) {
  if (frame_start_s_ >= 0.0) {
    const double frame_s = now_s - frame_start_s_;
    double measured_s = 0.0;
    for (int p = 0; p < kFramePartCount - 1; ++p) measured_s += current_s_[static_cast<std::size_t>(p)];
    current_s_[static_cast<std::size_t>(FramePart::other)] = frame_s - measured_s;
    for (std::size_t p = 0; p < current_s_.size(); ++p) smooth(smoothed_ms_[p], 1e3 * current_s_[p]);
    smooth(smoothed_frame_ms_, 1e3 * frame_s);
  }
  frame_start_s_ = now_s;
  current_s_.fill(0.0);
}

void FrameBreakdown::add(FramePart part, double seconds) {
  if (part != FramePart::other) current_s_[static_cast<std::size_t>(part)] += seconds;
}

}  // namespace skinlab::viewer
