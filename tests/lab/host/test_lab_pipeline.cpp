// The sheet's pipeline on a table of lab functions (lab/host/lab_pipeline.hpp): the
// reference's table answers as core does; a function that throws, is not started or
// answers the wrong shape is named, and the reference stands in for it; the bytes
// the viewer and its worker exchange read back as written.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "lab/host/lab_pipeline.hpp"
#include "lab/reference/lab_reference.hpp"

using namespace skinlab::lab_host;

namespace {

::lab::skeleton_geometry throwing_multiply(const ::lab::skeleton_geometry&, const ::lab::skeleton_geometry&) {
  throw std::runtime_error("a student's bug");
}
::lab::skeleton_geometry stub_inversed(const ::lab::skeleton_geometry&) { throw ::lab::not_started("inversed"); }
std::vector<glm::vec3> short_skinning(const ::lab::mesh_skinned&, const ::lab::skeleton_geometry&) { return {}; }

const SceneRequest kRigid{.rigid_weights = true};
constexpr PoseRequest kKey2{2000};  // key 2: joint 1 turned 60 degrees

float largest_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  REQUIRE(a.size() == b.size());
  float d = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, glm::length(a[i] - b[i]));
  return d;
}

}  // namespace

TEST_CASE("the lab pipeline on the reference's table is the reference's, every function its own") {
  FunctionStates states;
  LabPipeline pipeline(reference_functions(), states, nullptr);
  const LabScene scene = pipeline.scene(kRigid);
  const LabPose pose = pipeline.pose(scene, kKey2);
  CHECK(pose.student.key == 2);
  CHECK(pose.student.alpha == 0.0f);
  CHECK(largest_distance(pose.student.positions, pose.reference.positions) == 0.0f);
  // The top ring (z = L, weight 1 on joint 1) turned 60 degrees about the joint at z = 25:
  // its centre at (0, -25 sin 60, 25 + 25 cos 60).
  glm::vec3 centre(0.0f);
  int top = 0;
  for (std::size_t v = 0; v < scene.student.mesh.positions.size(); ++v)
    if (scene.student.mesh.positions[v].z == 50.0f) centre += pose.student.positions[v], ++top;
  REQUIRE(top > 0);
  centre /= static_cast<float>(top);
  CHECK(centre.y == Approx(-25.0 * std::sin(M_PI / 3.0)).margin(1e-4));
  CHECK(centre.z == Approx(25.0 + 25.0 * std::cos(M_PI / 3.0)).margin(1e-4));
  for (const LabFunctionId id : {LabFunctionId::build_cylinder, LabFunctionId::pose_at, LabFunctionId::apply_skinning,
                                 LabFunctionId::binded_skeleton})
    CHECK(states[static_cast<std::size_t>(id)].provenance == Provenance::student);
}

TEST_CASE(
    "a student's function that throws, is not started or answers the wrong shape: named, the reference stands in") {
  LabFunctions student = reference_functions();
  student.multiply = &throwing_multiply;
  student.inversed = &stub_inversed;
  student.apply_skinning = &short_skinning;
  FunctionStates states;
  LabPipeline pipeline(student, states, nullptr);
  const LabScene scene = pipeline.scene(kRigid);
  const LabPose pose = pipeline.pose(scene, kKey2);
  // binded_skeleton is the reference's here (core's multiply and inversed): the student's
  // two are reached through a student's binded_skeleton (the next test).
  CHECK(largest_distance(pose.student.positions, pose.reference.positions) == 0.0f);
  const FunctionState& skinning = states[static_cast<std::size_t>(LabFunctionId::apply_skinning)];
  CHECK(skinning.provenance == Provenance::fault);
  CHECK(skinning.fault == "apply_skinning returned 0 positions for " +
                              std::to_string(scene.student.mesh.positions.size()) +
                              " vertices; the reference stands in");
}

TEST_CASE(
    "a student's binded_skeleton calling a throwing multiply and a stub inversed: each named, the reference's used") {
  LabFunctions student = reference_functions();
  // The solution's binded_skeleton, through the lab's own calls (inner_calls.hpp).
  student.binded_skeleton = [](const ::lab::skeleton_geometry& t, const ::lab::skeleton_geometry& b) {
    return ::lab::multiply(t, ::lab::inversed(b));
  };
  student.multiply = &throwing_multiply;
  student.inversed = &stub_inversed;
  FunctionStates states;
  LabPipeline pipeline(student, states, nullptr);
  const LabPose pose = pipeline.pose(pipeline.scene(kRigid), kKey2);
  CHECK(largest_distance(pose.student.positions, pose.reference.positions) < 1e-4f);
  const FunctionState& multiply = states[static_cast<std::size_t>(LabFunctionId::multiply)];
  CHECK(multiply.provenance == Provenance::fault);
  CHECK(multiply.fault == "threw std::runtime_error (a student's bug) in multiply");
  CHECK(states[static_cast<std::size_t>(LabFunctionId::inversed)].provenance == Provenance::not_started);
  CHECK(states[static_cast<std::size_t>(LabFunctionId::binded_skeleton)].provenance == Provenance::student);
}

TEST_CASE("the lab's scene, pose and states read back as written") {
  FunctionStates states;
  LabPipeline pipeline(reference_functions(), states, nullptr);
  const LabScene scene = pipeline.scene(kRigid);
  const LabPose pose = pipeline.pose(scene, kKey2);
  states[3] = {Provenance::fault, "crashed (signal 11) in local_to_global"};
  WireWriter out;
  write_states(out, states);
  write_scene(out, scene);
  write_pose(out, pose);
  const std::string bytes = out.take();
  WireReader in(bytes);
  FunctionStates states_back;
  LabScene scene_back;
  LabPose pose_back;
  read_states(in, states_back);
  read_scene(in, scene_back);
  read_pose(in, pose_back);
  REQUIRE(in.ok());
  CHECK(states_back[3].fault == states[3].fault);
  CHECK(scene_back.student.mesh.positions == scene.student.mesh.positions);
  CHECK(scene_back.reference.animation.size() == scene.reference.animation.size());
  CHECK(pose_back.student.positions == pose.student.positions);
  CHECK(pose_back.reference.key == pose.reference.key);
  // Cut short: not ok, nothing allocated past the bytes.
  WireReader cut(std::string_view(bytes).substr(0, bytes.size() / 2));
  read_states(cut, states_back);
  read_scene(cut, scene_back);
  read_pose(cut, pose_back);
  CHECK_FALSE(cut.ok());
}
