// skinlab-cli bench gpu: frames per second at 1280 x 720 on an OSMesa context
// (4x multisampled and read back every frame, as `render` does) for 1, 16 and 64
// cats on a grid, each cat at its own phase of the first clip, drawn three ways:
//  - gpu:    Renderer::draw_model with GPU skinning (each cat's matrices uploaded);
//  - cpu:    FastSkinningJob for every cat (spread over the cores), then
//            Renderer::draw_model_deformed per cat: a buffer update and the static shader;
//  - static: the same cats skinned once, before timing, into vertex buffers of their
//            own and drawn with the static shader: no per-frame work but the draw,
//            the bound for GPU skinning on this renderer.
// All three draw the same surfaces untextured (the static draw here binds no texture).
#include "app/cli/bench_gpu.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "app/cli/json_writer.hpp"
#include "core/error.hpp"
#include "core/skin/fast_skinning.hpp"
#include "core/io/model_loader.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/thread_pool.hpp"
#include "gpu/camera.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/headless.hpp"
#include "gpu/image.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/renderer.hpp"
#include "gpu/shader_program.hpp"

namespace skinlab::cli {

namespace {

using Clock = std::chrono::steady_clock;
using namespace skinlab::gpu;

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kCatCounts[] = {1, 16, 64};
constexpr int kWarmupFrames = 2, kTimedFrames = 9;

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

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

// The static shader with the uniforms the renderer gives it, looked up once.
struct StaticDraw {
  ShaderProgram program;
  GLint placement = -1, view_projection = -1, eye = -1, light = -1, colouring = -1, textured = -1;

  StaticDraw() {
    ProgramDesc d;
    d.stages = {{GL_VERTEX_SHADER, &shader_source("mesh.vert")}, {GL_FRAGMENT_SHADER, &shader_source("mesh.frag")}};
    program = ShaderProgram(d);
    placement = program.uniform("u_placement");
    view_projection = program.uniform("u_view_projection");
    eye = program.uniform("u_eye");
    light = program.uniform("u_light_direction");
    colouring = program.uniform("u_colouring");
    textured = program.uniform("u_textured");
    if (placement < 0 || view_projection < 0) throw Error("bench gpu: the static shader lacks its matrices");
  }

  void begin(const OrbitCamera& camera) const {
    program.use();
    const glm::mat4 vp =
        projection_matrix(camera, static_cast<float>(kWidth) / static_cast<float>(kHeight)) * view_matrix(camera);
    glUniformMatrix4fv(view_projection, 1, GL_FALSE, glm::value_ptr(vp));
    const glm::vec3 e = eye_position(camera);
    glUniform3fv(eye, 1, glm::value_ptr(e));
    const glm::vec3 towards_light = glm::normalize(e - camera.target + glm::vec3(0.0f, 0.5f * camera.distance, 0.0f));
    glUniform3fv(light, 1, glm::value_ptr(towards_light));
    glUniform1i(colouring, 0);
    glUniform1i(textured, 0);
  }
};

struct Figures {
  double gpu = 0, cpu = 0, static_draw = 0;  // frames per second
};

}  // namespace

int bench_gpu(const Options& o, const std::string& model_name) {
  ModelRequest request;
  request.model = model_name;
  const Model model = load_model(request);
  const std::size_t n = model.mesh.vertex_count();
  const int max_cats = *std::max_element(std::begin(kCatCounts), std::end(kCatCounts));
  const int cores = ThreadPool::hardware_threads();
  ThreadPool pool(cores);

  // Declared before the GL objects below, so they are destroyed first, in its context.
  HeadlessRenderer headless;
  Renderer& renderer = headless.renderer();
  RenderModel render_model = renderer.upload(model);
  Framebuffer target(kWidth, kHeight, 4);
  const StaticDraw static_draw;
  Image image, gpu_image;

  // Per cat: a pose, and the CPU path's deformed arrays; all sized here, once.
  std::vector<Pose> poses(static_cast<std::size_t>(max_cats));
  for (Pose& p : poses) p.resize(model.joint_count());
  std::vector<std::vector<glm::vec3>> positions(static_cast<std::size_t>(max_cats), std::vector<glm::vec3>(n)),
      normals(static_cast<std::size_t>(max_cats), std::vector<glm::vec3>(n));
  // Returns false (rather than throwing, as it also runs on the pool's threads) when
  // the sizes do not fit together; the joint indices are checked once, below.
  const auto skin_cat = [&](int cat, bool check_joints) {
    const auto c = static_cast<std::size_t>(cat);
    FastSkinningJob job;
    job.rest_positions = model.mesh.positions;
    job.rest_normals = model.mesh.normals;
    job.joints = model.weights.joints;
    job.weights = model.weights.weights;
    job.skinning_matrices = poses[c].skinning;
    job.positions = positions[c];
    job.normals = normals[c];
    return (!check_joints || job.validate()) && job.run();
  };
  if (model.mesh.normals.size() != n) throw Error("bench gpu: " + model.name + " has no normals");
  const Error misfit("bench gpu: " + model.name + ": its skinning inputs do not fit together");

  // The static cats: skinned once at frame 0 into buffers of their own.
  std::vector<std::unique_ptr<MeshBuffers>> static_cats;
  for (int cat = 0; cat < max_cats; ++cat) {
    evaluate(model, phase(cat), poses[static_cast<std::size_t>(cat)]);
    if (!skin_cat(cat, cat == 0)) throw misfit;
    Mesh skinned = model.mesh;
    skinned.positions = positions[static_cast<std::size_t>(cat)];
    skinned.normals = normals[static_cast<std::size_t>(cat)];
    static_cats.push_back(std::make_unique<MeshBuffers>(skinned, model.weights));
  }

  DisplayOptions display;
  display.texture = false;
  display.ground = false;
  std::vector<Figures> figures;
  std::vector<std::size_t> covered;  // pixels off the background in the last frame, per count and way
  for (const int cats : kCatCounts) {
    const std::vector<glm::mat4> placements = grid_placements(render_model.motion_bounds(), cats);
    FrameSettings settings;
    settings.size = {kWidth, kHeight};
    settings.display = display;  // GPU skinning for draw_model
    settings.camera = frame_bounds(placed_bounds(render_model.motion_bounds(), placements),
                                   static_cast<float>(kWidth) / static_cast<float>(kHeight));
    Image background;
    target.bind();
    renderer.begin_frame(settings);
    renderer.end_frame();
    target.read_back(background);

    // The three ways take turns frame by frame, so that a busy moment of the machine
    // costs each alike; the figures are medians over the timed frames.
    enum Way { kGpu, kCpu, kStatic, kWays };
    std::vector<double> times[kWays];
    for (int frame = 0; frame < kWarmupFrames + kTimedFrames; ++frame) {
      for (const Way way : {kGpu, kCpu, kStatic}) {
        const Clock::time_point start = Clock::now();
        if (way != kStatic)
          for (int cat = 0; cat < cats; ++cat)
            evaluate(model, frame + phase(cat), poses[static_cast<std::size_t>(cat)]);
        if (way == kCpu) {
          std::atomic<bool> ok{true};
          pool.run(cores, [&](int part) {
            for (int cat = part; cat < cats; cat += cores)
              if (!skin_cat(cat, false)) ok = false;
          });
          if (!ok) throw misfit;
        }
        target.bind();
        renderer.begin_frame(settings);
        for (int cat = 0; cat < cats; ++cat) {
          const auto c = static_cast<std::size_t>(cat);
          if (way == kGpu) renderer.draw_model(render_model, poses[c], placements[c]);
          else if (way == kCpu)
            renderer.draw_model_deformed(render_model, poses[c], positions[c], normals[c], placements[c]);
        }
        if (way == kStatic) {
          static_draw.begin(settings.camera);
          for (int cat = 0; cat < cats; ++cat) {
            const auto c = static_cast<std::size_t>(cat);
            glUniformMatrix4fv(static_draw.placement, 1, GL_FALSE, glm::value_ptr(placements[c]));
            static_cats[c]->bind_rest();
            static_cats[c]->draw_triangles();
          }
        }
        renderer.end_frame();
        target.read_back(image);  // waits for the frame to be drawn
        if (frame >= kWarmupFrames) times[way].push_back(std::chrono::duration<double>(Clock::now() - start).count());
        if (frame + 1 == kWarmupFrames + kTimedFrames) {
          covered.push_back(count_differing_pixels(image, background, 8));
          // The GPU and CPU ways drew the same cats in the same poses: the same picture
          // but for rounding at the edges.
          if (way == kGpu) gpu_image = image;
          if (way == kCpu && count_differing_pixels(image, gpu_image, 32) > image.rgba.size() / 4 / 100)
            throw Error("bench gpu: the GPU- and CPU-skinned frames differ in more than 1% of the pixels");
          // --out: the last GPU-skinned frame of the most cats, to look at.
          if (o.has("--out") && way == kGpu && cats == max_cats) write_png(o.get("--out"), image);
        }
      }
    }
    double fps[kWays];
    for (int way = 0; way < kWays; ++way) fps[way] = 1.0 / median(times[way]);
    figures.push_back({fps[kGpu], fps[kCpu], fps[kStatic]});
  }
  // Every way drew something in every count, or the figures mean nothing.
  for (const std::size_t c : covered)
    if (c == 0) throw Error("bench gpu: a frame came out empty (nothing but the background)");

  if (o.has("--json")) {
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
    return 0;
  }
  std::printf("bench gpu: %s (%zu vertices, %zu triangles) at %d x %d, OSMesa, 4x multisampled, read back each frame;\n"
              "machine: %d cores; median of %d frames after %d warm-up frames\n\n",
              model.name.c_str(), n, model.mesh.triangle_count(), kWidth, kHeight, cores, kTimedFrames,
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
  return 0;
}

}  // namespace skinlab::cli
