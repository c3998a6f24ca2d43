#pragma once
// A timeline script (core/anim/timeline_script.hpp, the format of skinlab-cli's
// --script) playing in the viewer: its own clock, moved by the frames' time,
// and the pose of core's Timeline at that clock, so the viewer at time T shows
// the pose `skinlab-cli render MODEL --script FILE --time T` draws. At the
// script's end the clock starts over: the sequence repeats.
#include <memory>

#include "core/anim/timeline_script.hpp"

namespace skinlab::viewer {

class ScriptPlayback {
 public:
  // Binds `script` to `model` (which must outlive this); `blink` is what its
  // blink lines play. Throws Error "FILE:LINE: message" as bind_timeline does.
  ScriptPlayback(const Model& model, TimelineScript script, const BlinkRig& blink);

  // Moves the script's clock on by `seconds` (>= 0), wrapping at the duration.
  void advance(double seconds);
  // Puts the clock at `seconds` (wrapped into [0, duration) the same way).
  void seek(double seconds);
  // The timeline's pose at the clock. Allocates nothing.
  void evaluate(Pose& pose);

  double time() const { return time_; }
  double duration() const { return timeline_->duration(); }
  const std::string& file() const { return script_->file; }
  // The player as the last evaluate() left it: clip, fade, layers, speed.
  const Player& player() const { return timeline_->player(); }

 private:
  std::unique_ptr<TimelineScript> script_;  // a fixed address for the Timeline
  std::unique_ptr<Timeline> timeline_;
  double time_ = 0.0;
};

}  // namespace skinlab::viewer
