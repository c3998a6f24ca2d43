#pragma once
// A mesh's skinning inputs prepared once, offline, for PackedSkinningJob
// (packed_skinning.hpp): built from the rest positions, normals and six-influence
// weights by build_packed_skin, then read once per frame as one stream.
//  - Vertices in groups of kGroup = 16, each group one record, in one of two shapes
//    chosen per group by what it costs to blend (palette_pays):
//    - a palette: the group's distinct joints (1 to kMaxPalette, in 8 bits), and for
//      each a weight for each of the 16 vertices (16 bits, most of them 0). The kernel
//      blends each of the 16 vertices' matrices one joint at a time from that joint's
//      broadcast entries, so a joint costs 12 FMAs for 16 vertices and no transposes.
//      Neighbouring vertices share their joints: the course's cat has 3.9 distinct
//      joints a group, and 99.7% of its vertices are in palettes. Its rest positions are
//      16 bits an axis within the group's own box (PaletteHeader: an error of at most
//      half a step, 1/131070 of the group's extent an axis), its rest normals snorm16
//      of the group's largest normal coordinate: normalized integers as engines ship
//      them (KHR_mesh_quantization's attribute types), with a box per group. A group
//      that would not survive this keeps slots (palette_holds in the builder): a vertex
//      weighing more than 1 on one joint once its weights there are added, or a box
//      that does not decode within normal floats (coordinates near FLT_MAX, an extent
//      so small that its step is subnormal).
//    - slots: as many influences a vertex as the group's vertex with the most non-zero
//      weights has (1 to 6): the joints in 8 bits, the weights in 16 bits, slot-major
//      (slot i of the 16 vertices together). A vertex with fewer influences has (joint
//      0, weight 0) in the rest. Rest positions and normals as floats. For groups whose
//      vertices spread over many joints.
//  - Weights as unorm16: w = q / 65535. Joints up to 256; weights non-negative, at
//    most 1. A vertex's quantized weights sum to round(65535 x its float sum): the
//    rounding left over goes to its largest weight, so weights summing to 1 still do
//    (its error is then at most its count of non-zero weights / 65535 in sum). In a
//    palette a vertex's weights on one joint are added before they are rounded.
//  - The course's cat reads 23.2 bytes a vertex instead of the float layout's 72.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace skinlab {

struct PackedSkin {
  static constexpr std::size_t kGroup = 16;
  static constexpr std::size_t kMaxJoints = 256;
  static constexpr std::size_t kMaxPalette = 16;
  static constexpr float kWeightScale = 65535.0f;  // unorm16

  // One 16-byte unit of a record (records are whole units, 16-byte aligned).
  struct alignas(16) Unit {
    std::uint8_t bytes[16];
  };

  // How a group's record holds its influences.
  struct GroupShape {
    std::uint8_t count = 1;  // palette: its joints (1 to kMaxPalette); slots: a vertex's (1 to 6)
    bool palette = false;
    bool operator==(const GroupShape&) const = default;
  };

  std::size_t vertex_count = 0;
  std::size_t joints_needed = 0;       // the largest joint index used, plus 1
  std::vector<GroupShape> shapes;      // per group
  std::vector<std::uint32_t> offsets;  // per group: where its record starts in data, in units
  std::vector<Unit> data;

  std::size_t group_count() const { return shapes.size(); }
  // Bytes one run reads from this skin (records, shapes and offsets).
  std::size_t bytes() const;

  // Slot records, in floats from the record's start: 48 floats of positions and 48 of
  // normals (x, y, z a vertex), then at kInfluencesAt the joints (16 bytes a slot) and
  // the weights (16 a slot, 16 bits).
  static constexpr std::size_t kNormalsAt = 3 * kGroup;
  static constexpr std::size_t kInfluencesAt = 6 * kGroup;
  // Palette records, in bytes: the header, the 16 x, 16 y and 16 z of the positions
  // (unorm16) and of the normals (snorm16), its joints in one unit, then per joint the
  // 16 vertices' weights.
  struct PaletteHeader {
    float origin[3];  // a position is origin + q step, axis by axis (one FMA)
    float step[3];
    float normal_step;  // a normal coordinate is q normal_step
    float unused;
  };
  static constexpr std::size_t kPalettePositionsAt = 32, kPaletteNormalsAt = 128, kPaletteJointsAt = 224,
                               kPaletteWeightsAt = 240;
  static constexpr std::size_t record_units(GroupShape shape) {
    return shape.palette ? kPaletteWeightsAt / 16 + 2 * std::size_t{shape.count}
                         : (24 * kGroup + 48 * std::size_t{shape.count}) / 16;
  }
};

// Whether a group of `slots` influences a vertex over `distinct` joints blends faster
// as a palette (at most kMaxPalette joints): a palette joint costs about 14 vector
// operations for the 16 vertices (12 FMAs, the weights' widening), a slot about 4 a
// vertex (its joint, its matrix, the weight, one FMA), and the slots' four-vertex
// transposes about 1.5 a vertex more than the palette's conversions: 14 distinct <=
// 64 slots + 24. On the course's cat bench skin measures this rule as fast as a
// palette wherever one fits, and 1.1 to 1.3 times a palette only up to 8 or 4 joints.
bool palette_pays(std::size_t distinct, std::size_t slots);

// The packed form of these inputs (normals: empty or one per position; joints and
// weights: kMaxInfluences per vertex), or an error that says why it cannot be
// packed: sizes that disagree, a joint index outside [0, kMaxJoints), a weight
// negative, above 1 or not finite, a position or normal not finite. The weights change
// to 16 bits, and in palettes the rest positions and normals too.
struct PackedSkinResult {
  PackedSkin skin;
  std::string error;  // empty: built
};
PackedSkinResult build_packed_skin(std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals,
                                   std::span<const std::int32_t> joints, std::span<const float> weights);

// Vertex v's (joint, weight) pairs as the packed skin stores them, the weights decoded
// as the kernels decode them (slots: every slot of its group, the padding as (joint 0,
// weight 0); palette: the joints on which it weighs more than 0), and its rest position
// and normal as the kernels decode them: for tests and the benchmark's accounting, not
// a hot path.
struct PackedVertex {
  std::int32_t joints[6];
  float weights[6];
  int pairs;    // listed above
  int blended;  // influences the kernel blends for it: its group's slots, or its palette's joints
  bool palette;
  glm::vec3 position, normal;
};
PackedVertex packed_vertex(const PackedSkin& skin, std::size_t v);

}  // namespace skinlab
