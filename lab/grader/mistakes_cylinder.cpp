// The cylinder's known mistakes (Q3, Q8, Q13, Q16, Q20).
#include <cmath>

#include "lab/grader/mistakes.hpp"
#include "lab/reference/lab_reference.hpp"

namespace skinlab::grader {

namespace {

using ::lab::mesh_skinned;
using ::lab::skeleton_animation;
using ::lab::skeleton_geometry;
using ::lab::vertex_weight_parameter;

constexpr float kPi = 3.14159265358979f;

// Q3 -----------------------------------------------------------------------------

// The solution's tube with one thing changed: the heights, the angles, the axis
// or the winding (each mistake below changes one).
struct TubeRecipe {
  int rings;
  float (*z)(int ring, int samples_along, float length);
  float (*angle)(int k, int samples_around);
  bool along_y = false;
  bool inward = false;
};

float z_spread(int i, int along, float length) {
  return length * static_cast<float>(i) / static_cast<float>(along - 1);
}
float angle_radians(int k, int around) { return 2.0f * kPi * static_cast<float>(k) / static_cast<float>(around); }

mesh_skinned tube(float radius, float length, int around, int along, const TubeRecipe& recipe) {
  mesh_skinned mesh;
  for (int i = 0; i < recipe.rings; ++i)
    for (int k = 0; k < around; ++k) {
      const float a = recipe.angle(k, around), z = recipe.z(i, along, length);
      const glm::vec3 p(radius * std::cos(a), radius * std::sin(a), z);
      mesh.positions.push_back(recipe.along_y ? glm::vec3(p.x, p.z, -p.y) : p);
    }
  for (int i = 0; i + 1 < recipe.rings; ++i)
    for (int k = 0; k < around; ++k) {
      const unsigned a = static_cast<unsigned>(i * around + k),
                     b = static_cast<unsigned>(i * around + (k + 1) % around);
      const unsigned c = a + static_cast<unsigned>(around), d = b + static_cast<unsigned>(around);
      if (recipe.inward) {
        mesh.triangles.push_back({a, d, b});
        mesh.triangles.push_back({a, c, d});
      } else {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({a, d, c});
      }
    }
  return mesh;
}

// samples_along + 1 rings: the samples counted as segments.
mesh_skinned cylinder_rings_plus_one(float r, float l, int around, int along) {
  return tube(r, l, around, along,
              {along + 1, [](int i, int n, float len) { return len * static_cast<float>(i) / static_cast<float>(n); },
               angle_radians});
}
// z = length i / samples_along: the last ring one step short of the end.
mesh_skinned cylinder_last_ring_short(float r, float l, int around, int along) {
  return tube(r, l, around, along,
              {along, [](int i, int n, float len) { return len * static_cast<float>(i) / static_cast<float>(n); },
               angle_radians});
}
// Angle 2 pi k / (samples_around - 1): the last vertex lands on the first.
mesh_skinned cylinder_seam_counted_twice(float r, float l, int around, int along) {
  return tube(r, l, around, along, {along, z_spread, [](int k, int n) {
                                      return 2.0f * kPi * static_cast<float>(k) / static_cast<float>(n - 1);
                                    }});
}
mesh_skinned cylinder_along_y(float r, float l, int around, int along) {
  return tube(r, l, around, along, {along, z_spread, angle_radians, true});
}
mesh_skinned cylinder_inward(float r, float l, int around, int along) {
  return tube(r, l, around, along, {along, z_spread, angle_radians, false, true});
}
// cos(360 k / n): degrees where std::cos takes radians.
mesh_skinned cylinder_angle_in_degrees(float r, float l, int around, int along) {
  return tube(r, l, around, along,
              {along, z_spread, [](int k, int n) { return 360.0f * static_cast<float>(k) / static_cast<float>(n); }});
}
// z from -length / 2 to length / 2.
mesh_skinned cylinder_centred(float r, float l, int around, int along) {
  return tube(r, l, around, along,
              {along, [](int i, int n, float len) { return z_spread(i, n, len) - 0.5f * len; }, angle_radians});
}

// Q8 -----------------------------------------------------------------------------

// glm::quat(0, 0, 0, 1) is w = 0, z = 1 (a half turn about z), not the sheet's quaternion(0, 0, 0, 1).
skeleton_geometry bind_pose_xyzw(float length) {
  const glm::quat q(0.0f, 0.0f, 0.0f, 1.0f);
  return {{{0, 0, 0}, q}, {{0, 0, length / 2}, q}, {{0, 0, length / 2}, q}};
}
// Joint 2 at its global place, (0, 0, length), written as its local frame.
skeleton_geometry bind_pose_global_positions(float length) {
  return {{{0, 0, 0}, {1, 0, 0, 0}}, {{0, 0, length / 2}, {1, 0, 0, 0}}, {{0, 0, length}, {1, 0, 0, 0}}};
}
::lab::skeleton_parent_id parents_from_root() { return {-1, 0, 0}; }

// Q13 ----------------------------------------------------------------------------

skeleton_animation animation_with(float length, glm::quat (*rotation)(int key)) {
  skeleton_animation keys;
  for (int k = 0; k < 4; ++k) {
    skeleton_geometry key = lab_reference::cylinder_bind_pose(length);
    key[1].rotation = rotation(k);
    keys.push_back(key);
  }
  return keys;
}
skeleton_animation animation_degrees_as_radians(float length) {
  return animation_with(length,
                        [](int k) { return glm::angleAxis(30.0f * static_cast<float>(k), glm::vec3(1, 0, 0)); });
}
// (cos a, sin a x): the quaternion of a turn by a has the half angle, (cos a/2, sin a/2 x).
skeleton_animation animation_full_angle(float length) {
  return animation_with(length, [](int k) {
    const float a = glm::radians(30.0f * static_cast<float>(k));
    return glm::quat(std::cos(a), std::sin(a), 0.0f, 0.0f);
  });
}
skeleton_animation animation_about_y(float length) {
  return animation_with(
      length, [](int k) { return glm::angleAxis(glm::radians(30.0f * static_cast<float>(k)), glm::vec3(0, 1, 0)); });
}
// Joint 2 turned as well as joint 1.
skeleton_animation animation_joint_2_turned(float length) {
  skeleton_animation keys = lab_reference::cylinder_animation(length);
  for (skeleton_geometry& key : keys) key[2].rotation = key[1].rotation;
  return keys;
}

// Right angles, wrong axis: every rotation has the expected angle, some another axis.
bool shows_wrong_axis(const Output& expected, const Output& got) {
  if (expected.items.size() != got.items.size()) return false;
  bool axis_differs = false;
  for (std::size_t i = 0; i < got.items.size(); ++i) {
    const Item& e = expected.items[i];
    const Item& g = got.items[i];
    if (!e.rotation) {
      if (!same_item(e, g)) return false;
      continue;
    }
    if (g.values.size() != 4 || std::fabs(std::fabs(e.values[0]) - std::fabs(g.values[0])) > 1e-5) return false;
    axis_differs = axis_differs || !same_item(e, g);
  }
  return axis_differs;
}

// Q16, Q20 -----------------------------------------------------------------------

std::vector<vertex_weight_parameter> weights_by(const mesh_skinned& mesh, float length,
                                                void (*set)(vertex_weight_parameter& w, float z, float length)) {
  std::vector<vertex_weight_parameter> w(mesh.positions.size());
  for (std::size_t v = 0; v < w.size(); ++v) set(w[v], mesh.positions[v].z, length);
  return w;
}
std::vector<vertex_weight_parameter> rigid_halves_swapped(const mesh_skinned& mesh, float length) {
  return weights_by(mesh, length, [](vertex_weight_parameter& w, float z, float l) {
    w.influences[0] = {z < l / 2 ? 1 : 0, 1.0f};
  });
}
std::vector<vertex_weight_parameter> rigid_second_half_joint_2(const mesh_skinned& mesh, float length) {
  return weights_by(mesh, length, [](vertex_weight_parameter& w, float z, float l) {
    w.influences[0] = {z < l / 2 ? 0 : 2, 1.0f};
  });
}
// z < length: everything on joint 0.
std::vector<vertex_weight_parameter> rigid_split_at_length(const mesh_skinned& mesh, float length) {
  return weights_by(mesh, length, [](vertex_weight_parameter& w, float z, float l) {
    w.influences[0] = {z < l ? 0 : 1, 1.0f};
  });
}
std::vector<vertex_weight_parameter> linear_ramp_reversed(const mesh_skinned& mesh, float length) {
  return weights_by(mesh, length, [](vertex_weight_parameter& w, float z, float l) {
    const float w1 = glm::clamp(z / l, 0.0f, 1.0f);
    w.influences[0] = {0, w1};
    w.influences[1] = {1, 1.0f - w1};
  });
}
// Joint 1 ramped over the first half only, joint 0 over the whole length.
std::vector<vertex_weight_parameter> linear_not_summing_to_one(const mesh_skinned& mesh, float length) {
  return weights_by(mesh, length, [](vertex_weight_parameter& w, float z, float l) {
    w.influences[0] = {0, 1.0f - glm::clamp(z / l, 0.0f, 1.0f)};
    w.influences[1] = {1, glm::clamp(z / (l / 2), 0.0f, 1.0f)};
  });
}

// Some vertex's weights do not sum to 1.
bool shows_sum_not_one(const Output&, const Output& got) {
  for (std::size_t i = 1; i < got.items.size(); ++i) {
    double sum = 0;
    for (const double w : got.items[i].values) sum += w;
    if (!(std::fabs(sum - 1.0) <= 1e-5)) return true;
  }
  return false;
}

}  // namespace

std::vector<Mistake> build_cylinder_mistakes() {
  return {
      {"samples_as_segments",
       "samples_along + 1 rings: samples_along counts the rings (vertices along the axis), "
       "not the segments between them",
       swap_in<&LabFunctions::build_cylinder, &cylinder_rings_plus_one>},
      {"last_ring_short", "the last ring short of z = length: ring i is at length i / (samples_along - 1)",
       swap_in<&LabFunctions::build_cylinder, &cylinder_last_ring_short>},
      {"seam_counted_twice",
       "angle 2 pi k / (samples_around - 1): the last vertex lands on the first; the angle step "
       "is 2 pi / samples_around",
       swap_in<&LabFunctions::build_cylinder, &cylinder_seam_counted_twice>},
      {"axis_along_y", "the tube along y: the sheet's cylinder lies along z (Q3), from z = 0 to z = length",
       swap_in<&LabFunctions::build_cylinder, &cylinder_along_y>},
      {"triangles_wound_inward",
       "the triangles are clockwise seen from outside (normals inward): swap two indices "
       "of each",
       swap_in<&LabFunctions::build_cylinder, &cylinder_inward>},
      {"angle_in_degrees", "cos and sin given degrees: std::cos takes radians, angle = 2 pi k / samples_around",
       swap_in<&LabFunctions::build_cylinder, &cylinder_angle_in_degrees>},
      {"centred_on_origin", "z from -length/2 to length/2: the project's cylinder starts at z = 0, where joint 0 is",
       swap_in<&LabFunctions::build_cylinder, &cylinder_centred>},
  };
}

std::vector<Mistake> bind_pose_mistakes() {
  return {
      {"quaternion_xyzw_order",
       "glm::quat(0, 0, 0, 1) is w = 0, z = 1, a half turn about z: glm takes w first, the "
       "identity is glm::quat(1, 0, 0, 0) (the sheet's quaternion(0, 0, 0, 1) lists x, y, z, w)",
       swap_in<&LabFunctions::cylinder_bind_pose, &bind_pose_xyzw>},
      {"global_position_as_local",
       "joint 2 at (0, 0, length): its frame is local to joint 1, so (0, 0, length / 2) (Q7)",
       swap_in<&LabFunctions::cylinder_bind_pose, &bind_pose_global_positions>},
      {"joint_2_child_of_root", "parent(2) = 0: the bones are end to end, parent(2) = 1",
       swap_in<&LabFunctions::cylinder_parent_id, &parents_from_root>},
  };
}

std::vector<Mistake> cylinder_animation_mistakes() {
  return {
      {"degrees_as_radians", "angleAxis given 30 k: glm takes radians, glm::radians(30.0f * k)",
       swap_in<&LabFunctions::cylinder_animation, &animation_degrees_as_radians>},
      {"full_angle_in_quaternion",
       "(cos a, sin a x): a turn by a is the quaternion (cos a/2, sin a/2 x); "
       "glm::angleAxis does it",
       swap_in<&LabFunctions::cylinder_animation, &animation_full_angle>},
      {"joint_2_turned", "joint 2 turned too: only joint 1 turns; joint 2 follows it as its child (Q13, figure 3)",
       swap_in<&LabFunctions::cylinder_animation, &animation_joint_2_turned>},
      {"wrong_axis", "the right angles about another axis: the bend turns joint 1 about its local x, (1, 0, 0)",
       swap_in<&LabFunctions::cylinder_animation, &animation_about_y>, shows_wrong_axis},
  };
}

std::vector<Mistake> rigid_weights_mistakes() {
  return {
      {"halves_swapped", "joint 1 below and joint 0 above: the first half (z < length / 2) follows joint 0 (Q16)",
       swap_in<&LabFunctions::rigid_weights, &rigid_halves_swapped>},
      {"second_half_on_joint_2", "the second half on joint 2: only joints 0 and 1 carry weight, joint 2 is the end",
       swap_in<&LabFunctions::rigid_weights, &rigid_second_half_joint_2>},
      {"split_at_length", "every vertex on joint 0: the halves split at z = length / 2",
       swap_in<&LabFunctions::rigid_weights, &rigid_split_at_length>},
  };
}

std::vector<Mistake> linear_weights_mistakes() {
  return {
      {"rigid_weights_kept", "the rigid weights of Q16: joint 1's weight grows linearly, z / length (Q20)",
       swap_in<&LabFunctions::linear_weights, &lab_reference::rigid_weights>},
      {"ramp_reversed", "joint 0's weight grows along z: joint 0's decreases from 1 to 0, joint 1's is z / length",
       swap_in<&LabFunctions::linear_weights, &linear_ramp_reversed>},
      {"not_summing_to_one", "a vertex's weights do not sum to 1: w0 = 1 - w1",
       swap_in<&LabFunctions::linear_weights, &linear_not_summing_to_one>, shows_sum_not_one},
  };
}

}  // namespace skinlab::grader
