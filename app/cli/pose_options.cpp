#include "app/cli/pose_options.hpp"

#include <algorithm>

#include "core/io/timeline_script_reader.hpp"

namespace skinlab::cli {

// --clip-end loop|clamp: what a --time past the clip's end shows (default loop).
static ClipEnd past_end(const Options& options) {
  const std::string end = options.get("--clip-end");
  if (end == "loop") return ClipEnd::loop;
  if (end == "clamp") return ClipEnd::clamp;
  throw UsageError("--clip-end: '" + end + "' is not offered (expected loop or clamp)");
}

// The clip's own reading of time T, as glTF players and Blender read it: [0, duration]
// samples the clip directly, so T = duration is the last key (a hair of rounding in
// the T given is forgiven); only later times wrap around or are held.
static void choose_time(const Clip& clip, double t, ClipEnd past, PoseChoice& c) {
  const double duration = clip.duration();
  if (t <= duration + 1e-6 * std::max(1.0, duration)) {
    c.frame = std::min(t, duration) * clip.fps;
    c.end = ClipEnd::clamp;
    return;
  }
  c.frame = (past == ClipEnd::clamp ? duration : t) * clip.fps;
  c.end = past;
}

// --blink AMOUNT in [0, 1]; UsageError when outside or when the model cannot blink.
static void choose_blink(const Model& model, const Options& options, PoseChoice& c) {
  if (!options.has("--blink")) return;
  c.blink = parse_blink(options.get("--blink"));
  auto rig = std::make_shared<BlinkRig>(make_blink_rig(model));
  if (rig->empty()) throw UsageError("--blink: " + model.name + " cannot blink: " + rig->why_empty);
  c.blink_rig = std::move(rig);
}

// --script FILE [--time T]: the timeline's pose at T (default 0). The script is
// read and its clip names checked here, so a bad line fails before any output.
static void choose_script(const Model& model, const Options& options, PoseChoice& c) {
  refuse_with_script(options);
  c.time = options.number("--time", 0.0);
  if (c.time < 0.0) throw UsageError("--time " + options.get("--time") + " is negative");
  // The rig a script's `blink` lines play (kept with --blink's, which is the same).
  if (!c.blink_rig) c.blink_rig = std::make_shared<BlinkRig>(make_blink_rig(model));
  auto script = std::make_shared<TimelineScript>(parse_timeline_file(options.get("--script")));
  bind_timeline(*script, model, c.blink_rig.get());
  c.script = std::move(script);
}

std::vector<OptionUse> pose_options(std::initializer_list<const char*> names) {
  std::vector<OptionUse> uses;
  for (const char* n : names) uses.push_back(OptionUse(n).in_group("pose"));
  return uses;
}

std::unique_ptr<Timeline> make_timeline(const Model& model, const PoseChoice& choice) {
  if (!choice.script) return nullptr;
  return std::make_unique<Timeline>(model, *choice.script, choice.blink_rig.get());
}

PoseChoice choose_pose(const Model& model, const Options& options) {
  PoseChoice c;
  choose_blink(model, options, c);
  if (options.has("--script")) {
    choose_script(model, options, c);
    return c;
  }
  c.bind = options.has("--bind");
  if (model.clips.empty()) {
    if (options.has("--clip")) throw UsageError(model.name + " has no clips");
    c.bind = true;
    return c;
  }
  c.clip = options.has("--clip") ? require_clip(model, options.get("--clip")) : 0;
  const Clip& clip = model.clips[static_cast<std::size_t>(c.clip)];
  if (options.has("--time") && !options.has("--script")) {
    if (options.has("--frame")) throw UsageError("--time and --frame both choose the pose: give one");
    const double t = options.number("--time", 0.0);
    if (t < 0.0) throw UsageError("--time " + options.get("--time") + " is negative");
    choose_time(clip, t, past_end(options), c);
    return c;
  }
  if (options.has("--clip-end")) throw UsageError("--clip-end goes with --time (a --frame is always inside the clip)");
  c.frame = options.number("--frame");
  const int last = clip.key_count() - 1;
  if (c.frame < 0.0 || c.frame > last)
    throw UsageError("--frame " + options.get("--frame") + " is outside clip '" + clip.name + "' (0 to " +
                     std::to_string(last) + ")");
  return c;
}

void evaluate(const Model& model, const PoseChoice& choice, Timeline& timeline, double seconds, Pose& pose) {
  timeline.evaluate(seconds, pose);
  if (choice.blink_rig && choice.blink > 0.0f) {
    apply_blink(*choice.blink_rig, choice.blink, pose.local);
    finish_pose(model, pose);
  }
}

void evaluate(const Model& model, const PoseChoice& choice, Pose& pose) {
  if (choice.script) {
    evaluate(model, choice, *make_timeline(model, choice), choice.time, pose);
    return;
  }
  if (choice.bind) evaluate_bind_pose(model, pose);
  else evaluate_pose(model, choice.clip, choice.frame, choice.end, pose);
  if (choice.blink_rig && choice.blink > 0.0f) {
    apply_blink(*choice.blink_rig, choice.blink, pose.local);
    finish_pose(model, pose);
  }
}

}  // namespace skinlab::cli
