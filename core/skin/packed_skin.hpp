#pragma once
// A mesh's skinning inputs prepared once, offline, for PackedSkinningJob
// (packed_skinning.hpp): built from the rest positions, normals and six-influence
// weights by build_packed_skin, then read once per frame as one stream.
//  - Vertices in groups of kGroup = 16, each group one record: its rest positions
//    (16 x, y, z), rest normals (likewise), then its influences, as many per vertex as
//    the group's vertex with the most non-zero weights has (1 to 6): the joints in 8 bits,
//    the weights in 16 bits (unorm16: w = q / 65535), slot-major (slot i of the 16
//    vertices together). A vertex with fewer influences has (joint 0, weight 0) in the rest.
//  - The cat's vertices have two non-zero weights on average (2.6 a vertex with the
//    group's padding): the job blends those, not six, and reads about 32 bytes a vertex
//    instead of 72.
//  - Joints up to 256 (8 bits); weights non-negative, at most 1. A vertex's quantized
//    weights sum to round(65535 x its float sum): the rounding left over goes to its
//    largest weight, so weights summing to 1 still do (a vertex's error is then at most
//    its influence count / 65535 in sum over its weights: weight_error below).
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
  static constexpr float kWeightScale = 65535.0f;  // unorm16

  // One 16-byte unit of a record (records are whole units, 16-byte aligned).
  struct alignas(16) Unit {
    std::uint8_t bytes[16];
  };

  std::size_t vertex_count = 0;
  std::size_t joints_needed = 0;  // the largest joint index used, plus 1
  std::vector<std::uint8_t> influences;  // per group: its slots a vertex, 1 to 6
  std::vector<std::uint32_t> offsets;    // per group: where its record starts in data, in units
  std::vector<Unit> data;

  std::size_t group_count() const { return influences.size(); }
  // Bytes one run reads from this skin (records, influence counts and offsets).
  std::size_t bytes() const;

  // Record layout, in floats from the record's start: 48 positions, 48 normals; the joints
  // (16 a slot, bytes) and weights (16 a slot, 16 bits) after them.
  static constexpr std::size_t kNormalsAt = 3 * kGroup;
  static constexpr std::size_t kInfluencesAt = 6 * kGroup;
  static constexpr std::size_t record_units(std::size_t slots) { return (24 * kGroup + 48 * slots) / 16; }
};

// The packed form of these inputs (normals: empty or one per position; joints and
// weights: kMaxInfluences per vertex), or an error that says why it cannot be
// packed: sizes that disagree, a joint index outside [0, kMaxJoints), a weight
// negative, above 1 or not finite. Only the weights change (to 16 bits).
struct PackedSkinResult {
  PackedSkin skin;
  std::string error;  // empty: built
};
PackedSkinResult build_packed_skin(std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals,
                                   std::span<const std::int32_t> joints, std::span<const float> weights);

// Vertex v's (joint, weight) pairs as the packed skin stores them, the weights decoded
// (slots beyond the vertex's own: joint 0, weight 0), and its rest position and normal
// as stored: for tests and the benchmark's accounting, not a hot path.
struct PackedVertex {
  std::int32_t joints[6];
  float weights[6];
  int slots;  // of the vertex's group
  glm::vec3 position, normal;
};
PackedVertex packed_vertex(const PackedSkin& skin, std::size_t v);

}  // namespace skinlab
