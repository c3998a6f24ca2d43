#include "app/viewer/script_playback.hpp"

#include <cmath>

namespace skinlab::viewer {

ScriptPlayback::ScriptPlayback(const Model& model, TimelineScript script, const BlinkRig& blink)
    : script_(std::make_unique<TimelineScript>(std::move(script))) {
  bind_timeline(*script_, model, &blink);
  timeline_ = std::make_unique<Timeline>(model, *script_, &blink);
}

void ScriptPlayback::seek(double seconds) {
  const double d = duration();
  time_ = seconds < 0.0 ? 0.0 : seconds;
  // Past the end the sequence starts over (a script of no length stays at 0).
  if (time_ >= d) time_ = d > 0.0 ? std::fmod(time_, d) : 0.0;
}

void ScriptPlayback::advance(double seconds) { seek(time_ + (seconds > 0.0 ? seconds : 0.0)); }

void ScriptPlayback::evaluate(Pose& pose) { timeline_->evaluate(time_, pose); }

}  // namespace skinlab::viewer
