#pragma once
// Random skinning inputs with a fixed seed, for the skinning jobs' tests.
#include <cstdint>
#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model/skin_weights.hpp"

namespace skinlab::test {

enum class Matrices { rigid, affine };

struct Data {
  std::vector<glm::vec3> rest_positions, rest_normals;
  std::vector<std::int32_t> joints;
  std::vector<float> weights;
  std::vector<glm::mat4> matrices;
};

// n vertices in [-10, 10]^3 with random normals; 0 to 6 non-zero weights a vertex
// (a row of zeros included, whose normal falls back to the rest normal), summing to 1.
inline Data random_skin(std::size_t n, int joint_count, Matrices kind, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-10.0f, 10.0f), unit(-1.0f, 1.0f), positive(0.05f, 1.0f);
  std::uniform_int_distribution<int> joint(0, joint_count - 1), nonzero(0, kMaxInfluences);
  Data d;
  for (std::size_t v = 0; v < n; ++v) {
    d.rest_positions.push_back({coord(rng), coord(rng), coord(rng)});
    d.rest_normals.push_back(glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + glm::vec3(0.0f, 0.0f, 1e-3f)));
    const int k = v == 3 ? 0 : nonzero(rng);  // vertex 3: all six weights zero
    float sum = 0.0f;
    float w[kMaxInfluences] = {};
    for (int i = 0; i < k; ++i) sum += w[i] = positive(rng);
    for (int i = 0; i < kMaxInfluences; ++i) {
      d.joints.push_back(joint(rng));  // zero-weight slots too: any valid index
      d.weights.push_back(sum > 0.0f ? w[i] / sum : 0.0f);
    }
  }
  for (int j = 0; j < joint_count; ++j) {
    const glm::quat q = glm::normalize(glm::quat(unit(rng), unit(rng), unit(rng), unit(rng) + 1e-3f));
    glm::mat4 m = glm::mat4_cast(q);
    m[3] = glm::vec4(coord(rng), coord(rng), coord(rng), 1.0f);
    if (kind == Matrices::affine) {  // scale and shear: not rigid, still affine
      m[0] *= 0.5f + positive(rng);
      m[1] += 0.3f * m[2];
    }
    d.matrices.push_back(m);
  }
  return d;
}

}  // namespace skinlab::test
