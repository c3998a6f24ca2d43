#include "core/anim/synthetic_model.hpp"

#include <cmath>
#include <string>

#include <glm/gtc/quaternion.hpp>

namespace skinlab {

Model make_synthetic_skeleton(int joints, int keys) {
  Model m;
  m.name = "synthetic " + std::to_string(joints) + "-joint skeleton";
  m.skeleton.parents.resize(static_cast<std::size_t>(joints));
  m.skeleton.names.resize(static_cast<std::size_t>(joints));
  m.bind_global.resize(static_cast<std::size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    const auto u = static_cast<std::size_t>(j);
    m.skeleton.parents[u] = j == 0 ? -1 : (j - 1) / 2;
    m.skeleton.names[u] = "joint" + std::to_string(j);
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    m.bind_global[u].translation =
        j == 0 ? glm::vec3(0.0f) : m.bind_global[static_cast<std::size_t>((j - 1) / 2)].translation + up;
  }
  compute_inverse_bind(m);
  Clip clip;
  clip.name = "wave";
  clip.joint_count = joints;
  clip.keys.resize(static_cast<std::size_t>(keys) * static_cast<std::size_t>(joints));
  for (int k = 0; k < keys; ++k)
    for (int j = 0; j < joints; ++j) {
      RigidFrame& f = clip.key(k)[static_cast<std::size_t>(j)];
      const float angle = glm::radians(20.0f) * std::sin(0.3f * static_cast<float>(k) + 0.1f * static_cast<float>(j));
      const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, static_cast<float>(j % 3), static_cast<float>(j % 5)));
      f.rotation = glm::angleAxis(angle, axis);
      f.translation = j == 0 ? glm::vec3(0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    }
  m.clips.push_back(std::move(clip));
  return m;
}

}  // namespace skinlab
