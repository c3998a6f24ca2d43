#include "core/anim/timeline_script.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace skinlab {

void bind_timeline(TimelineScript& script, const Model& model, const BlinkRig* blink) {
  for (TimelineEvent& e : script.events) {
    if (e.command == TimelineCommand::blink && (!blink || blink->empty()))
      throw file_error(script.file, e.line,
                       model.name + " cannot blink" +
                           (blink && !blink->why_empty.empty() ? " (" + blink->why_empty + ")" : std::string()));
    if (e.clip.empty()) continue;
    e.clip_index = model.find_clip(e.clip);
    if (e.clip_index < 0) {
      std::string names;
      for (const Clip& clip : model.clips) names += (names.empty() ? "" : ", ") + clip.name;
      throw file_error(script.file, e.line,
                       model.name + " has no clip '" + e.clip + "' (" +
                           (names.empty() ? std::string("it has none") : "it has " + names) + ")");
    }
  }
}

double timeline_duration(const TimelineScript& script, const Model& model) {
  if (script.end) return *script.end;
  int clip = model.clips.empty() ? -1 : 0;
  double speed = 1.0;
  bool playing = true;
  LoopMode mode = LoopMode::loop;
  double last = 0.0;
  double busy_until = 0.0;  // the end of the last fade or layer
  for (const TimelineEvent& e : script.events) {
    last = e.time;
    switch (e.command) {
      case TimelineCommand::play: clip = e.clip_index; break;
      case TimelineCommand::crossfade:
        clip = e.clip_index;
        if (playing && speed != 0.0) busy_until = std::max(busy_until, e.time + e.value / std::abs(speed));
        break;
      case TimelineCommand::blink: busy_until = std::max(busy_until, e.time + kBlinkSeconds); break;
      case TimelineCommand::layer:
        if (e.clip_index >= 0)
          busy_until = std::max(busy_until, e.time + model.clips[static_cast<std::size_t>(e.clip_index)].duration());
        break;
      case TimelineCommand::speed: speed = e.value; break;
      case TimelineCommand::loop: mode = e.mode; break;
      case TimelineCommand::seek:
      case TimelineCommand::seek_frame: break;
      case TimelineCommand::pause: playing = false; break;
      case TimelineCommand::resume: playing = true; break;
    }
  }
  double length = 0.0;
  if (clip >= 0 && playing && speed != 0.0)
    length = clip_period(model.clips[static_cast<std::size_t>(clip)], mode) / std::abs(speed);
  return std::max(last + length, busy_until);
}

long timeline_frame_count(double duration, double fps) {
  if (!(fps > 0.0) || !(duration >= 0.0)) return 1;
  const double frames = std::floor(duration * fps + 1e-6) + 1.0;
  return frames <= static_cast<double>(kMaxTimelineFrames) ? static_cast<long>(frames) : kMaxTimelineFrames + 1;
}

std::string timeline_frame_name(long index, long count) {
  std::string digits = std::to_string(index);
  std::size_t width = std::max<std::size_t>(4, std::to_string(std::max(0L, count - 1)).size());
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return "frame_" + digits + ".png";
}

Timeline::Timeline(const Model& model, const TimelineScript& script, const BlinkRig* blink)
    : script_(&script),
      blink_(blink ? *blink : BlinkRig{}),
      player_(model),
      duration_(timeline_duration(script, model)) {}

void Timeline::apply(const TimelineEvent& e) {
  switch (e.command) {
    case TimelineCommand::play: player_.play(e.clip_index); break;
    case TimelineCommand::crossfade: player_.crossfade(e.clip_index, e.value, e.easing); break;
    case TimelineCommand::blink:
      player_.blink(blink_);  // an empty rig: bind_timeline has refused the script
      break;
    case TimelineCommand::layer: player_.add_clip_layer(e.clip_index, static_cast<float>(e.value)); break;
    case TimelineCommand::speed: player_.set_speed(e.value); break;
    case TimelineCommand::loop: player_.set_loop_mode(e.mode); break;
    case TimelineCommand::seek: player_.seek(e.value); break;
    case TimelineCommand::seek_frame: player_.seek_frame(e.value); break;
    case TimelineCommand::pause: player_.set_playing(false); break;
    case TimelineCommand::resume: player_.set_playing(true); break;
  }
}

void Timeline::replay(double seconds) {
  player_.reset();
  for (const TimelineEvent& e : script_->events) {
    if (e.time > seconds) break;
    player_.advance_to(e.time);
    apply(e);
  }
  player_.advance_to(seconds);
}

void Timeline::evaluate(double seconds, Pose& pose) {
  replay(seconds);
  player_.evaluate(pose);
}

}  // namespace skinlab
