// skinlab-cli render: a headless picture through OSMesa (with --script, one PNG per frame): the model in a pose, framed
// from a three-quarter view (or --view's). Deterministic pixels for the same inputs on the same machine.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include "app/cli/command.hpp"
#include "app/cli/deform.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/pose_options.hpp"
#include "app/cli/render_camera.hpp"
#include "core/analysis/framing.hpp"
#include "core/error.hpp"
#include "core/io/image_file.hpp"
#include "core/io/model_loader.hpp"
#include "gpu/headless.hpp"

namespace skinlab::cli {

namespace {

// The directory the frames go to: made if missing (its parent must exist).
void make_frame_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec))
    throw UsageError("--out " + dir + " is not a directory (a script renders one PNG per frame)");
  if (!fs::create_directory(dir, ec) || ec)
    throw Error(dir + ": cannot create the frame directory" + (ec ? " (" + ec.message() + ")" : std::string()));
}

// --out FILE for one picture: PNG or JPEG by its extension, anything else refused;
// a PNG to an existing target that is not a file (/dev/stdout, a FIFO), whatever its name.
ImageFormat output_format(const Options& o, const std::string& out) {
  check_output_name(o, "--out", out, {".png", ".jpg", ".jpeg"}, "picture");
  return is_stream_target(out) ? ImageFormat::png : *image_format_for(out);
}

// "frame i of N, about S s left" on stderr, rewritten in place, only on a terminal.
class Progress {
 public:
  explicit Progress(long frames) : frames_(frames), shown_(frames > 1 && isatty(fileno(stderr))) {}
  void frame_done(long i) {
    if (!shown_) return;
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left = spent / static_cast<double>(i + 1) * static_cast<double>(frames_ - i - 1);
    std::fprintf(stderr, "\rframe %ld of %ld, about %.0f s left   ", i + 1, frames_, left);
    if (i + 1 == frames_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  long frames_;
  bool shown_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// How many frames a script renders at --fps (refused past kMaxTimelineFrames); 1 without a script.
long frame_count(const Timeline* timeline, const Options& o, double& fps) {
  if (!timeline && o.has("--fps")) throw UsageError("render: --fps needs --script (and no --time)");
  fps = timeline ? parse_fps(o.get("--fps")) : 0.0;
  const long frames = timeline ? timeline_frame_count(timeline->duration(), fps) : 1;
  if (frames > kMaxTimelineFrames) {
    char why[160];
    std::snprintf(why, sizeof why, "render: the script lasts %g s: at %g fps that is more than %ld frames",
                  timeline->duration(), fps, kMaxTimelineFrames);
    throw UsageError(why);
  }
  return frames;
}

// --view, --focus and --zoom on the frame's camera; without them, the default framing.
void place_camera(const Model& model, const Options& o, const gpu::RenderModel& gpu_model, SkinningMethod method,
                  const CentresSource& centres, long frames, const std::function<void(long, Pose&)>& pose_at,
                  gpu::FrameSettings& settings) {
  const CameraChoice camera = choose_camera(model, o);
  std::vector<glm::vec3> points;
  if (camera.focus_joint >= 0) {
    points = focus_points(model, camera.focus_joint, method, frames, pose_at, centres);
    if (points.empty())
      throw UsageError("--focus: joint '" + o.get("--focus") + "' of " + model.name + " drives no vertex");
    points = joint_focus_points(model, std::move(points));
  } else {
    points = gpu_model.framing_points();
  }
  settings.camera =
      choose_orbit(camera, points, static_cast<float>(settings.size.x) / static_cast<float>(settings.size.y));
}

int run(const Options& o) {
  const std::string out = o.required("--out");
  const DeformChoice deform_choice = choose_deform(o);
  const glm::ivec2 size = parse_size(o.get("--size"));
  gpu::DisplayOptions display;
  read_show_list(o.get("--show"), kCommonShowItems, display);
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
  double fps = 0.0;
  const long frames = frame_count(timeline.get(), o, fps);
  const ImageFormat format = timeline ? ImageFormat::png : output_format(o, out);  // frames are PNG
  const auto pose_at = [&](long i, Pose& p) {
    if (timeline) evaluate(model, choice, *timeline, static_cast<double>(i) / fps, p);
    else evaluate(model, choice, p);
  };
  Pose pose;
  gpu::HeadlessRenderer headless;
  gpu::Image image;
  {
    gpu::RenderModel gpu_model =
        headless.renderer().upload(model, load_model_textures(model), deform_choice.cor.centres());
    for (const std::string& w : gpu_model.warnings())
      std::fprintf(stderr, "skinlab-cli: render: warning: %s\n", w.c_str());
    gpu::FrameSettings settings = gpu::default_frame_settings(gpu_model, display, size);
    place_camera(model, o, gpu_model, deform_choice.method, deform_choice.cor.centres(), frames, pose_at, settings);
    if (timeline) make_frame_directory(out);
    Progress progress(frames);
    for (long i = 0; i < frames; ++i) {
      pose_at(i, pose);
      // Either method, on the GPU (its shader) or the CPU (its core job, drawn
      // unskinned); a model dqs cannot represent throws dual_quaternion_refusal's message.
      headless.render(gpu_model, pose, settings, image);
      if (timeline) write_png((std::filesystem::path(out) / timeline_frame_name(i, frames)).string(), image);
      progress.frame_done(i);
    }
  }
  if (!timeline) write_image(out, image, format);
  if (!timeline) report_written(o, out);
  else if (!o.has("--quiet"))
    std::printf("%ld frames, 0 to %g s at %g fps, in %s\n", frames, timeline->duration(), fps, out.c_str());
  return 0;
}

}  // namespace

const Command& render_command() {
  static const Command c = [] {
    Command r{
        "render",
        "[MODEL]",
        "a picture drawn headless (OSMesa, no display): one pose as PNG or JPEG, or a script's frames",
        with_model_options(option_list(
            {pose_options({"--frame", "--time", "--bind", "--script"}),
             {"--clip", "--clip-end",
              OptionUse("--fps").with_meaning("with --script: the frames rendered per second").with_default("30"),
              "--blink", OptionUse("--size").with_default("800x600"), OptionUse("--show").with_default("mesh,ground"),
              "--heat", OptionUse("--skinning").with_default("gpu"), "--method", "--cor-sigma", "--view", "--focus",
              "--zoom", "--quiet",
              OptionUse("--out")
                  .with_value("FILE.png|FILE.jpg|DIR/")
                  .with_meaning(
                      "the picture written, PNG or JPEG by its name; with --script, a directory for one PNG a frame")
                  .as_required()}})),
        1,
        run};
    use_in(r.options, "--script").meaning =
        "the frames of a timeline script (docs/formats.md), into --out DIR/; with --time T, the one at T";
    return r;
  }();
  return c;
}

}  // namespace skinlab::cli
