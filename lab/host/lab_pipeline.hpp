#pragma once
// The lab sheet's whole pipeline run on a student's functions, for the viewer
// (skinlab --lab, docs/lab.md): the cylinder and its skeleton, animation and
// weights (the scene), then at a time the pose between keys, its bones, the
// skinning frames and the CPU-skinned positions (the pose); and, on the same
// input, the reference's (core/ through lab/reference), so the two can be
// compared vertex by vertex. Each function of the student's runs where it is
// done; where it is not started, or failed, the reference stands in for it and
// its state says so (FunctionState). The student's calls of one lab function
// from another (binded_skeleton calling multiply) go through the same guard.
//
// The viewer never runs this itself (it is threaded, and a student's code may
// crash or loop): its lab worker (lab/worker/main.cpp) does, each request in a
// child process (child_process.hpp), and sends back the bytes encode_* write.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lab/host/child_process.hpp"
#include "lab/host/lab_functions.hpp"
#include "lab/host/lab_wire.hpp"

namespace skinlab::lab_host {

// Each lab function's index, in SKINLAB_LAB_FUNCTIONS's order.
enum class LabFunctionId : int {
#define SKINLAB_LAB_ID(name, question) name,
  SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_ID)
#undef SKINLAB_LAB_ID
};
#define SKINLAB_LAB_COUNT(name, question) +1
inline constexpr int kLabFunctionCount = 0 SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_COUNT);
#undef SKINLAB_LAB_COUNT
const char* lab_function_name(int id);
const char* lab_function_question(int id);
// The index of the function called `name`, or -1.
int lab_function_id(std::string_view name);

// Whose code answered a function in the pipeline.
enum class Provenance : std::uint8_t {
  unused,       // not called (yet)
  student,      // the student's, which returned
  not_started,  // the student's threw lab::not_started: the reference stood in
  fault,        // the student's threw, crashed or timed out: the reference stands in
};
struct FunctionState {
  Provenance provenance = Provenance::unused;
  std::string fault;  // Provenance::fault: "threw ... in multiply", "crashed (signal 11) in apply_skinning"
};
using FunctionStates = std::array<FunctionState, kLabFunctionCount>;

// The sheet's cylinder has three joints (cylinder_parent_id: -1, 0, 1).
inline constexpr int kLabCylinderJoints = 3;

// The cylinder the viewer shows (its panel's sliders) and its weights.
struct SceneRequest {
  float radius = 4.0f, length = 50.0f;
  std::int32_t samples_around = 40, samples_along = 40;
  bool rigid_weights = false;  // Q16's weights, else Q20's linear ones
  // Each joint's colour for weight_colour (Q25): the viewer's palette (gpu/palette.hpp).
  std::array<glm::vec3, kLabCylinderJoints> joint_colours{};
  std::int32_t serial = 0;  // given back in the scene (LabScene::serial)
};

// The time shown is the key counter's input (Q15): each of the cylinder's keys 1000 ms.
inline constexpr int kLabKeyMilliseconds = 1000;

// A loaded model's scene (the course's cat, Q24-25): its rest mesh with its
// weights, its bind pose as frames local to the parents, a keyed clip's keys each
// key_ms long, and each joint's colour. Both sides take it as it is: what differs
// is whose functions run on it (local_to_global, pose_at, binded_skeleton,
// apply_skinning, extract_bones, weight_colour); the cylinder's own (Q3, Q8, Q13,
// Q16, Q20) are not called.
struct ModelSceneRequest {
  ::lab::mesh_skinned mesh;
  ::lab::skeleton_geometry bind_local;
  ::lab::skeleton_parent_id parents;
  ::lab::skeleton_animation animation;
  std::int32_t key_ms = kLabKeyMilliseconds;
  std::vector<glm::vec3> joint_colours;
  std::int32_t serial = 0;
};
// Why `request`'s parts do not fit together (a parent that is not an earlier joint,
// a key or bind pose of another size, a weight's joint or a triangle's vertex out of
// range, a colour missing), or "" when they do: the worker refuses one that does not.
std::string unfit(const ModelSceneRequest& request);

// Both pipelines' inputs. The reference runs on the student's mesh where Q3 is
// done (its own weights on it), on its own cylinder where it is not.
struct LabScene {
  struct Side {
    ::lab::mesh_skinned mesh;        // with its weights
    std::vector<glm::vec3> colours;  // weight_colour of each vertex's weights (Q25)
    ::lab::skeleton_geometry bind_local;
    ::lab::skeleton_parent_id parents;
    ::lab::skeleton_animation animation;
  };
  Side student, reference;
  float length = 50.0f;     // the cylinder's
  bool from_model = false;  // a ModelSceneRequest's, else the cylinder's
  std::int32_t key_ms = kLabKeyMilliseconds;
  std::int32_t serial = 0;  // the request's
};

// The time shown, in milliseconds from key 0; or the bind pose (the sheet's
// skeleton at rest, Q24's first steps): the bind frames' own local_to_global, the
// key -1.
struct PoseRequest {
  std::int32_t elapsed_ms = 0;
  bool bind = false;
};

struct LabPose {
  struct Side {
    std::int32_t key = 0;  // -1: the bind pose
    float alpha = 0.0f;
    ::lab::skeleton_geometry global;   // pose_at: T_j
    ::lab::skeleton_geometry binded;   // binded_skeleton: S_j = T_j B_j^-1 (the shader's matrices)
    std::vector<glm::vec3> bones;      // extract_bones
    std::vector<glm::vec3> positions;  // apply_skinning(binded_skeleton(T, B))
  };
  std::int32_t elapsed_ms = 0;
  Side student, reference;
};

// Runs the pipeline with `student`'s functions, each guarded as above, keeping
// their states across calls (a function found not started, or faulty, is not
// called again). Points inner_calls() at the guarded table while alive: make one
// in a process that runs nothing else (the worker's child).
class LabPipeline {
 public:
  LabPipeline(const LabFunctions& student, FunctionStates& states, ChildChannel* channel);
  ~LabPipeline();
  LabPipeline(const LabPipeline&) = delete;
  LabPipeline& operator=(const LabPipeline&) = delete;

  LabScene scene(const SceneRequest& request);
  LabScene scene(const ModelSceneRequest& request);
  LabPose pose(const LabScene& scene, const PoseRequest& request);
};

// The reference's half alone (no student code: safe anywhere).
LabScene::Side reference_scene(const SceneRequest& request, const ::lab::mesh_skinned* on_mesh);
LabScene::Side reference_scene(const ModelSceneRequest& request);
LabPose::Side reference_pose(const LabScene::Side& scene, const PoseRequest& request, int key_ms = kLabKeyMilliseconds);

// Bytes for the pipe, and back (lab_wire.hpp); a reader given bytes that are not
// one ends !ok().
void write_states(WireWriter& out, const FunctionStates& states);
void read_states(WireReader& in, FunctionStates& states);
void write_scene(WireWriter& out, const LabScene& scene);
void read_scene(WireReader& in, LabScene& scene);
void write_model_request(WireWriter& out, const ModelSceneRequest& request);
void read_model_request(WireReader& in, ModelSceneRequest& request);
void write_pose(WireWriter& out, const LabPose& pose);
void read_pose(WireReader& in, LabPose& pose);

}  // namespace skinlab::lab_host
