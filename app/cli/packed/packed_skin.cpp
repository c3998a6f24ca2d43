#include "app/cli/packed/packed_skin.hpp"

#include <algorithm>
#include <cfloat>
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
  for (std::size_t v = 0; v < n; ++v) {
    const auto finite = [](const glm::vec3& a) {
      return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
    };
    if (!finite(rest_positions[v])) return "vertex " + std::to_string(v) + ": its position is not finite";
    if (!rest_normals.empty() && !finite(rest_normals[v]))
      return "vertex " + std::to_string(v) + ": its normal is not finite";
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::size_t v = k / kMaxInfluences;
    if (joints[k] < 0 || joints[k] >= static_cast<std::int32_t>(PackedSkin::kMaxJoints))
      return "vertex " + std::to_string(v) + ": joint " + std::to_string(joints[k]) + " does not fit in 8 bits";
    if (!(weights[k] >= 0.0f && weights[k] <= 1.0f))
      return "vertex " + std::to_string(v) + ": weight " + std::to_string(weights[k]) + " is not in [0, 1]";
  }
  return {};
}

// A vertex's non-zero (joint, weight) pairs, in their order; in a palette, its
// weights on one joint added first.
struct Row {
  int count = 0;
  std::uint8_t joints[kMaxInfluences] = {};
  float weights[kMaxInfluences] = {};
  std::uint16_t quantized[kMaxInfluences] = {};
};

Row nonzero_row(std::span<const std::int32_t> joints, std::span<const float> weights, std::size_t v, bool merged) {
  Row row;
  for (int i = 0; i < kMaxInfluences; ++i) {
    const std::size_t k = v * kMaxInfluences + static_cast<std::size_t>(i);
    if (weights[k] == 0.0f) continue;
    const auto joint = static_cast<std::uint8_t>(joints[k]);
    int at = row.count;
    if (merged)
      for (int e = 0; e < row.count; ++e)
        if (row.joints[e] == joint) at = e;
    if (at == row.count) row.joints[row.count++] = joint;
    row.weights[at] += weights[k];
  }
  return row;
}

// The row's weights in 16 bits, their sum round(65535 x the float sum), the rounding
// left over on the largest.
void quantize(Row& row, std::span<const float> weights, std::size_t v) {
  double sum = 0.0;
  for (int i = 0; i < kMaxInfluences; ++i) sum += weights[v * kMaxInfluences + static_cast<std::size_t>(i)];
  long quantized_sum = 0;
  int largest = 0;
  for (int i = 0; i < row.count; ++i) {
    row.quantized[i] =
        static_cast<std::uint16_t>(std::min(65535L, std::lround(double{row.weights[i]} * PackedSkin::kWeightScale)));
    quantized_sum += row.quantized[i];
    if (row.quantized[i] > row.quantized[largest]) largest = i;
  }
  if (row.count == 0) return;
  const long target = std::min<long>(std::lround(sum * PackedSkin::kWeightScale), 65535L * row.count);
  row.quantized[largest] =
      static_cast<std::uint16_t>(std::clamp<long>(long{row.quantized[largest]} + target - quantized_sum, 0, 65535));
}

// Group g's vertices (a palette's weights per joint added), and the group's distinct joints, sorted.
struct GroupRows {
  Row rows[kGroup];
  std::size_t vertices = 0, slots = 1;
  std::vector<std::uint8_t> distinct;
};

void read_group(GroupRows& group, std::size_t g, std::size_t n, std::span<const std::int32_t> joints,
                std::span<const float> weights, bool merged) {
  group.vertices = std::min(kGroup, n - g * kGroup);
  group.slots = 1;
  group.distinct.clear();
  for (std::size_t k = 0; k < group.vertices; ++k) {
    Row& row = group.rows[k] = nonzero_row(joints, weights, g * kGroup + k, merged);
    quantize(row, weights, g * kGroup + k);
    group.slots = std::max(group.slots, static_cast<std::size_t>(row.count));
    group.distinct.insert(group.distinct.end(), row.joints, row.joints + row.count);
  }
  std::sort(group.distinct.begin(), group.distinct.end());
  group.distinct.erase(std::unique(group.distinct.begin(), group.distinct.end()), group.distinct.end());
  if (group.distinct.empty()) group.distinct.push_back(0);  // a group of zero rows: one joint, weight 0
}

// A palette group's box (origin and step an axis: 65535 steps span its vertices'
// extent) and its normals' step (32767 steps to its largest coordinate).
PackedSkin::PaletteHeader palette_header(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                         std::size_t first, std::size_t count) {
  PackedSkin::PaletteHeader h{};
  float largest = 0.0f;
  for (int c = 0; c < 3; ++c) {
    float lo = positions[first][c], hi = lo;
    for (std::size_t v = first; v < first + count; ++v) {
      lo = std::min(lo, positions[v][c]), hi = std::max(hi, positions[v][c]);
      if (!normals.empty()) largest = std::max(largest, std::abs(normals[v][c]));
    }
    h.origin[c] = lo;
    h.step[c] = static_cast<float>((double{hi} - double{lo}) / 65535.0);  // finite: the extent is, in double
  }
  h.normal_step = largest / 32767.0f;
  return h;
}

std::uint16_t position_code(float p, float origin, float step) {
  if (step == 0.0f) return 0;
  return static_cast<std::uint16_t>(std::clamp(std::round((double{p} - origin) / step), 0.0, 65535.0));
}
std::int16_t normal_code(float n, float step) {
  if (step == 0.0f) return 0;
  return static_cast<std::int16_t>(std::clamp(std::round(double{n} / step), -32767.0, 32767.0));
}

// Whether group g's data survives a palette's rounding as the header promises: every
// vertex's weights on one joint add up to at most 1 (unorm16), and its box and normal
// step decode within normal floats (no infinity past coordinates near FLT_MAX, no
// subnormal step, whose rounding is not half a step).
bool palette_holds(std::size_t g, std::size_t vertices, std::span<const glm::vec3> rest_positions,
                   std::span<const glm::vec3> rest_normals, std::span<const std::int32_t> joints,
                   std::span<const float> weights) {
  for (std::size_t k = 0; k < vertices; ++k) {
    const Row merged = nonzero_row(joints, weights, g * kGroup + k, true);
    for (int i = 0; i < merged.count; ++i)
      if (!(merged.weights[i] <= 1.0f)) return false;
  }
  const PackedSkin::PaletteHeader h = palette_header(rest_positions, rest_normals, g * kGroup, vertices);
  const auto normal_or_zero = [](float step) { return step == 0.0f || step >= FLT_MIN; };
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(std::fma(65535.0f, h.step[c], h.origin[c])) || !normal_or_zero(h.step[c])) return false;
  return std::isfinite(32767.0f * h.normal_step) && normal_or_zero(h.normal_step);
}

// Group g's record: positions and normals (zero beyond the last vertex), then its influences.
void write_record(PackedSkin::Unit* record, std::size_t g, const GroupRows& group, PackedSkin::GroupShape shape,
                  std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals) {
  auto* bytes = reinterpret_cast<std::uint8_t*>(record);
  auto* floats = reinterpret_cast<float*>(record);
  std::uint8_t* joint_bytes = shape.palette ? bytes + PackedSkin::kPaletteJointsAt
                                            : reinterpret_cast<std::uint8_t*>(floats + PackedSkin::kInfluencesAt);
  auto* weight_bits = reinterpret_cast<std::uint16_t*>(shape.palette ? bytes + PackedSkin::kPaletteWeightsAt
                                                                     : joint_bytes + kGroup * shape.count);
  auto* position_codes = reinterpret_cast<std::uint16_t*>(bytes + PackedSkin::kPalettePositionsAt);
  auto* normal_codes = reinterpret_cast<std::int16_t*>(bytes + PackedSkin::kPaletteNormalsAt);
  PackedSkin::PaletteHeader h{};
  if (shape.palette) {
    h = palette_header(rest_positions, rest_normals, g * kGroup, group.vertices);
    std::memcpy(bytes, &h, sizeof h);
    std::copy(group.distinct.begin(), group.distinct.end(), joint_bytes);
  }
  for (std::size_t k = 0; k < group.vertices; ++k) {
    const std::size_t v = g * kGroup + k;
    for (std::size_t c = 0; c < 3; ++c) {
      const float n = rest_normals.empty() ? 0.0f : rest_normals[v][static_cast<int>(c)];
      if (!shape.palette) {
        floats[3 * k + c] = rest_positions[v][static_cast<int>(c)];
        floats[PackedSkin::kNormalsAt + 3 * k + c] = n;
        continue;
      }
      position_codes[kGroup * c + k] = position_code(rest_positions[v][static_cast<int>(c)], h.origin[c], h.step[c]);
      normal_codes[kGroup * c + k] = normal_code(n, h.normal_step);
    }
    const Row& row = group.rows[k];
    for (int i = 0; i < row.count; ++i) {
      if (!shape.palette) {
        joint_bytes[static_cast<std::size_t>(i) * kGroup + k] = row.joints[i];
        weight_bits[static_cast<std::size_t>(i) * kGroup + k] = row.quantized[i];
        continue;
      }
      const auto at =
          std::lower_bound(group.distinct.begin(), group.distinct.end(), row.joints[i]) - group.distinct.begin();
      weight_bits[static_cast<std::size_t>(at) * kGroup + k] = row.quantized[i];
    }
  }
}

}  // namespace

bool palette_pays(std::size_t distinct, std::size_t slots) {
  return distinct <= PackedSkin::kMaxPalette && 14 * distinct <= 64 * slots + 24;
}

std::size_t PackedSkin::bytes() const {
  return data.size() * sizeof(Unit) + shapes.size() * sizeof(GroupShape) + offsets.size() * sizeof(std::uint32_t);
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
  s.shapes.resize(groups);
  s.offsets.resize(groups);
  std::size_t units = 0;
  GroupRows group;
  for (std::size_t g = 0; g < groups; ++g) {
    read_group(group, g, n, joints, weights, false);
    PackedSkin::GroupShape& shape = s.shapes[g];
    shape.palette = palette_pays(group.distinct.size(), group.slots) &&
                    palette_holds(g, group.vertices, rest_positions, rest_normals, joints, weights);
    shape.count = static_cast<std::uint8_t>(shape.palette ? group.distinct.size() : group.slots);
    s.joints_needed = std::max<std::size_t>(s.joints_needed, std::size_t{group.distinct.back()} + 1);
    s.offsets[g] = static_cast<std::uint32_t>(units);
    units += PackedSkin::record_units(shape);
  }
  s.data.assign(units, PackedSkin::Unit{});
  for (std::size_t g = 0; g < groups; ++g) {
    read_group(group, g, n, joints, weights, s.shapes[g].palette);
    write_record(&s.data[s.offsets[g]], g, group, s.shapes[g], rest_positions, rest_normals);
  }
  return result;
}

PackedVertex packed_vertex(const PackedSkin& skin, std::size_t v) {
  const std::size_t g = v / kGroup, k = v % kGroup;
  const PackedSkin::GroupShape shape = skin.shapes[g];
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(&skin.data[skin.offsets[g]]);
  const auto* floats = reinterpret_cast<const float*>(bytes);
  const std::uint8_t* joint_bytes = shape.palette
                                        ? bytes + PackedSkin::kPaletteJointsAt
                                        : reinterpret_cast<const std::uint8_t*>(floats + PackedSkin::kInfluencesAt);
  const auto* weight_bits = reinterpret_cast<const std::uint16_t*>(shape.palette ? bytes + PackedSkin::kPaletteWeightsAt
                                                                                 : joint_bytes + kGroup * shape.count);
  PackedVertex p{};
  p.blended = shape.count;
  p.palette = shape.palette;
  for (std::size_t i = 0; i < shape.count; ++i) {
    const std::uint16_t q = weight_bits[i * kGroup + k];
    if (shape.palette && q == 0) continue;
    p.joints[p.pairs] = shape.palette ? joint_bytes[i] : joint_bytes[i * kGroup + k];
    p.weights[p.pairs++] = static_cast<float>(q) * (1.0f / PackedSkin::kWeightScale);  // as the kernels decode
  }
  if (!shape.palette) {
    std::memcpy(&p.position, floats + 3 * k, sizeof(glm::vec3));
    std::memcpy(&p.normal, floats + PackedSkin::kNormalsAt + 3 * k, sizeof(glm::vec3));
    return p;
  }
  PackedSkin::PaletteHeader h;
  std::memcpy(&h, bytes, sizeof h);
  std::uint16_t position_q[3 * kGroup];
  std::int16_t normal_q[3 * kGroup];
  std::memcpy(position_q, bytes + PackedSkin::kPalettePositionsAt, sizeof position_q);
  std::memcpy(normal_q, bytes + PackedSkin::kPaletteNormalsAt, sizeof normal_q);
  for (int c = 0; c < 3; ++c) {  // as the kernels decode: one FMA, one product
    p.position[c] =
        std::fma(static_cast<float>(position_q[kGroup * static_cast<std::size_t>(c) + k]), h.step[c], h.origin[c]);
    p.normal[c] = static_cast<float>(normal_q[kGroup * static_cast<std::size_t>(c) + k]) * h.normal_step;
  }
  return p;
}

}  // namespace skinlab
