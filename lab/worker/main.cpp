// skinlab-lab-worker: runs a student's lab functions for the viewer (skinlab
// --lab), which is threaded and must not run them itself: they may crash or never
// return, and a threaded program cannot fork safely (child_process.hpp).
//
//   skinlab-lab-worker BUILD_DIR LIBRARY [SHADER]     (a BuiltLab's fields)
//
// Requests come on standard input and answers go to standard output, each a frame
// (lab_worker_protocol.hpp). Each request runs in a child process of this one,
// with a time limit (SKINLAB_LAB_FRAME_SECONDS of CPU time, 2 by default): a
// function that crashes or times out is marked faulty with its name, and the
// request runs again with the reference in its place, so every request gets an
// answer. What the student's code prints goes to standard error.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include <unistd.h>

#include "lab/host/child_process.hpp"
#include "lab/host/lab_library.hpp"
#include "lab/host/lab_pipeline.hpp"
#include "lab/host/lab_shader.hpp"
#include "lab/host/lab_worker_protocol.hpp"

using namespace skinlab;
using namespace skinlab::lab_host;

namespace {

// An answer: its kind, then `rest`.
std::string tagged(char kind, std::string_view rest) {
  std::string out;
  out.reserve(1 + rest.size());
  out.push_back(kind);
  out.append(rest);
  return out;
}

// One request answered: [states][scene or pose] from a child, faults retried.
std::string answer(const LabFunctions& student, FunctionStates& states, LabScene& scene, char kind, WireReader& request,
                   const ChildLimits& limits) {
  SceneRequest scene_request;
  ModelSceneRequest model_request;
  PoseRequest pose_request;
  if (kind == kSceneRequest) scene_request = request.pod<SceneRequest>();
  if (kind == kModelSceneRequest) read_model_request(request, model_request);
  if (kind == kPoseRequest) pose_request = request.pod<PoseRequest>();
  if (!request.ok() || (kind != kSceneRequest && kind != kModelSceneRequest && kind != kPoseRequest))
    return tagged(kErrorAnswer, "a request the worker does not know");
  if (kind == kModelSceneRequest)
    if (const std::string why = unfit(model_request); !why.empty()) {
      scene = LabScene{};  // no pose on the scene before it
      return tagged(kErrorAnswer, "the model for the lab: " + why);
    }
  const bool scene_wanted = kind != kPoseRequest;
  for (int attempt = 0; attempt <= kLabFunctionCount; ++attempt) {
    const ChildOutcome outcome = run_in_child(
        [&](ChildChannel& channel) {
          LabPipeline pipeline(student, states, &channel);
          WireWriter out;
          if (scene_wanted) {
            const LabScene s = kind == kSceneRequest ? pipeline.scene(scene_request) : pipeline.scene(model_request);
            write_states(out, states);
            write_scene(out, s);
          } else {
            const LabPose p = pipeline.pose(scene, pose_request);
            write_states(out, states);
            write_pose(out, p);
          }
          channel.reply(out.take());
        },
        limits);
    if (outcome.end == ChildEnd::replied) {
      WireReader in(outcome.payload);
      read_states(in, states);
      if (scene_wanted) read_scene(in, scene);
      return tagged(scene_wanted ? kSceneRequest : kind, outcome.payload);
    }
    const int id = lab_function_id(outcome.function);
    if (id < 0 || states[static_cast<std::size_t>(id)].provenance == Provenance::fault)
      return tagged(kErrorAnswer, outcome.describe());  // outside the student's functions
    states[static_cast<std::size_t>(id)] = {Provenance::fault, outcome.describe()};
  }
  return tagged(kErrorAnswer, "every function failed");
}

// skinning.vert tried on a headless context in a child: a shader that hangs or
// crashes the driver is refused, not given to the viewer.
std::string try_shader(WireReader& request, const ChildLimits& limits) {
  const auto max_joints = request.pod<std::int32_t>();
  const std::string path = request.string();
  const std::string text = request.string();
  WireWriter out;
  if (!request.ok()) {
    out.pod(false);
    out.string("a shader request the worker cannot read");
    return tagged(kShaderRequest, out.take());
  }
  const ChildOutcome outcome = run_in_child(
      [&](ChildChannel& channel) {
        channel.entering("skinning.vert");
        try {
          try_lab_shader(text, path, max_joints);
          channel.reply("");
        } catch (const LabShaderError& e) {
          channel.reply(e.what());
        }
        channel.left();
      },
      limits);
  out.pod(outcome.end == ChildEnd::replied && outcome.payload.empty());
  if (outcome.end == ChildEnd::replied) out.string(outcome.payload);
  else out.string(path + ": refused: " + outcome.describe());
  return tagged(kShaderRequest, out.take());
}

ChildLimits frame_limits() {
  ChildLimits limits;
  limits.cpu_seconds = 2.0;
  if (const char* v = std::getenv("SKINLAB_LAB_FRAME_SECONDS"); v && *v) {
    const double s = std::strtod(v, nullptr);
    if (s > 0.0 && s <= 600.0) limits.cpu_seconds = s;
  }
  // The wall clock only for a child that waits without computing: a loaded machine
  // gives a loop far less than a core.
  limits.wall_seconds = std::max(10.0, 10.0 * limits.cpu_seconds);
  return limits;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: skinlab-lab-worker BUILD_DIR LIBRARY [SHADER]\n");
    return 2;
  }
  // The answers' channel: standard output as it came; the student's prints go to stderr.
  const int answers = dup(1);
  dup2(2, 1);
  BuiltLab built;
  built.build_dir = argv[1];
  built.library = argv[2];
  built.shader = argc > 3 ? argv[3] : "";
  std::optional<LabLibrary> library;
  try {
    library.emplace(built);
  } catch (const std::exception& e) {
    write_frame(answers, tagged(kErrorAnswer, e.what()));
    return 2;
  }
  const ChildLimits limits = frame_limits();
  FunctionStates states;
  LabScene scene;
  std::string request;
  while (read_frame(0, request)) {
    if (request.empty()) continue;
    WireReader in(std::string_view(request).substr(1));
    const std::string reply = request[0] == kShaderRequest
                                  ? try_shader(in, limits)
                                  : answer(library->functions(), states, scene, request[0], in, limits);
    if (!write_frame(answers, reply)) return 1;
  }
  return 0;
}
