// Part 3 of the lab sheet: the cylinder, its skeleton, its animation and its
// weights. Each function's contract is in lab.hpp and docs/lab.md; replace each
// `throw not_started(...)` by your code, then run `make grade`.
#include <cmath>

#include "lab.hpp"

namespace lab {

// Q3.
mesh_skinned build_cylinder(float radius, float length, int samples_around, int samples_along) {
  (void)radius, (void)length, (void)samples_around, (void)samples_along;
  throw not_started("build_cylinder");
}

// Q7-8.
skeleton_geometry cylinder_bind_pose(float length) {
  (void)length;
  throw not_started("cylinder_bind_pose");
}

// Q8.
skeleton_parent_id cylinder_parent_id() { throw not_started("cylinder_parent_id"); }

// Q13.
skeleton_animation cylinder_animation(float length) {
  (void)length;
  throw not_started("cylinder_animation");
}

// Q16.
std::vector<vertex_weight_parameter> rigid_weights(const mesh_skinned& mesh, float length) {
  (void)mesh, (void)length;
  throw not_started("rigid_weights");
}

// Q20.
std::vector<vertex_weight_parameter> linear_weights(const mesh_skinned& mesh, float length) {
  (void)mesh, (void)length;
  throw not_started("linear_weights");
}

}  // namespace lab
