#include "core/model/skin_weights.hpp"

#include <algorithm>
#include <cmath>

namespace skinlab {

std::optional<std::string> validate_row(const SkinWeights& w, std::size_t v, int joint_count) {
  double sum = 0.0;
  for (int i = 0; i < kMaxInfluences; ++i) {
    const std::size_t k = v * kMaxInfluences + static_cast<std::size_t>(i);
    const int j = w.joints[k];
    const float x = w.weights[k];
    if (!std::isfinite(x)) return "weight " + std::to_string(i) + " is not a finite number";
    if (x < 0.0f) return "weight " + std::to_string(i) + " is negative (" + std::to_string(x) + ")";
    if (j < 0 || j >= joint_count)
      return "joint " + std::to_string(j) + " is outside the skeleton's " + std::to_string(joint_count) + " joints";
    sum += x;
  }
  if (!(sum > 0.0)) return "the weights sum to " + std::to_string(sum) + ", not more than 0";
  return std::nullopt;
}

std::optional<std::string> validate_and_normalize(SkinWeights& w, int joint_count) {
  if (w.weights.size() != w.joints.size()) return std::string("joint and weight arrays differ in size");
  const std::size_t n = w.vertex_count();
  for (std::size_t v = 0; v < n; ++v)
    if (auto error = validate_row(w, v, joint_count)) return "vertex " + std::to_string(v) + ": " + *error;
  for (std::size_t v = 0; v < n; ++v) {
    float* row = &w.weights[v * kMaxInfluences];
    double sum = 0.0;
    for (int i = 0; i < kMaxInfluences; ++i) sum += row[i];
    for (int i = 0; i < kMaxInfluences; ++i) row[i] = static_cast<float>(row[i] / sum);
  }
  return std::nullopt;
}

int max_influences(const SkinWeights& w) {
  int best = 0;
  for (std::size_t v = 0; v < w.vertex_count(); ++v) {
    int count = 0;
    for (int i = 0; i < kMaxInfluences; ++i)
      count += w.weights[v * kMaxInfluences + static_cast<std::size_t>(i)] > 0.0f;
    if (count > best) best = count;
  }
  return best;
}

std::vector<std::size_t> vertices_weighted_to(const SkinWeights& w, std::span<const int> joints) {
  std::vector<std::size_t> out;
  constexpr auto row = static_cast<std::size_t>(kMaxInfluences);
  for (std::size_t v = 0; v < w.vertex_count(); ++v)
    for (std::size_t i = 0; i < row; ++i)
      if (w.weights[v * row + i] > 0.0f &&
          std::find(joints.begin(), joints.end(), w.joints[v * row + i]) != joints.end()) {
        out.push_back(v);
        break;
      }
  return out;
}

}  // namespace skinlab
