#include "app/viewer/viewer_args.hpp"

#include "app/common/computed_weights.hpp"
#include "app/common/option_values.hpp"
#include "app/common/options.hpp"
#include "app/viewer/animation_controls.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/split_view.hpp"

namespace skinlab::viewer {

namespace {

// An option that sets the first view (or the run): what its value does.
struct ViewerOption {
  const char* name;
  void (*apply)(const std::string& value, ViewerArgs& a);
};

// The viewer's options beside MODEL, the file options, --weights and --band,
// applied in this order (so --split and --heat win over --show's reset). What each
// means is its row of the option table (app/common/option_table.hpp), or what
// viewer_options() says of it.
constexpr ViewerOption kViewerOptions[] = {
    {"--clip", [](const std::string& v, ViewerArgs& a) { a.clip = v; }},
    {"--frame",
     [](const std::string& v, ViewerArgs& a) {
       a.frame = parse_number("--frame", v);
       if (a.frame < 0.0) throw UsageError("--frame expects a frame >= 0, not '" + v + "'");
     }},
    {"--bind", [](const std::string&, ViewerArgs& a) { a.view.bind_pose = true; }},
    {"--blink", [](const std::string& v, ViewerArgs& a) { a.blink = parse_blink(v); }},
    {"--show", [](const std::string& v, ViewerArgs& a) { apply_show_list(v, a.view); }},
    {"--split", [](const std::string&, ViewerArgs& a) { a.view.split = true; }},
    {"--split-methods",
     [](const std::string& v, ViewerArgs& a) {
       const MethodPair pair = parse_split_methods(v);  // implies --split
       a.view.split = true;
       a.view.split_differs = SplitSetting::method;
       a.view.split_left = pair.left;
       a.view.split_right = pair.right;
     }},
    {"--split-weights",
     [](const std::string& v, ViewerArgs& a) {
       const WeightSetPair pair = parse_split_weights(v);  // implies --split
       a.view.split = true;
       a.view.split_differs = SplitSetting::weights;
       a.view.split_weights = {pair.left, pair.right};
     }},
    {"--cor-sigma", [](const std::string& v, ViewerArgs& a) { a.view.cor_sigma = parse_cor_sigma(v); }},
    {"--print-frames", [](const std::string&, ViewerArgs& a) { a.print_frames = true; }},
    {"--min-frame-ms",
     [](const std::string& v, ViewerArgs& a) { a.min_frame_ms = parse_integer("--min-frame-ms", v, 0); }},
    {"--heat",
     [](const std::string& v, ViewerArgs& a) {
       a.heat_joint = v;  // resolved once the model is loaded
       a.view.display.colouring = gpu::Colouring::heatmap;
     }},
    {"--skinning", [](const std::string& v, ViewerArgs& a) { a.view.display.skinning = parse_skinning(v); }},
    {"--method", [](const std::string& v, ViewerArgs& a) { a.view.display.method = parse_method(v); }},
    {"--size",
     [](const std::string& v, ViewerArgs& a) {
       const glm::ivec2 size = parse_size(v);
       a.width = size.x;
       a.height = size.y;
     }},
    {"--frames", [](const std::string& v, ViewerArgs& a) { a.frames = parse_integer("--frames", v, 1); }},
    {"--screenshot", [](const std::string& v, ViewerArgs& a) { a.screenshot = v; }},
    {"--lesson", [](const std::string& v, ViewerArgs& a) { a.lesson = parse_lesson_step(v) + 1; }},
    {"--select",
     [](const std::string& v, ViewerArgs& a) {
       if (v.rfind("joint:", 0) != 0 && v.rfind("vertex:", 0) != 0)
         throw UsageError("--select expects joint:NAME, joint:INDEX or vertex:INDEX, not '" + v + "'");
       a.select = v;
     }},
    {"--script", [](const std::string& v, ViewerArgs& a) { a.script = v; }},
    {"--lab", [](const std::string& v, ViewerArgs& a) { a.lab = v; }},
    {"--question", [](const std::string& v, ViewerArgs& a) { a.lab_question = v; }},
    {"--fps", [](const std::string& v, ViewerArgs& a) { a.fps = parse_fps(v); }},
    {"--auto-blink",
     [](const std::string& v, ViewerArgs& a) {
       a.auto_blink = parse_number("--auto-blink", v);
       if (a.auto_blink < kMinAutoBlinkInterval)
         throw UsageError("--auto-blink expects an interval of at least 0.25 seconds, not '" + v + "'");
     }},
    {"--help", [](const std::string&, ViewerArgs& a) { a.help = true; }},
    {"--man", [](const std::string&, ViewerArgs& a) { a.man = true; }},
};

// A file option for `target`, once per MODEL.
void set_file(ModelRequest& target, const std::string& option, const std::string& value) {
  std::string& field = file_field(target, option);
  if (!field.empty()) throw UsageError(option + " given twice for one MODEL");
  field = value;
}

// The command line's MODELs, each with the file options after it (those before
// any MODEL go to the first); every other option into `options`, once each.
std::vector<ModelRequest> split_models(const std::vector<std::string>& args, Options& options) {
  std::vector<std::string> words = args;
  for (std::string& w : words)
    if (w == "-h") w = "--help";
  std::vector<ModelRequest> models;
  ModelRequest early;
  bool have_early = false;
  for (const Argument& arg : split_arguments("", words, viewer_options(), " (try skinlab --help)")) {
    if (arg.positional()) {
      models.emplace_back().model = arg.value;
    } else if (is_file_option(arg.name)) {
      have_early = have_early || models.empty();
      set_file(models.empty() ? early : models.back(), arg.name, arg.value);
    } else {
      options.set(arg.name, arg.value);
    }
  }
  if (!have_early) return models;
  if (models.empty()) throw UsageError("--mesh, --skeleton, --animation, --texture and --names need a MODEL");
  for (const char* n : kFileOptions)
    if (const std::string& v = file_field(early, n); !v.empty()) set_file(models.front(), n, v);
  return models;
}

}  // namespace

std::vector<OptionUse> viewer_options() {
  static const std::vector<OptionUse> uses = [] {
    std::vector<OptionUse> u = with_model_options({});
    for (const ViewerOption& o : kViewerOptions) u.emplace_back(o.name);
    // What the viewer says differently of the table's options: its first view.
    const ViewerArgs defaults;
    OptionUse& weights = use_in(u, "--weights");
    weights.meaning = weights.row().meaning +
                      "; every model's weight set at the start (a mesh without weights of its own takes the "
                      "computed ones)";
    use_in(u, "--clip").meaning = "the clip played, by name (default: the model's first)";
    OptionUse& frame = use_in(u, "--frame");
    frame.meaning = "start paused at frame F of the clip (without it: playing from frame 0)";
    frame.default_value = "";
    use_in(u, "--bind").meaning = "start in the bind pose";
    use_in(u, "--blink").meaning = "the eyelids held that far shut: 0 open to 1 closed";
    OptionUse& show = use_in(u, "--show");
    show.meaning = "what is drawn at the start, a comma-separated list of " + viewer_show_items();
    show.default_value = "mesh,skeleton,ground,panel";
    OptionUse& size = use_in(u, "--size");
    size.meaning = "the window's width and height in screen units";
    size.default_value = std::to_string(defaults.width) + "x" + std::to_string(defaults.height);
    use_in(u, "--skinning").default_value = "gpu";
    use_in(u, "--script").meaning =
        "a timeline script plays on the first model, over and over (docs/formats.md); not with --frame, --clip or "
        "--bind";
    OptionUse& lesson = use_in(u, "--lesson");
    lesson.meaning = "start the lesson at the step named NAME (" + std::string(lesson_step(0).name) + " to " +
                     lesson_step(lesson_step_count() - 1).name + ", " + std::to_string(lesson_step_count()) +
                     " steps: docs/viewer.md), or at its step N (from 1)";
    use_in(u, "--lab").meaning =
        "the lab mode: the cylinder (or the first MODEL, such as the course's cat) drawn by the student's own "
        "functions in DIR beside the reference's, rebuilt as its files are saved (docs/lab.md)";
    use_in(u, "--question").meaning = "with --lab: start on question Q's scene (Q3 to Q28) and its diagnosis";
    use_in(u, "--fps").meaning =
        "a fixed time step: each frame moves the animation on by 1/N s (without it: the clock)";
    return u;
  }();
  return uses;
}

CommandHelp viewer_help() {
  return {"skinlab",
          "[MODEL ...]",
          "the interactive viewer: models skinned live on the GPU, their skeleton and weights, the lesson, the "
          "methods side by side; without a display, skinlab-cli render draws headless",
          {{"MODEL", "each one opened into the model list: " + model_argument_meaning() +
                         " (without one: cat, or the cylinder when it cannot load)"}},
          viewer_options()};
}

ViewerArgs parse_viewer_args(const std::vector<std::string>& args) {
  ViewerArgs a;
  Options options;
  a.models = split_models(args, options);
  // --weights: the cylinder's mode, or every model's weight set; --band: the cylinder's.
  const WeightsChoice weights = parse_weights_choice(options.get("--weights", "own"));
  if (weights.cylinder) a.cylinder.weights = *weights.cylinder;
  a.view.weights = {weights.computed};
  a.cylinder.band = static_cast<float>(options.number("--band", a.cylinder.band));
  a.weights_cache = std::make_shared<const WeightsCache>();
  for (ModelRequest& r : a.models) {
    r.cylinder = a.cylinder;
    if (weights.computed && r.model != "cylinder") r.weights = own_weights_or(*weights.computed, a.weights_cache);
  }
  if (options.has("--split-methods") && options.has("--split-weights"))
    throw UsageError(
        "--split-methods and --split-weights both choose what the split view's halves differ in: give one");
  refuse_with_script(options);  // as in skinlab-cli: the script chooses the pose
  for (const ViewerOption& o : kViewerOptions)
    if (options.has(o.name)) o.apply(options.get(o.name), a);
  if (!a.lab_question.empty() && a.lab.empty()) throw UsageError("--question needs --lab DIR");
  if (!a.lab.empty()) {
    // The lab's scene: the model shown, the first MODEL (the course's cat, Q24-25;
    // the cylinder is listed after it), else the cylinder rather than the default cat.
    if (a.models.empty()) {
      a.models.emplace_back().model = "cylinder";
      a.models.back().cylinder = a.cylinder;
    }
    a.view.lab = true;
    // The split view: yours | reference, unless its halves were given another difference.
    if (!options.has("--split-methods") && !options.has("--split-weights")) a.view.split_differs = SplitSetting::lab;
  }
  return a;
}

}  // namespace skinlab::viewer
