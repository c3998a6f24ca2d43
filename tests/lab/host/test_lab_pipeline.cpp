// The sheet's pipeline on a table of lab functions (lab/host/lab_pipeline.hpp): the
// reference's table answers as core does; a function that throws, is not started or
// answers the wrong shape is named, and the reference stands in for it; the bytes
// the viewer and its worker exchange read back as written.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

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

namespace {

const glm::quat kIdentity(1.0f, 0.0f, 0.0f, 0.0f);

// A loaded model's scene, small enough to skin by hand: joint 0 at the origin, joint 1
// at (10, 0, 0) (local to joint 0, no turn); key 0 the bind pose, key 1 joint 1 turned
// 90 degrees about +z, each key 100 ms. Vertex 0 at (5, 0, 0) on joint 0, vertex 1 at
// (20, 0, 0) on joint 1, vertex 2 at (10, 1, 0) half on each.
ModelSceneRequest two_bones() {
  ModelSceneRequest r;
  r.parents = {-1, 0};
  r.bind_local = {{glm::vec3(0.0f), kIdentity}, {glm::vec3(10.0f, 0.0f, 0.0f), kIdentity}};
  const glm::quat quarter = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0.0f, 0.0f, 1.0f));
  r.animation = {r.bind_local, {{glm::vec3(0.0f), kIdentity}, {glm::vec3(10.0f, 0.0f, 0.0f), quarter}}};
  r.mesh.positions = {{5.0f, 0.0f, 0.0f}, {20.0f, 0.0f, 0.0f}, {10.0f, 1.0f, 0.0f}};
  r.mesh.triangles = {{0u, 1u, 2u}};
  r.mesh.weights.resize(3);
  r.mesh.weights[0].influences[0] = {0, 1.0f};
  r.mesh.weights[1].influences[0] = {1, 1.0f};
  r.mesh.weights[2].influences[0] = {0, 0.5f};
  r.mesh.weights[2].influences[1] = {1, 0.5f};
  r.key_ms = 100;
  r.joint_colours = {{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  return r;
}

bool near(const glm::vec3& a, const glm::vec3& b) { return glm::length(a - b) < 1e-5f; }

// Four bone ends, where a skeleton of two roots has no bone.
std::vector<glm::vec3> four_points(const ::lab::skeleton_geometry&, const ::lab::skeleton_parent_id&) {
  return std::vector<glm::vec3>(4, glm::vec3(0.0f));
}
::lab::skeleton_geometry three_frames(const ::lab::skeleton_geometry&, const ::lab::skeleton_parent_id&) {
  return ::lab::skeleton_geometry(3);
}

}  // namespace

TEST_CASE("a loaded model's scene: the student's functions on its mesh, skeleton and keys, by hand") {
  FunctionStates states;
  LabPipeline pipeline(reference_functions(), states, nullptr);
  ModelSceneRequest request = two_bones();
  request.serial = 7;
  const LabScene scene = pipeline.scene(request);
  CHECK(scene.from_model);
  CHECK(scene.key_ms == 100);
  CHECK(scene.serial == 7);
  CHECK(scene.student.mesh.positions == request.mesh.positions);
  CHECK(scene.reference.parents == request.parents);
  // Q25: vertex 2's colour is half red, half blue.
  REQUIRE(scene.student.colours.size() == 3);
  CHECK(near(scene.student.colours[2], {0.5f, 0.0f, 0.5f}));

  // 100 ms: key 1, joint 1 turned 90 degrees about its own place (10, 0, 0):
  // S_1 x = R (x - (10, 0, 0)) + (10, 0, 0).
  const LabPose key1 = pipeline.pose(scene, {100, false});
  CHECK(key1.student.key == 1);
  CHECK(key1.student.alpha == 0.0f);
  REQUIRE(key1.student.positions.size() == 3);
  CHECK(near(key1.student.positions[0], {5.0f, 0.0f, 0.0f}));
  CHECK(near(key1.student.positions[1], {10.0f, 10.0f, 0.0f}));
  CHECK(near(key1.student.positions[2], {9.5f, 0.5f, 0.0f}));  // ((10, 1, 0) + (9, 0, 0)) / 2
  CHECK(key1.student.bones == std::vector<glm::vec3>{glm::vec3(0.0f), glm::vec3(10.0f, 0.0f, 0.0f)});
  // 150 ms: half way from key 1 back to key 0 (the clip loops): 45 degrees.
  const LabPose half = pipeline.pose(scene, {150, false});
  CHECK(half.student.key == 1);
  CHECK(half.student.alpha == 0.5f);
  const float r = 10.0f * std::sqrt(0.5f);
  CHECK(near(half.student.positions[1], {10.0f + r, r, 0.0f}));
  // The bind pose: every S_j the identity, the rest mesh; key -1.
  const LabPose bind = pipeline.pose(scene, {0, true});
  CHECK(bind.student.key == -1);
  for (std::size_t v = 0; v < 3; ++v) CHECK(near(bind.student.positions[v], request.mesh.positions[v]));

  // The cylinder's own functions are not called on a model.
  for (const LabFunctionId id :
       {LabFunctionId::build_cylinder, LabFunctionId::cylinder_bind_pose, LabFunctionId::cylinder_parent_id,
        LabFunctionId::cylinder_animation, LabFunctionId::rigid_weights, LabFunctionId::linear_weights})
    CHECK(states[static_cast<std::size_t>(id)].provenance == Provenance::unused);
  for (const LabFunctionId id : {LabFunctionId::local_to_global, LabFunctionId::pose_at, LabFunctionId::current_key,
                                 LabFunctionId::binded_skeleton, LabFunctionId::apply_skinning,
                                 LabFunctionId::extract_bones, LabFunctionId::weight_colour})
    CHECK(states[static_cast<std::size_t>(id)].provenance == Provenance::student);
}

TEST_CASE("a model's shape checks count its own joints and bones, not the cylinder's") {
  SECTION("local_to_global answering 3 frames for 2 joints") {
    LabFunctions student = reference_functions();
    student.local_to_global = &three_frames;
    FunctionStates states;
    LabPipeline pipeline(student, states, nullptr);
    const LabScene scene = pipeline.scene(two_bones());
    const LabPose pose = pipeline.pose(scene, {100, false});
    const FunctionState& f = states[static_cast<std::size_t>(LabFunctionId::local_to_global)];
    CHECK(f.provenance == Provenance::fault);
    CHECK(f.fault == "local_to_global returned 3 frames for 2; the reference stands in");
    CHECK(largest_distance(pose.student.positions, pose.reference.positions) == 0.0f);
  }
  SECTION("two roots: a bone for each joint with a parent") {
    ModelSceneRequest r = two_bones();
    r.parents = {-1, -1};  // joint 1 a root of its own: no bone
    r.bind_local[1].translation = {10.0f, 0.0f, 0.0f};
    FunctionStates reference_states;
    {
      LabPipeline pipeline(reference_functions(), reference_states, nullptr);
      CHECK(pipeline.pose(pipeline.scene(r), {100, false}).student.bones.empty());
    }
    CHECK(reference_states[static_cast<std::size_t>(LabFunctionId::extract_bones)].provenance == Provenance::student);
    LabFunctions student = reference_functions();
    student.extract_bones = &four_points;
    FunctionStates states;
    LabPipeline pipeline(student, states, nullptr);
    pipeline.pose(pipeline.scene(r), {100, false});
    const FunctionState& f = states[static_cast<std::size_t>(LabFunctionId::extract_bones)];
    CHECK(f.provenance == Provenance::fault);
    CHECK(f.fault == "extract_bones returned 4 points for 0 bone ends; the reference stands in");
  }
}

TEST_CASE("a model's scene that does not fit together is named, and one that does reads back as written") {
  CHECK(unfit(two_bones()).empty());
  ModelSceneRequest r = two_bones();
  r.parents = {-1, 1};
  CHECK(unfit(r) == "joint 1's parent 1 is not an earlier joint");
  r = two_bones();
  r.animation[1].pop_back();
  CHECK(unfit(r) == "an animation without keys, or a key of another size");
  r = two_bones();
  r.mesh.weights[2].influences[1].joint = 2;
  CHECK(unfit(r) == "weights that do not fit the mesh");
  r = two_bones();
  r.mesh.triangles[0].z = 3;
  CHECK(unfit(r) == "a mesh without vertices or triangles, or a triangle past its vertices");
  r = two_bones();
  r.joint_colours.pop_back();
  CHECK(unfit(r) == "1 joint colours for 2 joints");
  r = two_bones();
  r.bind_local.pop_back();
  CHECK(unfit(r) == "1 bind frames for 2 joints");

  r = two_bones();
  r.serial = 12;
  WireWriter out;
  write_model_request(out, r);
  const std::string bytes = out.take();
  WireReader in(bytes);
  ModelSceneRequest back;
  read_model_request(in, back);
  REQUIRE(in.ok());
  CHECK(back.mesh.positions == r.mesh.positions);
  CHECK(back.parents == r.parents);
  CHECK(back.animation.size() == 2);
  CHECK(back.animation[1][1].rotation == r.animation[1][1].rotation);
  CHECK(back.key_ms == 100);
  CHECK(back.joint_colours == r.joint_colours);
  CHECK(back.serial == 12);
  WireReader cut(std::string_view(bytes).substr(0, bytes.size() - 1));
  read_model_request(cut, back);
  CHECK_FALSE(cut.ok());
}
