#pragma once
// Optimized CPU linear blend skinning: the inputs and results of
// LinearBlendSkinningJob (linear_blend_skinning.hpp), within float rounding, several
// times faster.
//  - No branch per vertex: the influences are blended (a zero weight adds nothing) as
//    whole mat4s (one 16-wide AVX-512 vector, or two 8-wide AVX ones), so each
//    blended column comes out as a 4-vector ready to multiply a broadcast coordinate.
//    Sixteen vertices at a time blend only their leading influences up to the last
//    non-zero weight any of them has (the course's cat: 2.6 instead of 6), one branch
//    per sixteen (AVX-512: found with mask tests; AVX2 and portable: OR-folded vectors).
//  - Four vertices at a time: outputs leave as three 16-byte stores per array (with
//    AVX-512 a 32-byte and a 16-byte one), and the four normals are renormalized
//    together (with AVX: rsqrt and one Newton step; portable: one square root,
//    three divisions). With AVX-512 the four blended matrices are transposed so
//    one FMA a column transforms all four, and the normals are renormalized
//    sixteen at a time after each block of 64.
//  - The matrices are read from a 64-byte aligned copy (up to 256 of them), so no
//    matrix load straddles two cache lines.
//  - AVX-512, AVX2 + FMA or portable, chosen at run time, and the vertex range split over
//    a ThreadPool, as simd_dispatch.hpp says (SKINLAB_NO_V4, kMinVerticesPerPart); the
//    chunks are about eight a thread, of at least kMinVerticesPerPart / 2 vertices.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "core/skin/simd_dispatch.hpp"

namespace skinlab {

struct FastSkinningJob : SimdJob {  // pool, max_threads, portable_only
  std::span<const glm::vec3> rest_positions;
  std::span<const glm::vec3> rest_normals;       // empty (with normals) for positions only
  std::span<const std::int32_t> joints;          // kMaxInfluences per vertex
  std::span<const float> weights;                // kMaxInfluences per vertex, summing to 1
  std::span<const glm::mat4> skinning_matrices;  // affine: the bottom row is not read
  std::span<glm::vec3> positions;
  std::span<glm::vec3> normals;

  // Sizes agree and every joint index is inside skinning_matrices: O(vertices).
  // Joints do not change from frame to frame, so call it once per mesh.
  bool validate() const;
  // Checks the sizes only (O(1)); returns false and writes nothing when they
  // disagree. A joint index outside skinning_matrices (negative ones included)
  // reads the last matrix instead, never out of bounds: validate() is what
  // reports it. Allocates nothing.
  bool run() const;
  // The sizes part of validate().
  bool validate_sizes() const;
};

}  // namespace skinlab
