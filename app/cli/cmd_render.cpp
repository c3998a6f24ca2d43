// skinlab-cli render MODEL --frame F [--size 800x600] [--show mesh,skeleton,weights,ground,bind,wireframe]
//   [--heat JOINT] [--skinning gpu|cpu] [--method lbs|dqs|cor] [--cor-sigma S] --out FILE.png
// skinlab-cli render MODEL --script FILE [--fps 30] [...] --out DIR/: one PNG per frame.
// A headless picture through OSMesa: the model in a pose, framed from a
// three-quarter view. Deterministic pixels for the same inputs on the same machine.
#include <cstdio>
#include <filesystem>

#include "app/cli/command.hpp"
#include "app/cli/deform.hpp"
#include "app/cli/pose_options.hpp"
#include "core/error.hpp"
#include "core/io/image_file.hpp"
#include "core/io/model_loader.hpp"
#include "gpu/headless.hpp"

namespace skinlab::cli {

namespace {

// --show: a comma-separated subset of what can be drawn.
gpu::DisplayOptions parse_show(const std::string& text) {
  gpu::DisplayOptions d;
  d.mesh = false;
  for_each_show_item(text, "mesh, skeleton, weights, ground, bind, wireframe, axes",
                     [&](std::string_view item) { return gpu::show_item(item, d); });
  return d;
}

// The directory the frames go to: made if missing (its parent must exist).
void make_frame_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec)) throw UsageError("--out " + dir + " is not a directory (a script renders one PNG per frame)");
  if (!fs::create_directory(dir, ec) || ec)
    throw Error(dir + ": cannot create the frame directory" + (ec ? " (" + ec.message() + ")" : std::string()));
}

int run(const Options& o) {
  const std::string out = o.required("--out");
  const DeformChoice deform_choice = choose_deform(o, "gpu");
  const glm::ivec2 size = parse_size(o.get("--size", "800x600"));
  gpu::DisplayOptions display = parse_show(o.get("--show", "mesh,ground"));
  display.skinning = deform_choice.skinning == "gpu" ? gpu::Skinning::gpu : gpu::Skinning::cpu;
  display.method = deform_choice.method;
  const Model model = load_model(o.model_request());
  if (o.has("--heat")) {
    display.colouring = gpu::Colouring::heatmap;
    display.heat_joint = require_joint(model, "--heat", o.get("--heat"));
  }
  const PoseChoice choice = choose_pose(model, o);
  // --script without --time: frames at t = i / fps over the script's duration
  // (timeline_script.hpp), written to DIR/frame_0000.png, frame_0001.png, ...
  const std::unique_ptr<Timeline> timeline = o.has("--time") ? nullptr : make_timeline(model, choice);
  if (!timeline && o.has("--fps")) throw UsageError("render: --fps needs --script (and no --time)");
  const double fps = timeline ? parse_fps(o.get("--fps", "30")) : 0.0;
  const long frames = timeline ? timeline_frame_count(timeline->duration(), fps) : 1;
  if (frames > kMaxTimelineFrames) {
    char why[160];
    std::snprintf(why, sizeof why, "render: the script lasts %g s: at %g fps that is more than %ld frames", timeline->duration(),
                  fps, kMaxTimelineFrames);
    throw UsageError(why);
  }
  Pose pose;
  if (!timeline) evaluate(model, choice, pose);

  gpu::HeadlessRenderer headless;
  gpu::Image image;
  {
    gpu::RenderModel gpu_model = headless.renderer().upload(model, load_model_textures(model));
    for (const std::string& w : gpu_model.warnings()) std::fprintf(stderr, "skinlab-cli: render: warning: %s\n", w.c_str());
    const gpu::FrameSettings settings = gpu::default_frame_settings(gpu_model, display, size);
    if (timeline) make_frame_directory(out);
    for (long i = 0; i < frames; ++i) {
      if (timeline) evaluate(model, choice, *timeline, static_cast<double>(i) / fps, pose);
      // Either method, on the GPU (its shader) or the CPU (its core job, drawn
      // unskinned); a model dqs cannot represent throws dual_quaternion_refusal's message.
      headless.render(gpu_model, pose, settings, image);
      if (timeline) write_png((std::filesystem::path(out) / timeline_frame_name(i, frames)).string(), image);
    }
  }
  if (!timeline) write_png(out, image);
  else std::printf("%ld frames, 0 to %g s at %g fps, in %s\n", frames, timeline->duration(), fps, out.c_str());
  return 0;
}

}  // namespace

const Command& render_command() {
  static const Command c{
      "render",
      "render [MODEL] --frame F|--time T [--clip-end loop|clamp]|--script FILE [--fps 30] [--clip C] [--size 800x600] [--show mesh,skeleton,weights,ground,bind,wireframe,axes] "
      "[--heat JOINT] [--blink AMOUNT] [--skinning gpu|cpu] [--method lbs|dqs|cor] [--cor-sigma S] [--weights rigid|linear|smooth] [--bind] --out FILE.png|DIR/",
      with_model_options({"--frame", "--clip", "--script", "--fps", "--time", "--clip-end", "--bind", "--out", "--skinning", "--method", "--cor-sigma",
                          "--size", "--show", "--heat", "--blink"}),
      1, run};
  return c;
}

}  // namespace skinlab::cli
