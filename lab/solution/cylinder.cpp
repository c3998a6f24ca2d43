// The cylinder of part 3 of the lab sheet: its surface (Q3), its skeleton (Q7-8),
// its animation (Q13) and its weights (Q16, Q20).
#include <cmath>

#include "lab.hpp"

namespace lab {

mesh_skinned build_cylinder(float radius, float length, int samples_around, int samples_along) {
  mesh_skinned mesh;
  const float pi = 3.14159265358979f;
  // Ring i at height z_i, vertex k at angle 2 pi k / samples_around.
  for (int i = 0; i < samples_along; ++i) {
    const float z = length * static_cast<float>(i) / static_cast<float>(samples_along - 1);
    for (int k = 0; k < samples_around; ++k) {
      const float angle = 2.0f * pi * static_cast<float>(k) / static_cast<float>(samples_around);
      mesh.positions.push_back({radius * std::cos(angle), radius * std::sin(angle), z});
    }
  }
  // Two triangles per quad between rings i and i + 1, counter-clockwise seen
  // from outside; the last vertex of a ring joins back to the first.
  for (int i = 0; i + 1 < samples_along; ++i) {
    for (int k = 0; k < samples_around; ++k) {
      const unsigned a = static_cast<unsigned>(i * samples_around + k);
      const unsigned b = static_cast<unsigned>(i * samples_around + (k + 1) % samples_around);
      const unsigned c = a + static_cast<unsigned>(samples_around);
      const unsigned d = b + static_cast<unsigned>(samples_around);
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
  }
  return mesh;
}

skeleton_geometry cylinder_bind_pose(float length) {
  // Q7: the frames are aligned, so each joint is only a translation along z.
  const glm::quat no_rotation(1.0f, 0.0f, 0.0f, 0.0f);  // glm: w first
  skeleton_geometry bind_pose;
  bind_pose.push_back({glm::vec3(0.0f, 0.0f, 0.0f), no_rotation});
  bind_pose.push_back({glm::vec3(0.0f, 0.0f, length / 2.0f), no_rotation});
  bind_pose.push_back({glm::vec3(0.0f, 0.0f, length / 2.0f), no_rotation});  // from joint 1
  return bind_pose;
}

skeleton_parent_id cylinder_parent_id() { return {-1, 0, 1}; }

skeleton_animation cylinder_animation(float length) {
  skeleton_animation animation;
  for (int k = 0; k < 4; ++k) {
    skeleton_geometry key = cylinder_bind_pose(length);
    const float angle = glm::radians(30.0f * static_cast<float>(k));
    key[1].rotation = glm::angleAxis(angle, glm::vec3(1.0f, 0.0f, 0.0f));
    animation.push_back(key);
  }
  return animation;
}

std::vector<vertex_weight_parameter> rigid_weights(const mesh_skinned& mesh, float length) {
  std::vector<vertex_weight_parameter> weights(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const int joint = mesh.positions[v].z < length / 2.0f ? 0 : 1;
    weights[v].influences[0] = {joint, 1.0f};
  }
  return weights;
}

std::vector<vertex_weight_parameter> linear_weights(const mesh_skinned& mesh, float length) {
  std::vector<vertex_weight_parameter> weights(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const float w1 = glm::clamp(mesh.positions[v].z / length, 0.0f, 1.0f);
    weights[v].influences[0] = {0, 1.0f - w1};
    weights[v].influences[1] = {1, w1};
  }
  return weights;
}

}  // namespace lab
