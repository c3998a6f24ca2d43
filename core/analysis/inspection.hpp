#pragma once
// The numbers behind the deformation of one joint or one vertex: the one report
// that `skinlab-cli inspect` writes as JSON and the viewer's inspector shows with
// ImGui, and their text for the inspector window and the clipboard. Core types
// only (no GL, no ImGui), so the report is unit-tested without a window.
//
// For joint j: L_j (local, in the parent's frame), G_j = G_parent L_j (global),
// B_j (bind, global), B_j^-1, and the skinning frame S_j = G_j B_j^-1 with its
// dual quaternion. For a model whose joints carry scale the matrices carry it too
// (L_j with its local scale, G_j = Pose::global_matrix, B_j = (B_j^-1)^-1), so
// G_j = G_parent L_j and S_j = G_j B_j^-1 hold of the matrices. For vertex v: p0,
// its (joint, weight) pairs, each S_j p0, and where each skinning method puts it
// (the linear blend sum_j w_j S_j p0 first).
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/math/dual_quaternion.hpp"
#include "core/model/model.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/skinning_method.hpp"

namespace skinlab {

// One frame as the lab sheet writes it: a quaternion, its axis and angle, a
// translation, and the 4x4 matrix (for a scaled model the matrix carries the
// scale the rigid part leaves out).
struct FrameNumbers {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 axis{1.0f, 0.0f, 0.0f};  // of the shorter rotation; +x for none
  float angle_degrees = 0.0f;        // in [0, 180]
  glm::vec3 translation{0.0f};
  glm::mat4 matrix{1.0f};
};

FrameNumbers frame_numbers(const RigidFrame& f, const glm::mat4& matrix);
inline FrameNumbers frame_numbers(const RigidFrame& f) { return frame_numbers(f, to_mat4(f)); }

struct JointReport {
  int joint = -1;
  std::string name;
  int parent = -1;
  std::string parent_name;  // empty for a root
  FrameNumbers local, global, bind, inverse_bind, skinning;
  DualQuaternion skinning_dual_quaternion;  // with_scale for a joint with a uniform scale
  float skinning_scale = 1.0f;
  // Two pipelines' G_j and S_j for this joint side by side, where compare_joint
  // gave them (skinlab --lab: [0] the student's, [1] the reference's); cleared by
  // inspect_joint.
  bool compared = false;
  std::array<FrameNumbers, 2> compared_global, compared_skinning;
};

// `pose` evaluated for `model`; 0 <= joint < joint_count.
JointReport inspect_joint(const Model& model, const Pose& pose, int joint);
// The same into `out`, reusing its storage: no allocation once it has held this
// joint (the inspector's every frame).
void inspect_joint(const Model& model, const Pose& pose, int joint, JointReport& out);

struct InfluenceNumbers {
  int joint = 0;
  std::string name;
  float weight = 0.0f;
  glm::vec3 transformed{0.0f};  // S_j p0
};

// One method's position of the vertex: the CPU's, and what the GPU drew.
struct MethodPosition {
  bool valid = false;  // the CPU's is there: the method had what it needs (palette, centre)
  glm::vec3 cpu{0.0f};
  bool has_gpu = false;  // read back from the GPU (transform feedback; the viewer's inspector)
  glm::vec3 gpu{0.0f};
};

struct VertexReport {
  std::size_t vertex = 0;
  glm::vec3 rest{0.0f};                      // p0
  std::vector<InfluenceNumbers> influences;  // the non-zero weights, in slot order
  bool palette_valid = false;                // the pose's dual quaternion palette is (Pose::dual_quaternions_valid)
  bool has_centre = false;                   // the vertex's centre of rotation p* was given
  glm::vec3 centre{0.0f};
  // Each method's position of p0 (skinning_method.hpp's skin_point): linear
  // blend's, sum_j w_j S_j p0 (skin_vertex), always; a method that needs the
  // palette or the centre where the report has it.
  PerMethod<MethodPosition> methods;
  // Two pipelines' positions of this vertex side by side, where compare_vertex
  // gave them (skinlab --lab: [0] the student's, [1] the reference's), and their
  // distance; cleared by inspect_vertex.
  bool compared = false;
  std::array<glm::vec3, 2> compared_positions{};
  float compared_distance = 0.0f;
};

// Where `method` puts the vertex in the report (the CPU's); linear blend where
// the report lacks that method's position (a pose that cannot blend rotations).
glm::vec3 reported_position(const VertexReport& r, SkinningMethod method);

// The CPU side of a vertex's report (gpu fields left empty); v < vertex_count.
VertexReport inspect_vertex(const Model& model, const Pose& pose, std::size_t v);
// The same into `out` (the methods that need it from the pose's palette): no
// allocation once it has held this vertex. With `centres` (the model's, one per
// vertex) the positions of the methods that need them too.
void inspect_vertex(const Model& model, const Pose& pose, std::size_t v, VertexReport& out,
                    std::span<const glm::vec3> centres = {});

// The labels of a comparison's two sides, as the inspector and the text blocks show them.
inline constexpr std::array<const char*, 2> kComparedSides = {"yours", "reference"};
// Adds two pipelines' numbers to a report: each one's global frame and skinning
// frame S_j for the joint, each one's skinned position for the vertex.
void compare_joint(JointReport& r, const std::array<RigidFrame, 2>& global, const std::array<RigidFrame, 2>& skinning);
void compare_vertex(VertexReport& r, const std::array<glm::vec3, 2>& positions);

// Text blocks, one value per line, as the inspector shows them and copies them.
std::string format_frame(const char* title, const FrameNumbers& f);
std::string format_joint(const JointReport& r);
std::string format_vertex(const VertexReport& r);

}  // namespace skinlab
