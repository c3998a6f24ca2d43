#include "app/cli/pose_options.hpp"

#include "core/io/timeline_script_reader.hpp"

namespace skinlab::cli {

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
  c.clip = 0;
  if (options.has("--clip")) {
    c.clip = model.find_clip(options.get("--clip"));
    if (c.clip < 0) {
      std::string names;
      for (const Clip& clip : model.clips) names += (names.empty() ? "" : ", ") + clip.name;
      throw UsageError("--clip: " + model.name + " has no clip '" + options.get("--clip") + "' (it has " +
                       names + ")");
    }
  }
  const Clip& clip = model.clips[static_cast<std::size_t>(c.clip)];
  if (options.has("--time") && !options.has("--script")) {
    if (options.has("--frame")) throw UsageError("--time and --frame both choose the pose: give one");
    const double t = options.number("--time", 0.0);
    if (t < 0.0) throw UsageError("--time " + options.get("--time") + " is negative");
    c.frame = t * clip.fps;
    c.end = ClipEnd::loop;
    return c;
  }
  c.frame = options.number("--frame", 0.0);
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
