#include "app/viewer/viewer_args.hpp"

#include <charconv>
#include <cmath>

#include "app/viewer/animation_controls.hpp"

namespace skinlab::viewer {

namespace {

double parse_number(const std::string& option, const std::string& text) {
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(x))
    throw UsageError(option + " expects a finite number, not '" + text + "'");
  return x;
}

int parse_integer(const std::string& option, const std::string& text, int min_value) {
  int x = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || ptr != text.data() + text.size() || x < min_value)
    throw UsageError(option + " expects an integer >= " + std::to_string(min_value) + ", not '" + text + "'");
  return x;
}

bool is_file_option(const std::string& name) {
  return name == "--mesh" || name == "--skeleton" || name == "--animation" || name == "--texture" ||
         name == "--names";
}

std::string& file_field(ModelRequest& r, const std::string& name) {
  if (name == "--mesh") return r.mesh;
  if (name == "--skeleton") return r.skeleton;
  if (name == "--animation") return r.animation;
  if (name == "--texture") return r.texture;
  return r.names;
}

}  // namespace

const char* viewer_usage() {
  return "usage: skinlab [MODEL ...] [--mesh F] [--skeleton F] [--animation F] [--texture F] [--names F]\n"
         "               [--weights rigid|linear|smooth] [--band W] [--clip C] [--frame F] [--bind] [--blink AMOUNT]\n"
         "               [--show mesh,skeleton,weights,ground,bind,wireframe,axes,texture,panel,split]\n"
         "               [--heat JOINT] [--skinning gpu|cpu] [--method lbs|dqs] [--size WxH] [--frames N]\n"
         "               [--screenshot FILE] [--script FILE] [--fps N] [--auto-blink SECONDS] [--split]\n"
         "               [--lesson N] [--select joint:NAME|INDEX|vertex:INDEX] [--print-frames]\n"
         "MODEL: cylinder, cat, a directory or a file (default: cat, or the cylinder when it cannot load)\n"
         "Without a display, use `skinlab-cli render` to draw headless.\n";
}

ViewerArgs parse_viewer_args(const std::vector<std::string>& args) {
  ViewerArgs a;
  // File options seen before any MODEL, handed to the first one.
  ModelRequest early;
  bool have_early = false;
  std::vector<std::string> seen;  // options given so far, to refuse repeats
  bool split = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      a.help = true;
      continue;
    }
    if (arg == "--bind") {  // no value, as in skinlab-cli
      a.view.bind_pose = true;
      continue;
    }
    if (arg == "--split") {  // no value; applied after --show, which would reset it
      split = true;
      continue;
    }
    if (arg == "--print-frames") {
      a.print_frames = true;
      continue;
    }
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0) {
      ModelRequest r;
      r.model = arg;
      a.models.push_back(r);
      continue;
    }
    std::string name = arg, value;
    const auto eq = arg.find('=');
    if (eq != std::string::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
    } else {
      if (i + 1 >= args.size()) throw UsageError(name + " needs a value");
      value = args[++i];
    }
    if (is_file_option(name)) {
      ModelRequest& target = a.models.empty() ? early : a.models.back();
      if (!file_field(target, name).empty()) throw UsageError(name + " given twice for one MODEL");
      file_field(target, name) = value;
      have_early = have_early || a.models.empty();
      continue;
    }
    for (const std::string& s : seen)
      if (s == name) throw UsageError(name + " given twice");
    seen.push_back(name);
    if (name == "--weights") {
      try {
        a.cylinder.weights = parse_cylinder_weights(value);
      } catch (const std::exception& e) {
        throw UsageError(std::string("--weights: ") + e.what());
      }
    } else if (name == "--band") {
      a.cylinder.band = static_cast<float>(parse_number(name, value));
    } else if (name == "--clip") {
      a.clip = value;
    } else if (name == "--frame") {
      a.frame = parse_number(name, value);
      if (a.frame < 0.0) throw UsageError("--frame expects a frame >= 0, not '" + value + "'");
    } else if (name == "--blink") {
      const double amount = parse_number(name, value);
      if (amount < 0.0 || amount > 1.0) throw UsageError("--blink " + value + " is outside 0 (open) to 1 (closed)");
      a.blink = static_cast<float>(amount);
    } else if (name == "--show") {
      const std::string bad = apply_show_list(value, a.view);
      if (!bad.empty())
        throw UsageError("--show: unknown item '" + bad +
                         "' (expected mesh, skeleton, weights, ground, bind, wireframe, axes, texture, panel, split)");
    } else if (name == "--heat") {
      a.heat_joint = value;
    } else if (name == "--skinning") {
      if (value != "gpu" && value != "cpu") throw UsageError("--skinning expects gpu or cpu, not '" + value + "'");
      a.view.display.skinning = value == "gpu" ? gpu::Skinning::gpu : gpu::Skinning::cpu;
    } else if (name == "--method") {
      if (value != "lbs" && value != "dqs") throw UsageError("--method expects lbs or dqs, not '" + value + "'");
      a.view.display.method = value == "lbs" ? gpu::SkinningMethod::lbs : gpu::SkinningMethod::dqs;
    } else if (name == "--size") {
      const auto x = value.find('x');
      if (x == std::string::npos) throw UsageError("--size expects WIDTHxHEIGHT, not '" + value + "'");
      a.width = parse_integer(name, value.substr(0, x), 1);
      a.height = parse_integer(name, value.substr(x + 1), 1);
    } else if (name == "--frames") {
      a.frames = parse_integer(name, value, 1);
    } else if (name == "--screenshot") {
      a.screenshot = value;
    } else if (name == "--lesson") {
      a.lesson = parse_integer(name, value, 1);
    } else if (name == "--select") {
      if (value.rfind("joint:", 0) != 0 && value.rfind("vertex:", 0) != 0)
        throw UsageError("--select expects joint:NAME, joint:INDEX or vertex:INDEX, not '" + value + "'");
      a.select = value;
    } else if (name == "--script") {
      a.script = value;
    } else if (name == "--fps") {
      a.fps = parse_number(name, value);
      if (!(a.fps > 0.0) || a.fps > 1000.0) throw UsageError("--fps " + value + " is outside (0, 1000]");
    } else if (name == "--auto-blink") {
      a.auto_blink = parse_number(name, value);
      if (a.auto_blink < kMinAutoBlinkInterval)
        throw UsageError("--auto-blink expects an interval of at least 0.25 seconds, not '" + value + "'");
    } else {
      throw UsageError("unknown option " + name + " (try skinlab --help)");
    }
  }
  if (have_early) {
    if (a.models.empty()) throw UsageError("--mesh, --skeleton, --animation, --texture and --names need a MODEL");
    for (const char* n : {"--mesh", "--skeleton", "--animation", "--texture", "--names"}) {
      std::string& early_value = file_field(early, n);
      if (early_value.empty()) continue;
      std::string& field = file_field(a.models.front(), n);
      if (!field.empty()) throw UsageError(std::string(n) + " given twice for one MODEL");
      field = early_value;
    }
  }
  for (ModelRequest& r : a.models) r.cylinder = a.cylinder;
  if (split) a.view.split = true;
  // As in skinlab-cli: the script chooses the pose.
  if (!a.script.empty()) {
    if (!a.clip.empty()) throw UsageError("--script and --clip both choose the pose: give one");
    if (a.frame >= 0.0) throw UsageError("--script and --frame both choose the pose: give one");
    if (a.view.bind_pose) throw UsageError("--script and --bind both choose the pose: give one");
  }
  if (!a.heat_joint.empty()) a.view.display.colouring = gpu::Colouring::heatmap;
  return a;
}

}  // namespace skinlab::viewer
