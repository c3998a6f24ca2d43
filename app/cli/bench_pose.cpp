#include "app/cli/bench_pose.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "app/cli/bench_stats.hpp"
#include "app/cli/json_writer.hpp"
#include "core/anim/pose.hpp"
#include "core/anim/synthetic_model.hpp"
#include "core/error.hpp"
#include "core/io/model_loader.hpp"
#include "gpu/context.hpp"
#include "gpu/mesh_uniforms.hpp"
#include "gpu/shader_interface.hpp"

namespace skinlab::cli {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kEvaluations = 10000;
constexpr double kTargetUs = 50.0;

double us_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

struct PoseFigures {
  std::string name;
  int joints = 0;
  double sample_us = 0.0, finish_us = 0.0, upload_us = 0.0, total_us = 0.0;
};

// The skinning program for `joints` and its matrix array's location (the GPU
// path's upload: gpu/skinning_programs.cpp).
struct UploadTarget {
  gpu::ShaderProgram program;
  GLint matrices = -1;
  explicit UploadTarget(int joints) : program(gpu::mesh_program(SkinningMethod::linear_blend, joints)) {
    matrices = program.uniform((std::string(gpu::skinning_uniform::skinning) + "[0]").c_str());
    if (matrices < 0) throw Error("bench pose: the skinning program has no matrix array");
    program.use();
  }
};

PoseFigures measure_pose(const Model& model) {
  PoseFigures f;
  f.name = model.name;
  f.joints = model.joint_count();
  if (model.clips.empty()) throw Error("bench pose: " + model.name + " has no clip");
  const Clip& clip = model.clips[0];
  UploadTarget upload(f.joints);
  Pose pose;
  pose.resize(f.joints);
  std::vector<double> sample_us, finish_us, upload_us, total_us;
  for (auto* v : {&sample_us, &finish_us, &upload_us, &total_us}) v->reserve(kEvaluations);
  const double keys = static_cast<double>(clip.key_count());
  for (int i = -100; i < kEvaluations; ++i) {  // 100 to warm up
    const double frame = std::fmod(0.37 * static_cast<double>(i + 100), keys);
    const Clock::time_point t0 = Clock::now();
    sample(clip, frame, ClipEnd::loop, pose.local);
    if (model.has_scale) sample_scales(clip, frame, ClipEnd::loop, pose.scale);
    const Clock::time_point t1 = Clock::now();
    finish_pose(model, pose);
    const Clock::time_point t2 = Clock::now();
    glUniformMatrix4fv(upload.matrices, f.joints, GL_FALSE, glm::value_ptr(pose.skinning[0]));
    const Clock::time_point t3 = Clock::now();
    if (i < 0) continue;
    sample_us.push_back(us_between(t0, t1));
    finish_us.push_back(us_between(t1, t2));
    upload_us.push_back(us_between(t2, t3));
    total_us.push_back(us_between(t0, t3));
  }
  f.sample_us = median(sample_us);
  f.finish_us = median(finish_us);
  f.upload_us = median(upload_us);
  f.total_us = median(total_us);
  return f;
}

void print_pose_json(const std::vector<PoseFigures>& figures) {
  JsonWriter j;
  j.begin_object();
  for (const PoseFigures& f : figures) {
    j.key(f.joints == 1000 ? "synthetic_1000" : "cat");
    j.begin_object();
    j.field("joints", f.joints).field("sample_us", f.sample_us).field("finish_us", f.finish_us);
    j.field("upload_us", f.upload_us).field("total_us", f.total_us);
    j.end_object();
  }
  j.end_object();
  std::printf("%s\n", j.str().c_str());
}

void print_pose_table(const std::vector<PoseFigures>& figures) {
  std::printf(
      "bench pose: one frame's pose on the GPU path, CPU side, median of %d evaluations (us)\n"
      "sample: the clip at the frame; global: local to global, S_j and their dual quaternions;\n"
      "upload: glUniformMatrix4fv of the S_j (OSMesa, the skinning program in use)\n\n",
      kEvaluations);
  std::printf("%-36s %6s %9s %9s %9s %9s\n", "", "joints", "sample", "global", "upload", "total");
  for (const PoseFigures& f : figures)
    std::printf("%-36s %6d %9.2f %9.2f %9.2f %9.2f\n", f.name.c_str(), f.joints, f.sample_us, f.finish_us, f.upload_us,
                f.total_us);
  std::printf("\ntarget: the cat's pose <= %.0f us a frame: %s\n", kTargetUs,
              figures[0].total_us <= kTargetUs ? "met" : "NOT met");
}

}  // namespace

int bench_pose(const Options& o) {
  const std::unique_ptr<gpu::GlContext> context = gpu::create_headless_context();
  ModelRequest cat;
  cat.model = "cat";
  std::vector<PoseFigures> figures;
  figures.push_back(measure_pose(load_model(cat)));
  figures.push_back(measure_pose(make_synthetic_skeleton(1000)));
  if (o.has("--json")) print_pose_json(figures);
  else print_pose_table(figures);
  return 0;
}

}  // namespace skinlab::cli
