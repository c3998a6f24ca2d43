#include "core/skin/packed_skin.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/model/skin_weights.hpp"

namespace skinlab {

namespace {

constexpr std::size_t kGroup = PackedSkin::kGroup;

// The first problem with these inputs, or empty.
std::string packing_problem(std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals,
                            std::span<const std::int32_t> joints, std::span<const float> weights) {
  const std::size_t n = rest_positions.size();
  if (!rest_normals.empty() && rest_normals.size() != n) return "normals and positions differ in count";
  if (joints.size() != n * kMaxInfluences || weights.size() != n * kMaxInfluences)
    return "joints or weights are not six per vertex";
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::size_t v = k / kMaxInfluences;
    if (joints[k] < 0 || joints[k] >= static_cast<std::int32_t>(PackedSkin::kMaxJoints))
      return "vertex " + std::to_string(v) + ": joint " + std::to_string(joints[k]) + " does not fit in 8 bits";
    if (!(weights[k] >= 0.0f && weights[k] <= 1.0f))
      return "vertex " + std::to_string(v) + ": weight " + std::to_string(weights[k]) + " is not in [0, 1]";
  }
  return {};
}

// Vertex v's non-zero (joint, 16-bit weight) pairs in their order, their sum
// round(65535 x the float sum), the rounding left over on the largest weight.
int quantized_row(std::span<const std::int32_t> joints, std::span<const float> weights, std::size_t v,
                  std::uint8_t (&j)[kMaxInfluences], std::uint16_t (&q)[kMaxInfluences]) {
  int count = 0;
  double sum = 0.0;
  long quantized_sum = 0;
  int largest = 0;
  for (int i = 0; i < kMaxInfluences; ++i) {
    const float w = weights[v * kMaxInfluences + static_cast<std::size_t>(i)];
    if (w == 0.0f) continue;
    j[count] = static_cast<std::uint8_t>(joints[v * kMaxInfluences + static_cast<std::size_t>(i)]);
    q[count] = static_cast<std::uint16_t>(std::lround(double{w} * PackedSkin::kWeightScale));
    sum += w;
    quantized_sum += q[count];
    if (q[count] > q[largest]) largest = count;
    ++count;
  }
  if (count > 0) {
    const long target = std::min<long>(std::lround(sum * PackedSkin::kWeightScale), 65535L * count);
    const long fixed = std::clamp<long>(long{q[largest]} + target - quantized_sum, 0, 65535);
    q[largest] = static_cast<std::uint16_t>(fixed);
  }
  return count;
}

// Group g's record: positions and normals (zero beyond the last vertex), then slot-major
// joints and weights.
void write_record(PackedSkin::Unit* record, std::size_t g, std::size_t slots, std::size_t n,
                  std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals,
                  std::span<const std::int32_t> joints, std::span<const float> weights) {
  float* floats = reinterpret_cast<float*>(record);
  std::uint8_t* joint_bytes = reinterpret_cast<std::uint8_t*>(floats + PackedSkin::kInfluencesAt);
  std::uint16_t* weight_bits = reinterpret_cast<std::uint16_t*>(joint_bytes + kGroup * slots);
  for (std::size_t k = 0; k < kGroup; ++k) {
    const std::size_t v = g * kGroup + k;
    if (v >= n) break;
    std::memcpy(floats + 3 * k, &rest_positions[v], sizeof(glm::vec3));
    if (!rest_normals.empty()) std::memcpy(floats + PackedSkin::kNormalsAt + 3 * k, &rest_normals[v], sizeof(glm::vec3));
    std::uint8_t j[kMaxInfluences] = {};
    std::uint16_t q[kMaxInfluences] = {};
    quantized_row(joints, weights, v, j, q);
    for (std::size_t i = 0; i < slots; ++i) {
      joint_bytes[i * kGroup + k] = j[i];
      weight_bits[i * kGroup + k] = q[i];
    }
  }
}

}  // namespace

std::size_t PackedSkin::bytes() const {
  return data.size() * sizeof(Unit) + influences.size() * sizeof(std::uint8_t) + offsets.size() * sizeof(std::uint32_t);
}

PackedSkinResult build_packed_skin(std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals,
                                   std::span<const std::int32_t> joints, std::span<const float> weights) {
  PackedSkinResult result;
  result.error = packing_problem(rest_positions, rest_normals, joints, weights);
  if (!result.error.empty()) return result;
  PackedSkin& s = result.skin;
  const std::size_t n = rest_positions.size();
  s.vertex_count = n;
  const std::size_t groups = (n + kGroup - 1) / kGroup;
  s.influences.resize(groups);
  s.offsets.resize(groups);
  std::size_t units = 0;
  for (std::size_t g = 0; g < groups; ++g) {
    std::size_t slots = 1;
    for (std::size_t v = g * kGroup; v < std::min(n, (g + 1) * kGroup); ++v) {
      std::size_t count = 0;
      for (int i = 0; i < kMaxInfluences; ++i) {
        const std::size_t k = v * kMaxInfluences + static_cast<std::size_t>(i);
        if (weights[k] == 0.0f) continue;
        ++count;
        s.joints_needed = std::max(s.joints_needed, static_cast<std::size_t>(joints[k]) + 1);
      }
      slots = std::max(slots, count);
    }
    s.influences[g] = static_cast<std::uint8_t>(slots);
    s.offsets[g] = static_cast<std::uint32_t>(units);
    units += PackedSkin::record_units(slots);
  }
  s.joints_needed = std::max<std::size_t>(s.joints_needed, 1);  // the padding slots read joint 0
  s.data.assign(units, PackedSkin::Unit{});
  for (std::size_t g = 0; g < groups; ++g)
    write_record(&s.data[s.offsets[g]], g, s.influences[g], n, rest_positions, rest_normals, joints, weights);
  return result;
}

PackedVertex packed_vertex(const PackedSkin& skin, std::size_t v) {
  const std::size_t g = v / kGroup, k = v % kGroup;
  const std::size_t slots = skin.influences[g];
  const float* floats = reinterpret_cast<const float*>(&skin.data[skin.offsets[g]]);
  const std::uint8_t* joint_bytes = reinterpret_cast<const std::uint8_t*>(floats + PackedSkin::kInfluencesAt);
  const std::uint16_t* weight_bits = reinterpret_cast<const std::uint16_t*>(joint_bytes + kGroup * slots);
  PackedVertex p{};
  p.slots = static_cast<int>(slots);
  for (std::size_t i = 0; i < slots; ++i) {
    p.joints[i] = joint_bytes[i * kGroup + k];
    p.weights[i] = static_cast<float>(weight_bits[i * kGroup + k]) * (1.0f / PackedSkin::kWeightScale);  // as the kernels decode
  }
  std::memcpy(&p.position, floats + 3 * k, sizeof(glm::vec3));
  std::memcpy(&p.normal, floats + PackedSkin::kNormalsAt + 3 * k, sizeof(glm::vec3));
  return p;
}

}  // namespace skinlab
