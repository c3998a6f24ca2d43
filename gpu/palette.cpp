#include "gpu/palette.hpp"

#include <algorithm>
#include <cmath>

namespace skinlab::gpu {

// Both formulas are repeated in shaders/mesh.vert and mesh.frag; keep them equal.
glm::vec3 joint_colour(int joint) {
  const float h = glm::fract(static_cast<float>(joint) * 0.61803398875f);
  glm::vec3 k = glm::abs(glm::fract(glm::vec3(h) + glm::vec3(0.0f, 2.0f / 3.0f, 1.0f / 3.0f)) * 6.0f - 3.0f) - 1.0f;
  k = glm::clamp(k, 0.0f, 1.0f);
  return 0.95f * glm::mix(glm::vec3(1.0f), k, 0.8f);
}

glm::vec3 heat_colour(float w) {
  const glm::vec3 c[5] = {{0.05f, 0.08f, 0.40f},
                          {0.10f, 0.45f, 0.90f},
                          {0.20f, 0.80f, 0.30f},
                          {0.95f, 0.85f, 0.20f},
                          {0.85f, 0.10f, 0.10f}};
  const float t = std::clamp(w, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(static_cast<int>(t), 3);
  return glm::mix(c[i], c[i + 1], t - static_cast<float>(i));
}

}  // namespace skinlab::gpu
