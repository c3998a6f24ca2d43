#pragma once
// The viewer's lab mode (skinlab --lab DIR, docs/lab.md): DIR built and rebuilt
// when a file changes (lab_build_watch.hpp), its library run by a lab worker
// (lab_worker_client.hpp) that answers the scene (the student's cylinder,
// skeleton, animation, weights) and, at each time shown, both pipelines' pose
// (lab_pipeline.hpp); and what the panel and the views show of it: each
// function's state, the build's output, the per-vertex distance between the
// student's positions and the reference's. Window-free; once a frame, poll().
// The last answers stay until newer ones come: a slow or faulty worker never
// holds the frame loop up, the views keep drawing the last pose.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/lab_build_watch.hpp"
#include "app/viewer/lab_grade.hpp"
#include "app/viewer/lab_worker_client.hpp"
#include "core/analysis/inspection.hpp"
#include "core/model/cylinder.hpp"
#include "core/model/model.hpp"
#include "lab/host/lab_pipeline.hpp"

namespace skinlab::viewer {

class LabSession {
 public:
  // Starts building `dir` (a lab folder) in the background.
  LabSession(std::string dir, lab_host::LabBuildSettings settings);
  ~LabSession();

  const std::string& dir() const { return watch_.dir(); }
  // Once a frame: a finished build (its worker started, the scene asked again),
  // answers arrived, requests sent. Prints the script output's lab lines.
  void poll();

  // What to show: the cylinder (its sliders) or a loaded model (lab_model_request),
  // and the time (the player's frame times the scene's key_ms). Sent when the
  // worker is free, the latest one only; a scene answered for an earlier request
  // than the latest is dropped (their serials, which these set).
  void want_scene(lab_host::SceneRequest request);
  void want_scene(lab_host::ModelSceneRequest request);
  void want_pose(int elapsed_ms, bool bind_pose);
  // No scene (the model shown is one the lab cannot run on): the last answers go,
  // and any still to come for an earlier request are dropped.
  void forget_scene();
  // The latest scene request's serial: scene()->serial once it is answered.
  int scene_serial() const { return serial_; }

  // ---- The answers ----
  // The last scene answered, and how many have been (a new one: a new model).
  const lab_host::LabScene* scene() const { return scene_ ? &*scene_ : nullptr; }
  int scene_count() const { return scene_count_; }
  // The last pose answered for the current scene, and how many have been.
  const lab_host::LabPose* pose() const { return pose_ ? &*pose_ : nullptr; }
  int pose_count() const { return pose_count_; }
  // Its per-vertex distances between the student's and the reference's positions
  // (empty without a pose), their maximum, and how many exceed rounding().
  const std::vector<float>& errors() const { return errors_; }
  float max_error() const { return max_error_; }
  int vertices_off() const { return vertices_off_; }
  // What counts as equal: 40 float epsilons (40 operations' rounding, each of the
  // pipeline's steps being a few) times the scene's size: its rest mesh's largest
  // distance from the origin.
  float rounding() const { return rounding_; }
  // The colour scale's top (red): the maximum rounded up to 1, 2 or 5 times a power of ten.
  float error_scale() const;
  const lab_host::FunctionStates& states() const { return states_; }
  // The inspector's numbers of both pipelines for the report's joint or vertex
  // (compare_joint, compare_vertex: the student's first), from the last pose; false,
  // and the report left as it was, without one that has it.
  bool compare(JointReport& r) const;
  bool compare(VertexReport& r) const;

  // ---- The build ----
  bool building() const { return watch_.building(); }
  std::vector<std::string> build_output() const { return watch_.output(); }
  // The last build's first error ("" when it built); and the library in use.
  const std::string& build_error() const { return build_error_; }
  const std::optional<lab_host::BuiltLab>& built() const { return built_; }
  int builds() const { return builds_; }  // successful ones
  // Why the worker gives no answer (it could not load the library, say), or "".
  const std::string& worker_error() const { return worker_error_; }

  // ---- The vertex shader (Q28) ----
  // skinning.vert of each build, tried by the worker on a headless context of its
  // own (a shader that hangs the driver is refused there): the trial's outcome, once.
  struct ShaderTrial {
    bool ok = false;
    std::string message;  // !ok: "PATH:LINE:COL: error: ...", or "PATH: refused: timed out ..."
    std::string path, text;
    int joints = lab_host::kLabCylinderJoints;  // MAX_JOINTS it was tried with: the scene's joint count
  };
  std::optional<ShaderTrial> take_shader_trial();
  // Whether the last build's skinning.vert is the stub (or missing): the CPU's
  // apply_skinning then stands in on the GPU path.
  bool shader_not_started() const { return shader_not_started_; }
  // Whether the last build's shader is still to be tried or taken (take_shader_trial).
  bool shader_pending() const { return shader_wanted_ || shader_sent_ || shader_trial_; }

  // ---- The grade (the panel's questions) ----
  // Grades DIR again (skinlab-cli grade, lab_grade.hpp) unless a grade is under
  // way; the first build's success starts one too.
  void regrade();
  bool grading() const { return grade_ && !grade_->finished(); }
  // The last finished grade's report (or why it failed: last_grade_error()).
  const std::optional<LabGradeReport>& last_grade() const { return last_grade_; }
  const std::string& last_grade_error() const { return last_grade_error_; }
  // The question the panel shows ("Q19"), "" for none.
  std::string selected_question;

 private:
  void start_worker();
  void take_answer(const std::string& answer);
  void send_next();
  void want_shader();  // the built skinning.vert, to be tried
  void drop_pose();    // the last pose and its errors gone (a new scene, or none)
  LabBuildWatch watch_;
  std::optional<lab_host::BuiltLab> built_;
  std::unique_ptr<LabWorkerClient> worker_;
  bool in_flight_ = false;
  int restarts_ = 0;
  // The scene wanted and not sent yet (one of the two), and the last one sent (sent
  // again to a new worker): the model's when model_request_ holds one.
  std::optional<lab_host::SceneRequest> scene_wanted_;
  std::optional<lab_host::ModelSceneRequest> model_wanted_, model_request_;
  lab_host::SceneRequest scene_request_;
  bool have_request_ = false;  // scene_request_ or model_request_ holds one (forget_scene: neither)
  bool scene_sent_ = false;
  bool scene_in_flight_ = false;  // the request awaiting its answer is a scene's
  int serial_ = 0;
  int scene_joints() const;  // of the last scene sent
  // The pose wanted and the one sent: elapsed milliseconds, kBindPose, or -1 for none.
  static constexpr int kBindPose = -2;
  int pose_wanted_ = -1, pose_sent_ = -1;
  std::optional<lab_host::LabScene> scene_;
  std::optional<lab_host::LabPose> pose_;
  // Kept across answers, so that their storage is reused: the answer's bytes, the
  // pose read from them (copied into pose_), the request's bytes.
  std::string answer_, request_;
  lab_host::LabPose pose_read_;
  lab_host::FunctionStates states_read_;
  int scene_count_ = 0, pose_count_ = 0, builds_ = 0;
  std::vector<float> errors_;
  float max_error_ = 0.0f, rounding_ = 0.0f;
  int vertices_off_ = 0;
  lab_host::FunctionStates states_;
  std::vector<std::string> faults_reported_;  // per function, the fault last printed
  std::string build_error_, worker_error_;
  std::optional<ShaderTrial> shader_wanted_, shader_sent_, shader_trial_;
  std::optional<ShaderTrial> built_shader_;  // the last build's, tried again for another skeleton's size
  bool shader_not_started_ = true;
  std::unique_ptr<LabGrade> grade_;
  std::optional<LabGradeReport> last_grade_;
  std::string last_grade_error_;
};

// What the lab is asked for the cylinder of `params`: its size and samples, rigid
// weights (Q16) when they are rigid, else linear (Q20; the lab has no smooth band),
// and the weights view's joint colours (Q25's weight_colour blends them).
lab_host::SceneRequest lab_scene_request(const CylinderParams& params);

// What the lab is asked for a loaded model and its clip `clip` (Q24-25: the
// course's cat): its rest mesh and weights, its bind pose local to the parents, the
// clip's keys (a tracked clip sampled at its frame rate) each round(1000 / fps) ms,
// and the joint colours; or why it cannot be (a model without a skeleton or clip,
// or with scaled joints, which the lab's rigid frames cannot carry).
struct LabModelRequest {
  std::optional<lab_host::ModelSceneRequest> request;
  std::string refusal;
};
LabModelRequest lab_model_request(const Model& model, int clip);
// The panel's and stderr's line for a model the lab cannot run on, and `why`.
std::string lab_refusal_text(const std::string& model, const std::string& why);

// The viewer's model for a lab scene: the project's cylinder for `params` (its
// skeleton, clips and names) with the student's mesh and the reference's
// weights on it, so the player, the camera and the panel work as for any model.
Model lab_scene_model(const lab_host::LabScene& scene, const CylinderParams& params);

}  // namespace skinlab::viewer
