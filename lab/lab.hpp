#pragma once
// The lab's API: one function per question of the lab sheet that asks for code,
// in the sheet's terms and plain glm types. The student writes them in the files
// of lab/student (one per part of the sheet); `skinlab-cli grade` checks them
// against the project's reference (core/). docs/lab.md gives each function's
// contract next to its question and the sheet's formula. Keep this file stable:
// the grader, its tests and the viewer call these functions by these names.
//
// Conventions (the project's cylinder, core/model/cylinder.hpp): the cylinder's
// axis is +z, from z = 0 to z = length; its joints are at z = 0, length / 2 and
// length; the animation turns joint 1 about its local +x axis. Angles are given
// in degrees where the sheet gives them (30°), and glm takes radians.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace lab {

// The grader and the lab's library pass these types to each other: both compiled
// with glm's default layout (no GLM_FORCE_ macro).
static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::quat) == 16, "glm's default layout");

// What a function the student has not written yet throws (the stubs of
// lab/student): the grader reports its question "not started".
struct not_started : std::logic_error {
  explicit not_started(const std::string& function) : std::logic_error(function + " is not started") {}
};

// A joint's frame: x -> rotation x rotation* + translation, the sheet's (q, t).
// glm::quat's constructor takes w first: glm::quat(1, 0, 0, 0) is the identity
// (the sheet's quaternion(0, 0, 0, 1) lists x, y, z, w).
struct joint_frame {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

// One frame per joint, in joint order: local (relative to the joint's parent)
// or global, as each function says.
using skeleton_geometry = std::vector<joint_frame>;
// parent_id[j]: the parent of joint j, -1 for the root. A parent always comes
// before its children.
using skeleton_parent_id = std::vector<int>;
// Key poses (local frames), one skeleton_geometry per key.
using skeleton_animation = std::vector<skeleton_geometry>;

// One influence: a joint and its weight.
struct joint_weight {
  int joint = 0;
  float weight = 0.0f;
};
// A vertex's six influences; the unused ones are (joint 0, weight 0).
struct vertex_weight_parameter {
  std::array<joint_weight, 6> influences{};
};

struct mesh_skinned {
  std::vector<glm::vec3> positions;
  // Three vertex indices per triangle, counter-clockwise seen from outside.
  std::vector<glm::uvec3> triangles;
  // One per vertex once weights are given (questions 16 and 20); may stay empty before.
  std::vector<vertex_weight_parameter> weights;
};

// cylinder.cpp ------------------------------------------------------------------

// Q3. A tube of `radius` along +z from z = 0 to z = length: samples_along rings
// (z = length * i / (samples_along - 1)), each of samples_around vertices evenly
// spaced around the axis (a seam vertex may be repeated), joined by triangles
// wound counter-clockwise seen from outside. No caps; weights left empty.
mesh_skinned build_cylinder(float radius, float length, int samples_around, int samples_along);

// Q7-8. The cylinder's bind pose, local frames: joint 0 at the origin, joint 1
// at (0, 0, length / 2) from joint 0, joint 2 at (0, 0, length / 2) from joint 1;
// no rotation anywhere.
skeleton_geometry cylinder_bind_pose(float length);
// Q8. The cylinder's parents: joint 0 the root, 1 child of 0, 2 child of 1.
skeleton_parent_id cylinder_parent_id();

// Q13. The cylinder's animation: 4 keys, key k is the bind pose with joint 1
// turned 30 k degrees (0, 30, 60, 90) about its local +x axis (right-handed:
// +z turns towards -y).
skeleton_animation cylinder_animation(float length);

// Q16. Rigid weights: a vertex with z < length / 2 follows joint 0 with weight
// 1, the others joint 1 with weight 1. One entry per vertex of `mesh`.
std::vector<vertex_weight_parameter> rigid_weights(const mesh_skinned& mesh, float length);

// Q20. Linear weights along the axis: joint 1's weight is z / length (clamped to
// [0, 1]), joint 0's is 1 minus that.
std::vector<vertex_weight_parameter> linear_weights(const mesh_skinned& mesh, float length);

// skeleton.cpp ------------------------------------------------------------------

// Q10. Global frames from local ones: G_j = G_parent(j) L_j (G_j = L_j at a
// root), that is q_j = q_p q_l and t_j = t_p + q_p t_l (Q9).
skeleton_geometry local_to_global(const skeleton_geometry& local, const skeleton_parent_id& parent_id);

// Q11. The bones, two points each: for every joint j that has a parent p, in
// joint order, the global positions of p then of j.
std::vector<glm::vec3> extract_bones(const skeleton_geometry& global, const skeleton_parent_id& parent_id);

// Q17. Each joint's inverse frame: q^-1 and -(q^-1 t).
skeleton_geometry inversed(const skeleton_geometry& skeleton);

// Q18. The joint-by-joint product a_j b_j (b_j first, then a_j): q = q_a q_b,
// t = t_a + q_a t_b. Both have the same number of joints.
skeleton_geometry multiply(const skeleton_geometry& a, const skeleton_geometry& b);

// interpolation.cpp -------------------------------------------------------------

// Q15. The key shown `elapsed_ms` milliseconds after the animation started,
// each key shown for key_duration_ms and the animation looping: 0, 1, ...,
// key_count - 1, 0, 1, ...  (elapsed_ms >= 0, key_duration_ms > 0).
int current_key(int elapsed_ms, int key_duration_ms, int key_count);

// Q21. The point a fraction alpha of the way from p1 to p2 (alpha = 0: p1).
glm::vec3 lerp(const glm::vec3& p1, const glm::vec3& p2, float alpha);
// Q21. The rotation a fraction alpha of the way from q1 to q2 along the shorter
// arc (slerp; q2 and -q2 are the same rotation). Unit quaternions in and out.
glm::quat slerp(const glm::quat& q1, const glm::quat& q2, float alpha);

// Q22. Joint by joint: translations by lerp, rotations by slerp. a and b have
// the same number of joints (local frames, as the animation's keys are).
skeleton_geometry interpolated(const skeleton_geometry& a, const skeleton_geometry& b, float alpha);

// Q23. The global frames of `animation` a fraction alpha of the way from key
// `key` to the next one, looping (after the last key comes key 0):
// local_to_global(interpolated(key k, key k + 1, alpha)). 0 <= key < number of keys.
skeleton_geometry pose_at(const skeleton_animation& animation, const skeleton_parent_id& parent_id, int key,
                          float alpha);

// skinning.cpp ------------------------------------------------------------------

// Q19. The skinning frames S_j = T_j B_j^-1 (the sheet's inversed and multiply
// lines): T the animated skeleton's global frames, B the bind pose's global frames.
skeleton_geometry binded_skeleton(const skeleton_geometry& animated_global, const skeleton_geometry& bind_global);

// Q19. The skinned positions, one per vertex of `rest`: p = sum_i w_i S_{j_i} p0
// over the vertex's influences, with S = `binded` (binded_skeleton's frames).
std::vector<glm::vec3> apply_skinning(const mesh_skinned& rest, const skeleton_geometry& binded);

// Q25. A vertex's weight colour: its joints' colours blended by its weights,
// sum_i w_i joint_colours[j_i].
glm::vec3 weight_colour(const vertex_weight_parameter& weights, const std::vector<glm::vec3>& joint_colours);

// skinning.vert (Q28) is the vertex shader: see docs/lab.md for its inputs.

}  // namespace lab
