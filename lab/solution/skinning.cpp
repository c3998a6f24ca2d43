// Skinning (part 3.3 of the sheet) and the weights' colours (Q25): Q19, Q25.
#include "lab.hpp"

namespace lab {

skeleton_geometry binded_skeleton(const skeleton_geometry& animated_global, const skeleton_geometry& bind_global) {
  // S_j = T_j B_j^-1.
  return multiply(animated_global, inversed(bind_global));
}

std::vector<glm::vec3> apply_skinning(const mesh_skinned& rest, const skeleton_geometry& binded) {
  std::vector<glm::vec3> positions(rest.positions.size());
  for (std::size_t v = 0; v < rest.positions.size(); ++v) {
    const glm::vec3& p0 = rest.positions[v];
    glm::vec3 p(0.0f);
    // p = sum_i w_i S_j p0, S_j p0 = q_j p0 + t_j.
    for (const joint_weight& influence : rest.weights[v].influences) {
      const joint_frame& s = binded[static_cast<std::size_t>(influence.joint)];
      p += influence.weight * (s.rotation * p0 + s.translation);
    }
    positions[v] = p;
  }
  return positions;
}

glm::vec3 weight_colour(const vertex_weight_parameter& weights, const std::vector<glm::vec3>& joint_colours) {
  glm::vec3 colour(0.0f);
  for (const joint_weight& influence : weights.influences)
    colour += influence.weight * joint_colours[static_cast<std::size_t>(influence.joint)];
  return colour;
}

}  // namespace lab
