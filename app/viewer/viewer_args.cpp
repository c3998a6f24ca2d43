#include "app/viewer/viewer_args.hpp"

#include "app/common/option_values.hpp"
#include "app/common/options.hpp"
#include "app/common/computed_weights.hpp"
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
// applied in this order (so --split and --heat win over --show's reset).
constexpr ViewerOption kViewerOptions[] = {
    {"--help", [](const std::string&, ViewerArgs& a) { a.help = true; }},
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
    {"--min-frame-ms", [](const std::string& v, ViewerArgs& a) { a.min_frame_ms = parse_integer("--min-frame-ms", v, 0); }},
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
    {"--fps", [](const std::string& v, ViewerArgs& a) { a.fps = parse_fps(v); }},
    {"--auto-blink",
     [](const std::string& v, ViewerArgs& a) {
       a.auto_blink = parse_number("--auto-blink", v);
       if (a.auto_blink < kMinAutoBlinkInterval)
         throw UsageError("--auto-blink expects an interval of at least 0.25 seconds, not '" + v + "'");
     }},
};

std::vector<std::string> viewer_option_names() {
  std::vector<std::string> names = with_model_options({});
  for (const ViewerOption& o : kViewerOptions) names.push_back(o.name);
  return names;
}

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
  for (const Argument& arg : split_arguments("", words, viewer_option_names(), " (try skinlab --help)")) {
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

const char* viewer_usage() {
  return "usage: skinlab [MODEL ...] [--mesh F] [--skeleton F] [--animation F] [--texture F] [--names F]\n"
         "               [--weights own|heat|geodesic|rigid|linear|smooth] [--band W]\n"
         "               [--clip C] [--frame F] [--bind] [--blink AMOUNT]\n"
         "               [--show mesh,skeleton,weights,ground,bind,wireframe,axes,texture,untextured,panel,split,compare]\n"
         "               [--heat JOINT] [--skinning gpu|cpu] [--method lbs|dqs|cor] [--size WxH] [--frames N]\n"
         "               [--screenshot FILE] [--script FILE] [--fps N] [--auto-blink SECONDS] [--split]\n"
         "               [--split-methods lbs,dqs|dqs,cor|lbs,cor] [--split-weights own,heat|own,geodesic|heat,geodesic]\n"
         "               [--cor-sigma S] [--lesson NAME|N] [--select joint:NAME|INDEX|vertex:INDEX] [--print-frames]\n"
         "               [--min-frame-ms N]\n"
         "MODEL: cylinder, cat, a directory or a file (default: cat, or the cylinder when it cannot load)\n"
         "--weights: every model's own weights, or computed from its mesh and skeleton by heat or geodesic\n"
         "  (a mesh without weights of its own then takes those); rigid, linear, smooth: the cylinder's own\n"
         "--split-methods, --split-weights: the split view's halves differ in their method, or weight set\n"
         "--lesson: a step's name (cylinder-mesh, ..., heat-weights, ..., dqs-cor) or number\n"
         "Without a display, use `skinlab-cli render` to draw headless.\n";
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
    throw UsageError("--split-methods and --split-weights both choose what the split view's halves differ in: give one");
  refuse_with_script(options);  // as in skinlab-cli: the script chooses the pose
  for (const ViewerOption& o : kViewerOptions)
    if (options.has(o.name)) o.apply(options.get(o.name), a);
  return a;
}

}  // namespace skinlab::viewer
