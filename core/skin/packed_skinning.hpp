#pragma once
// Linear blend skinning of a PackedSkin (packed_skin.hpp): the prepared input of
// FastSkinningJob's results (within the 16-bit weights' rounding: packed_skin.hpp),
// read once as a stream, blending each 16-vertex group's own number of influences
// rather than all six. The float jobs (FastSkinningJob, LinearBlendSkinningJob) stay
// the reference.
//  - With AVX-512 (chosen at run time, as FastSkinningJob): the 16 vertices' weights
//    widened to floats at once, four blended mat4s transposed so one FMA a column
//    transforms four vertices, the normals renormalized in registers (rsqrt14 and a
//    Newton step) and each group's 48 output floats stored as three 64-byte vectors.
//    With AVX2 + FMA: a vertex's mat4 as two 8-vectors, four normals renormalized
//    together. Elsewhere (or portable_only) a plain loop.
//  - Allocates nothing per call; the groups shared over a ThreadPool in chunks.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "core/skin/packed_skin.hpp"
#include "core/skin/thread_pool.hpp"

namespace skinlab {

struct PackedSkinningJob {
  const PackedSkin* skin = nullptr;
  std::span<const glm::mat4> skinning_matrices;  // affine: the bottom row is not read
  std::span<glm::vec3> positions;                // skin->vertex_count
  std::span<glm::vec3> normals;                  // skin->vertex_count, or empty for positions only
  ThreadPool* pool = nullptr;  // null: the calling thread only
  int max_threads = 0;         // at most this many of the pool's threads; 0: all of them
  bool portable_only = false;  // the plain loop even where AVX2 runs (tests, benchmark)

  static constexpr std::size_t kMinVerticesPerPart = 8192;

  // A skin, outputs sized like it, matrices for every joint it uses: O(1) (the
  // builder checked the joints).
  bool validate() const;
  // validate(), then the skinning; false (nothing written) when it fails.
  bool run() const;
};

}  // namespace skinlab
