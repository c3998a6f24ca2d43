#include "app/cli/pose_options.hpp"

namespace skinlab::cli {

PoseChoice choose_pose(const Model& model, const Options& options) {
  PoseChoice c;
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
  c.frame = options.number("--frame", 0.0);
  const int last = clip.key_count() - 1;
  if (c.frame < 0.0 || c.frame > last)
    throw UsageError("--frame " + options.get("--frame") + " is outside clip '" + clip.name + "' (0 to " +
                     std::to_string(last) + ")");
  return c;
}

void evaluate(const Model& model, const PoseChoice& choice, Pose& pose) {
  if (choice.bind) evaluate_bind_pose(model, pose);
  else evaluate_pose(model, choice.clip, choice.frame, ClipEnd::clamp, pose);
}

}  // namespace skinlab::cli
