#pragma once
// Skinning weights: up to six (joint, weight) pairs per vertex, in flat arrays
// that the skinning loop streams through. Unused pairs are (0, 0).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace skinlab {

inline constexpr int kMaxInfluences = 6;

struct SkinWeights {
  std::vector<std::int32_t> joints;  // vertex-major: joints[v * kMaxInfluences + i]
  std::vector<float> weights;        // same layout

  std::size_t vertex_count() const { return joints.size() / kMaxInfluences; }
  void resize(std::size_t vertex_count) {
    joints.assign(vertex_count * kMaxInfluences, 0);
    weights.assign(vertex_count * kMaxInfluences, 0.0f);
  }
  void set(std::size_t vertex, int slot, int joint, float weight) {
    joints[vertex * kMaxInfluences + static_cast<std::size_t>(slot)] = joint;
    weights[vertex * kMaxInfluences + static_cast<std::size_t>(slot)] = weight;
  }
};

// The first problem with vertex v's row, or nothing: a joint outside
// [0, joint_count), a weight that is not finite or is negative, a sum that is not > 0.
std::optional<std::string> validate_row(const SkinWeights& w, std::size_t v, int joint_count);

// Validates every row (the message names the vertex, counting from 0) and scales
// each to sum 1. On error nothing is changed.
std::optional<std::string> validate_and_normalize(SkinWeights& w, int joint_count);

// The largest number of non-zero weights on one vertex.
int max_influences(const SkinWeights& w);

// The vertices with a weight > 0 on any of `joints` (the skin those joints move),
// in increasing order.
std::vector<std::size_t> vertices_weighted_to(const SkinWeights& w, std::span<const int> joints);

}  // namespace skinlab
