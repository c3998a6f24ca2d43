#include "app/viewer/lab_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "app/viewer/script_output.hpp"
#include "core/model/skeleton.hpp"
#include "gpu/palette.hpp"
#include "lab/host/lab_library.hpp"
#include "lab/host/lab_shader.hpp"
#include "lab/reference/lab_types.hpp"

namespace skinlab::viewer {

using namespace lab_host;

LabSession::LabSession(std::string dir, LabBuildSettings settings)
    : watch_(std::move(dir), std::move(settings)), faults_reported_(kLabFunctionCount) {}

LabSession::~LabSession() = default;

void LabSession::want_scene(SceneRequest request) {
  request.serial = ++serial_;
  scene_wanted_ = request;
  model_wanted_.reset();
  send_next();
}

void LabSession::want_scene(ModelSceneRequest request) {
  request.serial = ++serial_;
  model_wanted_ = std::move(request);
  scene_wanted_.reset();
  send_next();
}

void LabSession::forget_scene() {
  ++serial_;
  scene_wanted_.reset();
  model_wanted_.reset();
  model_request_.reset();
  have_request_ = false;
  scene_.reset();
  drop_pose();
  pose_wanted_ = -1;
}

void LabSession::drop_pose() {
  pose_.reset();
  errors_.clear();
  max_error_ = 0.0f;
  vertices_off_ = 0;
}

int LabSession::scene_joints() const {
  return model_request_ ? static_cast<int>(model_request_->parents.size()) : kLabCylinderJoints;
}

void LabSession::want_pose(int elapsed_ms, bool bind_pose) {
  pose_wanted_ = bind_pose ? kBindPose : elapsed_ms;
  send_next();
}

void LabSession::start_worker() {
  worker_.reset();
  in_flight_ = false;
  scene_sent_ = false;
  scene_in_flight_ = false;
  pose_sent_ = -1;
  if (shader_sent_ && !shader_wanted_) shader_wanted_ = std::move(shader_sent_);  // asked of the old worker: again
  shader_sent_.reset();
  worker_error_.clear();
  try {
    worker_ = std::make_unique<LabWorkerClient>(*built_);
  } catch (const std::exception& e) {
    worker_error_ = e.what();
    std::fprintf(stderr, "skinlab: %s\n", e.what());
  }
}

void LabSession::want_shader() {
  lab_host::LabFunctions text;
  try {
    lab_host::read_lab_shader(built_->shader, text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinlab: %s\n", e.what());
  }
  shader_not_started_ = text.skinning_vert.empty() || lab_host::shader_not_started(text.skinning_vert);
  shader_wanted_.reset();
  built_shader_.reset();
  if (!shader_not_started_) built_shader_ = ShaderTrial{false, "", text.skinning_vert_path, text.skinning_vert};
  shader_wanted_ = built_shader_;
}

std::optional<LabSession::ShaderTrial> LabSession::take_shader_trial() {
  std::optional<ShaderTrial> t = std::move(shader_trial_);
  shader_trial_.reset();
  return t;
}

// One request at a time: the scene when it changed (or the worker is new), the
// shader to try, else the pose.
void LabSession::send_next() {
  if (!worker_ || in_flight_ || worker_->ended()) return;
  WireWriter out(std::move(request_));
  const bool scene_due = scene_wanted_ || model_wanted_ || (!scene_sent_ && have_request_);
  if (!scene_due && scene_sent_ && shader_wanted_) {
    shader_wanted_->joints = scene_joints();  // the shader's uniform array fits the scene's skeleton
    out.pod(kShaderRequest);
    out.pod(static_cast<std::int32_t>(shader_wanted_->joints));
    out.string(shader_wanted_->path);
    out.string(shader_wanted_->text);
    shader_sent_ = std::move(shader_wanted_);
    shader_wanted_.reset();
  } else if (scene_due) {
    if (model_wanted_) {
      model_request_ = std::move(model_wanted_);
    } else if (scene_wanted_) {
      scene_request_ = *scene_wanted_;
      model_request_.reset();
    }
    scene_wanted_.reset();
    model_wanted_.reset();
    have_request_ = true;
    if (model_request_) {
      out.pod(kModelSceneRequest);
      write_model_request(out, *model_request_);
    } else {
      out.pod(kSceneRequest);
      out.pod(scene_request_);
    }
    scene_sent_ = true;
    scene_in_flight_ = true;
    pose_sent_ = -1;  // a new scene: the pose again
  } else if (scene_sent_ && scene_ && pose_wanted_ != -1 && pose_wanted_ != pose_sent_) {
    out.pod(kPoseRequest);
    out.pod(pose_wanted_ == kBindPose ? PoseRequest{0, true} : PoseRequest{pose_wanted_, false});
    pose_sent_ = pose_wanted_;
  } else {
    request_ = out.take();
    return;
  }
  request_ = out.take();
  in_flight_ = worker_->send(request_);
}

void LabSession::poll() {
  if (std::optional<LabBuildResult> build = watch_.take()) {
    if (build->ok) {
      build_error_.clear();
      built_ = std::move(build->built);
      ++builds_;
      restarts_ = 0;
      states_ = FunctionStates{};
      std::fill(faults_reported_.begin(), faults_reported_.end(), std::string());
      start_worker();  // the last answers stay on screen until the new code's come
      report_lab_built(dir(), build->seconds);
      want_shader();
      if (builds_ == 1) regrade();
    } else {
      build_error_ = build->first_error;
      report_lab_build_failed(build_error_);
    }
  }
  if (grade_ && grade_->finished()) {
    last_grade_ = grade_->report();
    last_grade_error_ = grade_->error();
    grade_.reset();
    if (last_grade_) {
      std::string others;
      for (const GradedQuestion& q : last_grade_->questions) {
        if (q.status == "pass") continue;
        others += (others.empty() ? "" : ", ") + q.id + " " + (q.mistake.empty() ? q.status : q.mistake);
      }
      report_lab_graded(last_grade_->passed, last_grade_->total, others);
    } else report_lab_grade_failed(last_grade_error_);
  }
  if (!worker_) return;
  while (worker_->poll(answer_)) {
    in_flight_ = false;
    take_answer(answer_);
    scene_in_flight_ = false;
  }
  if (worker_->ended() && !worker_error_.empty()) return;  // it said why: no restart
  if (worker_->ended()) {
    const std::string how = worker_->how_it_ended();
    report_lab_worker(how);
    if (++restarts_ > 3) {
      worker_error_ = "the lab worker " + how + " four times; waiting for the next build";
      worker_.reset();
      return;
    }
    start_worker();
  }
  send_next();
}

void LabSession::take_answer(const std::string& answer) {
  if (answer.empty()) return;
  WireReader in(std::string_view(answer).substr(1));
  if (answer[0] == kErrorAnswer) {
    worker_error_ = answer.substr(1);
    report_lab_worker(worker_error_);
    if (scene_in_flight_) {  // the scene refused: none shown, no pose asked until one is answered
      scene_.reset();
      drop_pose();
    }
    return;
  }
  if (answer[0] == kShaderRequest) {
    ShaderTrial trial = shader_sent_ ? std::move(*shader_sent_) : ShaderTrial{};
    shader_sent_.reset();
    trial.ok = in.pod<bool>();
    trial.message = in.string();
    if (in.ok()) shader_trial_ = std::move(trial);
    return;
  }
  read_states(in, states_read_);
  if (!in.ok()) return;
  // The faults first: the pose line after them is the pose with the reference standing in.
  states_ = states_read_;  // a copy into the fault texts' storage: no allocation once they fit
  for (int i = 0; i < kLabFunctionCount; ++i) {
    const FunctionState& f = states_[static_cast<std::size_t>(i)];
    std::string& said = faults_reported_[static_cast<std::size_t>(i)];
    if (f.provenance == Provenance::fault && f.fault != said) {
      report_lab_fault(lab_function_name(i), f.fault);
      said = f.fault;
    }
  }
  if (answer[0] == kSceneRequest) {
    LabScene scene;
    read_scene(in, scene);
    if (!in.ok() || scene.serial != serial_) return;  // torn, or for a scene no longer wanted
    const bool joints_changed = !scene_ || scene_->reference.parents.size() != scene.reference.parents.size();
    scene_ = std::move(scene);
    worker_error_.clear();
    // A shader tried (or being tried) for another skeleton's size: the last build's tried
    // again for this one.
    if (joints_changed && built_shader_ && !shader_wanted_) shader_wanted_ = built_shader_;
    pose_wanted_ = -1;  // asked again after this answer, at the new scene's key_ms
    ++scene_count_;
    drop_pose();
    const auto& p = scene_->reference.mesh.positions;
    float size = 0.0f;
    for (const glm::vec3& v : p) size = std::max(size, glm::length(v));
    rounding_ = 40.0f * std::numeric_limits<float>::epsilon() * std::max(size, 1.0f);
  } else if (answer[0] == kPoseRequest) {
    read_pose(in, pose_read_);
    if (!in.ok() || !scene_) return;
    if (!pose_) pose_.emplace();
    *pose_ = pose_read_;  // a copy into storage already its size from the second answer on
    ++pose_count_;
    const std::vector<glm::vec3>& s = pose_->student.positions;
    const std::vector<glm::vec3>& r = pose_->reference.positions;
    errors_.assign(std::min(s.size(), r.size()), 0.0f);
    max_error_ = 0.0f;
    vertices_off_ = 0;
    for (std::size_t v = 0; v < errors_.size(); ++v) {
      const float e = glm::length(s[v] - r[v]);
      errors_[v] = std::isfinite(e) ? e : std::numeric_limits<float>::max();
      max_error_ = std::max(max_error_, errors_[v]);
      if (errors_[v] > rounding_) ++vertices_off_;
    }
    report_lab_error(pose_->student.key, pose_->student.alpha, max_error_, vertices_off_,
                     static_cast<int>(errors_.size()));
  }
}

bool LabSession::compare(JointReport& r) const {
  if (!pose_ || r.joint < 0) return false;
  const auto j = static_cast<std::size_t>(r.joint);
  const LabPose::Side& yours = pose_->student;
  const LabPose::Side& reference = pose_->reference;
  if (j >= yours.global.size() || j >= reference.global.size() || j >= yours.binded.size() ||
      j >= reference.binded.size())
    return false;
  compare_joint(r, {lab_reference::to_core(yours.global[j]), lab_reference::to_core(reference.global[j])},
                {lab_reference::to_core(yours.binded[j]), lab_reference::to_core(reference.binded[j])});
  return true;
}

bool LabSession::compare(VertexReport& r) const {
  if (!pose_) return false;
  const std::size_t v = r.vertex;
  if (v >= pose_->student.positions.size() || v >= pose_->reference.positions.size()) return false;
  compare_vertex(r, {pose_->student.positions[v], pose_->reference.positions[v]});
  return true;
}

void LabSession::regrade() {
  if (!grading()) grade_ = std::make_unique<LabGrade>(dir());
}

float LabSession::error_scale() const {
  const float top = std::max(max_error_, 10.0f * rounding_);
  const float decade = std::pow(10.0f, std::floor(std::log10(top)));
  for (const float step : {1.0f, 2.0f, 5.0f, 10.0f})
    if (top <= step * decade) return step * decade;
  return 10.0f * decade;
}

SceneRequest lab_scene_request(const CylinderParams& p) {
  return {.radius = p.radius,
          .length = p.length,
          .samples_around = p.samples_around,
          .samples_along = p.samples_along,
          .rigid_weights = p.weights == CylinderWeights::rigid,
          .joint_colours = {gpu::joint_colour(0), gpu::joint_colour(1), gpu::joint_colour(2)}};
}

std::string lab_refusal_text(const std::string& model, const std::string& why) {
  return "the lab cannot run on " + model + ": " + why;
}

LabModelRequest lab_model_request(const Model& model, int clip) {
  LabModelRequest out;
  const int joints = model.joint_count();
  if (joints == 0) out.refusal = "it has no skeleton";
  else if (clip < 0 || clip >= static_cast<int>(model.clips.size())) out.refusal = "it has no animation";
  else if (model.has_scale)
    out.refusal = "its joints carry scale, which the lab's frames (a rotation and a translation) do not";
  if (!out.refusal.empty()) {
    out.refusal = lab_refusal_text(model.name, out.refusal);
    return out;
  }
  ModelSceneRequest& r = out.request.emplace();
  r.mesh = lab_reference::to_lab(model.mesh);
  r.mesh.weights = lab_reference::to_lab(model.weights);
  r.parents = model.skeleton.parents;
  std::vector<RigidFrame> local(static_cast<std::size_t>(joints));
  global_to_local(model.skeleton.parents, model.bind_global, local);
  r.bind_local = lab_reference::to_lab(local);
  // The keys as the sheet's animation holds them: a keyed clip's own, a tracked clip's
  // sampled at each frame of its rate, the last at its end (the player's frames then
  // fall between two of them, as the lab interpolates).
  const Clip& c = model.clips[static_cast<std::size_t>(clip)];
  const int keys = c.key_count();
  r.animation.resize(static_cast<std::size_t>(keys));
  for (int k = 0; k < keys; ++k) {
    if (c.tracked()) {
      sample(c, k, ClipEnd::clamp, local);
      r.animation[static_cast<std::size_t>(k)] = lab_reference::to_lab(local);
    } else {
      r.animation[static_cast<std::size_t>(k)] = lab_reference::to_lab(c.key(k));
    }
  }
  r.key_ms = std::max(1, static_cast<int>(std::lround(1000.0 / std::max(c.fps, 1e-3f))));
  r.joint_colours.resize(static_cast<std::size_t>(joints));
  for (int j = 0; j < joints; ++j) r.joint_colours[static_cast<std::size_t>(j)] = gpu::joint_colour(j);
  return out;
}

Model lab_scene_model(const LabScene& scene, const CylinderParams& params) {
  Model m = make_cylinder(params);
  const ::lab::mesh_skinned& mesh = scene.reference.mesh;
  m.mesh = lab_reference::to_core(mesh);
  m.mesh.normals = compute_vertex_normals(m.mesh.positions, m.mesh.indices);
  m.weights = lab_reference::to_core(mesh.weights);
  m.name = "lab cylinder";
  return m;
}

}  // namespace skinlab::viewer
