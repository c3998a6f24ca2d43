// Skinning (part 3.3 of the sheet) and the weights' colours (Q25). Each
// function's contract is in lab.hpp and docs/lab.md; replace each
// `throw not_started(...)` by your code, then run `make grade`.
#include "lab.hpp"

namespace lab {

// Q19.
skeleton_geometry binded_skeleton(const skeleton_geometry& animated_global, const skeleton_geometry& bind_global) {
  (void)animated_global, (void)bind_global;
  throw not_started("binded_skeleton");
}

// Q19.
std::vector<glm::vec3> apply_skinning(const mesh_skinned& rest, const skeleton_geometry& binded) {
  (void)rest, (void)binded;
  throw not_started("apply_skinning");
}

// Q25.
glm::vec3 weight_colour(const vertex_weight_parameter& weights, const std::vector<glm::vec3>& joint_colours) {
  (void)weights, (void)joint_colours;
  throw not_started("weight_colour");
}

}  // namespace lab
