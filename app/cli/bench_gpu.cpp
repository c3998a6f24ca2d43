// skinlab-cli bench gpu: frames per second at 1280 x 720 on an OSMesa context
// (4x multisampled and read back every frame, as `render` does) for 1, 16 and 64
// cats on a grid, each cat at its own phase of the first clip, drawn three ways:
//  - gpu:    Renderer::draw_model with GPU skinning (each cat's matrices uploaded);
//  - cpu:    FastSkinningJob for every cat (spread over the cores), then
//            Renderer::draw_model_deformed per cat: a buffer update and the static shader;
//  - static: the same cats skinned once, before timing, into vertex buffers of their
//            own and drawn with the static shader (Renderer::draw_mesh): no per-frame
//            work but the draw, the bound for GPU skinning on this renderer.
// All three draw the same surfaces untextured.
#include "app/cli/bench_gpu.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "core/error.hpp"
#include "core/anim/pose.hpp"
#include "core/io/image_file.hpp"
#include "core/io/model_loader.hpp"
#include "core/skin/fast_skinning.hpp"
#include "core/skin/thread_pool.hpp"
#include "gpu/camera.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/headless.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/renderer.hpp"

namespace skinlab::cli {

namespace {

using Clock = std::chrono::steady_clock;
using namespace skinlab::gpu;

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kCatCounts[] = {1, 16, 64};
constexpr int kMaxCats = *std::max_element(std::begin(kCatCounts), std::end(kCatCounts));
constexpr int kWarmupFrames = 2, kTimedFrames = 9;

// Where cat i stands: a square grid, one model size and a bit apart.
std::vector<glm::mat4> grid_placements(const Bounds& motion, int count) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const glm::vec3 size = motion.max - motion.min;
  const float step = 1.15f * std::max(size.x, size.z);
  std::vector<glm::mat4> out;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 offset(step * static_cast<float>(i % side), 0.0f, step * static_cast<float>(i / side));
    out.push_back(glm::translate(glm::mat4(1.0f), offset));
  }
  return out;
}

Bounds placed_bounds(const Bounds& motion, const std::vector<glm::mat4>& placements) {
  Bounds b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const glm::mat4& p : placements) {
    const glm::vec3 t(p[3]);
    b.min = glm::min(b.min, motion.min + t);
    b.max = glm::max(b.max, motion.max + t);
  }
  return b;
}

double phase(int cat) { return 3.7 * cat; }  // frames: the cats do not move in step

void evaluate(const Model& model, double frame, Pose& pose) {
  if (model.clips.empty()) evaluate_bind_pose(model, pose);
  else evaluate_pose(model, 0, frame, ClipEnd::loop, pose);
}

struct Figures {
  double gpu = 0, cpu = 0, static_draw = 0;  // frames per second
};

enum Way { kGpu, kCpu, kStatic, kWays };

// The cats, their poses and deformed arrays (all sized once), and the GL side.
class Bench {
 public:
  explicit Bench(const Model& model)
      : model_(model),
        render_model_(headless_.renderer().upload(model, load_model_textures(model))),
        target_(kWidth, kHeight, 4),
        poses_(kMaxCats),
        positions_(kMaxCats, std::vector<glm::vec3>(model.mesh.vertex_count())),
        normals_(kMaxCats, std::vector<glm::vec3>(model.mesh.vertex_count())) {
    if (model.mesh.normals.size() != model.mesh.vertex_count())
      throw Error("bench gpu: " + model.name + " has no normals");
    for (Pose& p : poses_) p.resize(model.joint_count());
    // The static cats: skinned once at frame 0 into buffers of their own.
    for (int cat = 0; cat < kMaxCats; ++cat) {
      const auto c = static_cast<std::size_t>(cat);
      evaluate(model, phase(cat), poses_[c]);
      if (!skin_cat(cat, cat == 0)) throw misfit();
      Mesh skinned = model.mesh;
      skinned.positions = positions_[c];
      skinned.normals = normals_[c];
      static_cats_.push_back(std::make_unique<MeshBuffers>(skinned, model.weights));
    }
  }

  int cores() const { return cores_; }

  // One cat count: the three ways take turns frame by frame, so that a busy
  // moment of the machine costs each alike; the figures are medians over the
  // timed frames. Checks the last frames and writes --out's picture.
  Figures run(int cats, const Options& o) {
    const std::vector<glm::mat4> placements = grid_placements(render_model_.motion_bounds(), cats);
    FrameSettings settings;
    settings.size = {kWidth, kHeight};
    settings.display.texture = false;
    settings.display.ground = false;  // GPU skinning for draw_model
    settings.camera = frame_bounds(placed_bounds(render_model_.motion_bounds(), placements),
                                   static_cast<float>(kWidth) / static_cast<float>(kHeight));
    Image background, image, gpu_image;
    draw_frame(settings, {}, 0, kStatic, background);
    std::vector<double> times[kWays];
    for (int frame = 0; frame < kWarmupFrames + kTimedFrames; ++frame)
      for (const Way way : {kGpu, kCpu, kStatic}) {
        const Clock::time_point start = Clock::now();
        draw_frame(settings, placements, frame, way, image);  // waits for the frame to be drawn
        if (frame >= kWarmupFrames) times[way].push_back(std::chrono::duration<double>(Clock::now() - start).count());
        if (frame + 1 < kWarmupFrames + kTimedFrames) continue;
        check_last_frame(way, image, background, gpu_image);
        // --out: the last GPU-skinned frame of the most cats, to look at.
        if (o.has("--out") && way == kGpu && cats == kMaxCats) write_png(o.get("--out"), image);
      }
    return {1.0 / median(times[kGpu]), 1.0 / median(times[kCpu]), 1.0 / median(times[kStatic])};
  }

 private:
  Error misfit() const { return Error("bench gpu: " + model_.name + ": its skinning inputs do not fit together"); }

  // Returns false (rather than throwing, as it also runs on the pool's threads) when
  // the sizes do not fit together; the joint indices are checked once, in the constructor.
  bool skin_cat(int cat, bool check_joints) {
    const auto c = static_cast<std::size_t>(cat);
    FastSkinningJob job;
    job.rest_positions = model_.mesh.positions;
    job.rest_normals = model_.mesh.normals;
    job.joints = model_.weights.joints;
    job.weights = model_.weights.weights;
    job.skinning_matrices = poses_[c].skinning;
    job.positions = positions_[c];
    job.normals = normals_[c];
    return (!check_joints || job.validate()) && job.run();
  }

  // The cats of `placements` at `frame`, one way, read back into `out`; with
  // no placements the background alone. The static way draws the cats skinned at frame 0.
  void draw_frame(const FrameSettings& settings, const std::vector<glm::mat4>& placements, int frame, Way way,
                  Image& out) {
    const int cats = static_cast<int>(placements.size());
    if (way != kStatic)
      for (int cat = 0; cat < cats; ++cat) evaluate(model_, frame + phase(cat), poses_[static_cast<std::size_t>(cat)]);
    if (way == kCpu) {
      std::atomic<bool> ok{true};
      pool_.run(cores_, [&](int part) {
        for (int cat = part; cat < cats; cat += cores_)
          if (!skin_cat(cat, false)) ok = false;
      });
      if (!ok) throw misfit();
    }
    Renderer& renderer = headless_.renderer();
    target_.bind();
    renderer.begin_frame(settings);
    for (int cat = 0; cat < cats; ++cat) {
      const auto c = static_cast<std::size_t>(cat);
      if (way == kGpu) renderer.draw_model(render_model_, poses_[c], placements[c]);
      else if (way == kCpu)
        renderer.draw_model_deformed(render_model_, poses_[c], positions_[c], normals_[c], placements[c]);
      else renderer.draw_mesh(*static_cats_[c], placements[c]);
    }
    renderer.end_frame();
    target_.read_back(out);
  }

  // Every way drew something, and the GPU and CPU ways drew the same cats in the
  // same poses: the same picture but for rounding at the edges.
  static void check_last_frame(Way way, const Image& image, const Image& background, Image& gpu_image) {
    if (count_differing_pixels(image, background, 8) == 0)
      throw Error("bench gpu: a frame came out empty (nothing but the background)");
    if (way == kGpu) gpu_image = image;
    if (way == kCpu && count_differing_pixels(image, gpu_image, 32) > image.rgba.size() / 4 / 100)
      throw Error("bench gpu: the GPU- and CPU-skinned frames differ in more than 1% of the pixels");
  }

  const Model& model_;
  const int cores_ = ThreadPool::hardware_threads();
  ThreadPool pool_{cores_};
  // Declared before the GL objects below, so they are destroyed first, in its context.
  HeadlessRenderer headless_;
  RenderModel render_model_;
  Framebuffer target_;
  std::vector<std::unique_ptr<MeshBuffers>> static_cats_;
  std::vector<Pose> poses_;
  std::vector<std::vector<glm::vec3>> positions_, normals_;
};

void print_json(const std::vector<Figures>& figures, int cores) {
  JsonWriter j;
  j.begin_object();
  j.key("cats").begin_array();
  for (const int c : kCatCounts) j.value(c);
  j.end_array();
  j.key("gpu_fps").begin_array();
  for (const Figures& f : figures) j.value(f.gpu);
  j.end_array();
  j.key("cpu_fps").begin_array();
  for (const Figures& f : figures) j.value(f.cpu);
  j.end_array();
  j.key("static_fps").begin_array();
  for (const Figures& f : figures) j.value(f.static_draw);
  j.end_array();
  j.field("threads", cores);
  j.end_object();
  std::printf("%s\n", j.str().c_str());
}

void print_table(const Model& model, const std::vector<Figures>& figures, int cores) {
  std::printf(
      "bench gpu: %s (%zu vertices, %zu triangles) at %d x %d, OSMesa, 4x multisampled, read back each frame;\n"
      "machine: %d cores; median of %d frames after %d warm-up frames\n\n",
      model.name.c_str(), model.mesh.vertex_count(), model.mesh.triangle_count(), kWidth, kHeight, cores, kTimedFrames,
      kWarmupFrames);
  std::printf("%6s %12s %12s %12s   %s\n", "cats", "gpu fps", "cpu fps", "static fps", "gpu / static");
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const Figures& f = figures[i];
    std::printf("%6d %12.1f %12.1f %12.1f   %.0f%%\n", kCatCounts[i], f.gpu, f.cpu, f.static_draw,
                100.0 * f.gpu / f.static_draw);
  }
  const Figures& most = figures.back();
  std::printf("\ntarget: GPU skinning at %d cats >= 80%% of the static draw: %s (%.0f%%)\n", kCatCounts[2],
              most.gpu >= 0.8 * most.static_draw ? "met" : "NOT met", 100.0 * most.gpu / most.static_draw);
}

}  // namespace

int bench_gpu(const Options& o, const std::string& model_name) {
  ModelRequest request;
  request.model = model_name;
  const Model model = load_model(request);
  Bench bench(model);
  std::vector<Figures> figures;
  for (const int cats : kCatCounts) figures.push_back(bench.run(cats, o));
  if (o.has("--json")) print_json(figures, bench.cores());
  else print_table(model, figures, bench.cores());
  return 0;
}

}  // namespace skinlab::cli
