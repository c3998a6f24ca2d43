#pragma once
// Timeline scripts: a small line-based file of timed player commands, so that
// playback (crossfades, blinks, speed, loop modes) can be reproduced without a
// window. The format is documented in docs/formats.md ("Timeline scripts"):
//
//   # walk, ease into sitting, blink on the way
//   play walk
//   at 1.0 crossfade sit 0.5 ease-in-out
//   at 1.2 blink
//   end 3
//
// core/io/timeline_script_reader.hpp reads the text into events (no model needed);
// bind_timeline resolves clip names against a model; Timeline evaluates the pose at any time.
#include <optional>
#include <string>
#include <vector>

#include "core/anim/blink.hpp"
#include "core/math/easing.hpp"
#include "core/anim/player.hpp"

namespace skinlab {

enum class TimelineCommand { play, crossfade, blink, layer, speed, loop, seek, seek_frame, pause, resume };

struct TimelineEvent {
  double time = 0.0;  // seconds on the script's clock
  int line = 0;       // 1-based, for messages
  TimelineCommand command = TimelineCommand::play;
  std::string clip;     // play, crossfade, layer
  int clip_index = -1;  // filled by bind_timeline
  double value = 0.0;   // crossfade seconds, layer weight, speed, seek seconds or frame
  Easing easing = Easing::linear;
  LoopMode mode = LoopMode::loop;
};

struct TimelineScript {
  std::string file;                   // as given, for messages
  std::vector<TimelineEvent> events;  // in time order (file order at equal times)
  std::optional<double> end;          // from an `end T` line
  int end_line = 0;
};

// Resolves clip names to the model's clip indices; a `blink` line needs a
// non-empty `blink` rig. Throws Error "FILE:LINE: message" naming the line of an
// unknown clip or of a blink the model cannot do.
void bind_timeline(TimelineScript& script, const Model& model, const BlinkRig* blink);

// How long the script runs: its `end T` if it has one; otherwise its last
// event's time plus one period of the clip playing after that event (at the
// speed then in force; nothing more when paused or at speed 0), and at least
// until every crossfade and layer it started has finished.
double timeline_duration(const TimelineScript& script, const Model& model);

// The frames of a script rendered at `fps` (> 0): t_i = i / fps for
// i = 0 .. floor(duration * fps), both ends included (a hair of rounding is
// forgiven, so 3 s at 30 fps is 91 frames, the last at exactly 3 s).
// Computed in double: a count above kMaxTimelineFrames comes back as
// kMaxTimelineFrames + 1 (too many to render), never as an overflowed cast.
inline constexpr long kMaxTimelineFrames = 10000;  // 5.5 min at 30 fps; each is a PNG
long timeline_frame_count(double duration, double fps);
// "frame_0000.png" for index 0: zero-padded to 4 digits, or to as many as the
// last index of `count` frames needs, so the names sort in time order.
std::string timeline_frame_name(long index, long count);

// A bound script playing on a model. evaluate(t) replays the events from the
// start up to t, jumping from one event time to the next, so the pose at t is
// a function of t alone: the same bits whether frames are visited in order at
// any rate, skipped, or revisited. Allocates nothing after construction.
class Timeline {
 public:
  // The model and the script must outlive the timeline; `blink` (nullptr or an
  // empty rig: none) is what a `blink` line plays and is copied.
  Timeline(const Model& model, const TimelineScript& script, const BlinkRig* blink);

  void evaluate(double seconds, Pose& pose);
  // The player as the last evaluate() left it (clip, fade, layers).
  const Player& player() const { return player_; }
  double duration() const { return duration_; }

 private:
  void replay(double seconds);
  void apply(const TimelineEvent& event);

  const TimelineScript* script_;
  BlinkRig blink_;
  Player player_;
  double duration_ = 0.0;
};

}  // namespace skinlab
