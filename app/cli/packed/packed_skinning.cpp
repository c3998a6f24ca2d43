#include "app/cli/packed/packed_skinning.hpp"

#include "core/model/skin_weights.hpp"  // kMaxInfluences

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "core/skin/simd_targets.hpp"

namespace skinlab {

namespace {

constexpr std::size_t kGroup = PackedSkin::kGroup;
constexpr float kWeightUnit = 1.0f / PackedSkin::kWeightScale;

// What a group kernel reads and writes: its record, the (aligned) matrices, and 48
// output floats each (16 vertices; normals null for positions only).
struct Group {
  const float* record;
  const float* matrices;
  float* positions;
  float* normals;
};

const std::uint8_t* group_joints(const float* record) {
  return reinterpret_cast<const std::uint8_t*>(record + PackedSkin::kInfluencesAt);
}
const std::uint16_t* group_weights(const float* record, std::size_t slots) {
  return reinterpret_cast<const std::uint16_t*>(group_joints(record) + kGroup * slots);
}

// The plain loop: per vertex its slots blended into the top three rows, applied,
// the normal renormalized (the rest normal where it blends to length 0), as the
// reference does.
void group_portable(const Group& g, std::size_t slots) {
  const std::uint8_t* joints = group_joints(g.record);
  const std::uint16_t* weights = group_weights(g.record, slots);
  for (std::size_t k = 0; k < kGroup; ++k) {
    float m[12] = {};  // column-major, three rows
    for (std::size_t i = 0; i < slots; ++i) {
      const float w = static_cast<float>(weights[i * kGroup + k]) * kWeightUnit;
      const float* s = g.matrices + 16 * std::size_t{joints[i * kGroup + k]};
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) m[3 * c + r] += w * s[4 * c + r];
    }
    const float* rp = g.record + 3 * k;
    for (int r = 0; r < 3; ++r) g.positions[3 * k + r] = m[r] * rp[0] + m[3 + r] * rp[1] + m[6 + r] * rp[2] + m[9 + r];
    if (!g.normals) continue;
    const float* rn = g.record + PackedSkin::kNormalsAt + 3 * k;
    float n[3];
    for (int r = 0; r < 3; ++r) n[r] = m[r] * rn[0] + m[3 + r] * rn[1] + m[6 + r] * rn[2];
    const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int r = 0; r < 3; ++r) g.normals[3 * k + r] = length > 0.0f ? n[r] / length : rn[r];
  }
}

// A palette record's parts (packed_skin.hpp).
struct PaletteRecord {
  PackedSkin::PaletteHeader header;
  const std::uint16_t* positions;  // x, y, z: 16 each
  const std::int16_t* normals;
  const std::uint8_t* joints;
  const std::uint16_t* weights;  // 16 a joint
};
PaletteRecord palette_record(const float* record) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(record);
  PaletteRecord r;
  std::memcpy(&r.header, bytes, sizeof r.header);
  r.positions = reinterpret_cast<const std::uint16_t*>(bytes + PackedSkin::kPalettePositionsAt);
  r.normals = reinterpret_cast<const std::int16_t*>(bytes + PackedSkin::kPaletteNormalsAt);
  r.joints = bytes + PackedSkin::kPaletteJointsAt;
  r.weights = reinterpret_cast<const std::uint16_t*>(bytes + PackedSkin::kPaletteWeightsAt);
  return r;
}

// The plain loop for a palette: per vertex the palette's joints blended (those it
// weighs 0 on add nothing), applied and renormalized as group_portable does.
void palette_portable(const Group& g, std::size_t count) {
  const PaletteRecord pr = palette_record(g.record);
  const PackedSkin::PaletteHeader& h = pr.header;
  for (std::size_t k = 0; k < kGroup; ++k) {
    float m[12] = {};  // column-major, three rows
    for (std::size_t i = 0; i < count; ++i) {
      const float w = static_cast<float>(pr.weights[i * kGroup + k]) * kWeightUnit;
      const float* s = g.matrices + 16 * std::size_t{pr.joints[i]};
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) m[3 * c + r] += w * s[4 * c + r];
    }
    float rp[3], rn[3];
    for (std::size_t c = 0; c < 3; ++c) {  // decoded as packed_vertex decodes
      rp[c] = std::fma(static_cast<float>(pr.positions[kGroup * c + k]), h.step[c], h.origin[c]);
      rn[c] = static_cast<float>(pr.normals[kGroup * c + k]) * h.normal_step;
    }
    for (int r = 0; r < 3; ++r) g.positions[3 * k + r] = m[r] * rp[0] + m[3 + r] * rp[1] + m[6 + r] * rp[2] + m[9 + r];
    if (!g.normals) continue;
    float n[3];
    for (int r = 0; r < 3; ++r) n[r] = m[r] * rn[0] + m[3 + r] * rn[1] + m[6 + r] * rn[2];
    const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int r = 0; r < 3; ++r) g.normals[3 * k + r] = length > 0.0f ? n[r] / length : rn[r];
  }
}

// Groups ahead that the kernels prefetch (128 vertices: with palettes, measured a
// little faster than 4 or 16 groups).
constexpr std::size_t kPrefetchAhead = 8;

// The outputs of the last group, when it is not whole, go here first.
struct TailBuffers {
  alignas(64) float positions[3 * kGroup], normals[3 * kGroup];
};

// A run's groups: each group's record and outputs.
struct Range {
  const PackedSkin* skin;
  const float* matrices;
  float* positions;
  float* normals;  // null: positions only

  std::size_t vertices_in(std::size_t g) const { return std::min(kGroup, skin->vertex_count - g * kGroup); }
  // Group g's record into the cache, if g < end: the kernels read a record out of
  // order (influences first), which the hardware prefetchers do not follow (measured:
  // from memory, without this, a fifth of the speed the kernel has in cache).
  void prefetch(std::size_t g, std::size_t end) const {
    if (g >= end) return;
    const auto* record = reinterpret_cast<const char*>(&skin->data[skin->offsets[g]]);
    const std::size_t bytes = PackedSkin::record_units(skin->shapes[g]) * sizeof(PackedSkin::Unit);
#if SKINLAB_SIMD_X86
    // prefetcht0 in asm: GCC 12 drops __builtin_prefetch and _mm_prefetch here as dead code.
    for (std::size_t at = 0; at < bytes + 63; at += 64) asm volatile("prefetcht0 %0" : : "m"(record[at]));
#else
    for (std::size_t at = 0; at < bytes + 63; at += 64) __builtin_prefetch(record + at);
#endif
  }
  Group group(std::size_t g, TailBuffers& tail) const {
    const float* record = reinterpret_cast<const float*>(&skin->data[skin->offsets[g]]);
    if (vertices_in(g) < kGroup) return {record, matrices, tail.positions, normals ? tail.normals : nullptr};
    return {record, matrices, positions + 3 * kGroup * g, normals ? normals + 3 * kGroup * g : nullptr};
  }
  // The last group's vertices out of the tail buffers.
  void finish(std::size_t g, const TailBuffers& tail) const {
    const std::size_t count = vertices_in(g);
    if (count == kGroup) return;
    std::memcpy(positions + 3 * kGroup * g, tail.positions, 3 * count * sizeof(float));
    if (normals) std::memcpy(normals + 3 * kGroup * g, tail.normals, 3 * count * sizeof(float));
  }
};

#if SKINLAB_SIMD_X86

// Lane l of the result: output float 16 kPart + l of the group's 48, taken from the
// two vectors of four vertices (blocks x, y, z, -) it lies in: vertex f / 3 of the
// group is in vector f / 12, block (f % 12) / 3, lane f % 3.
template <int kPart>
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE __m512i packing_index() {
  alignas(64) std::int32_t idx[16];
  for (int l = 0; l < 16; ++l) {
    const int f = 16 * kPart + l;
    const int from = f / 12 - (16 * kPart) / 12;  // 0: the first vector, 1: the next
    idx[l] = 16 * from + 4 * ((f % 12) / 3) + f % 3;
  }
  return _mm512_load_si512(idx);
}

// Four vectors of four vertices (blocks x, y, z, -) as the 48 packed floats.
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE void store48(float* out, const __m512 (&v)[4]) {
  _mm512_storeu_ps(out, _mm512_permutex2var_ps(v[0], packing_index<0>(), v[1]));
  _mm512_storeu_ps(out + 16, _mm512_permutex2var_ps(v[1], packing_index<1>(), v[2]));
  _mm512_storeu_ps(out + 32, _mm512_permutex2var_ps(v[2], packing_index<2>(), v[3]));
}

// n / |n| for four normals (blocks x, y, z, -): rsqrt14 and a Newton step where the
// squared length is a normal float; exactly, or the rest normal for length 0, elsewhere.
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE __m512 normalized4(__m512 n, const float* rest) {
  const __m512 squares = _mm512_maskz_mul_ps(0x7777, n, n);
  const __m512 pairs = _mm512_add_ps(squares, _mm512_permute_ps(squares, _MM_SHUFFLE(2, 3, 0, 1)));
  const __m512 sum = _mm512_add_ps(pairs, _mm512_permute_ps(pairs, _MM_SHUFFLE(1, 0, 3, 2)));
  const __m512 r = _mm512_rsqrt14_ps(sum);
  const __m512 half = _mm512_set1_ps(0.5f);
  const __m512 inverse = _mm512_fmadd_ps(r, _mm512_fnmadd_ps(_mm512_mul_ps(_mm512_mul_ps(half, sum), r), r, half), r);
  const __mmask16 ok = _mm512_cmp_ps_mask(sum, _mm512_set1_ps(FLT_MIN), _CMP_GE_OQ) &
                       _mm512_cmp_ps_mask(sum, _mm512_set1_ps(FLT_MAX), _CMP_LE_OQ);
  __m512 unit = _mm512_mul_ps(n, inverse);
  if (ok == 0xffff) return unit;
  const __mmask16 positive = _mm512_cmp_ps_mask(sum, _mm512_setzero_ps(), _CMP_GT_OQ) & ~ok;
  unit = _mm512_mask_div_ps(unit, positive, n, _mm512_sqrt_ps(sum));
  const __m512 rest_blocks = _mm512_maskz_expandloadu_ps(0x7777, rest);  // x, y, z, 0 a vertex
  return _mm512_mask_mov_ps(unit, static_cast<__mmask16>(~(ok | positive)), rest_blocks);
}

// Sixteen vertices, kSlots influences each: the weights widened to floats sixteen at
// a time; per four vertices the blended mat4s (one FMA an influence) transposed by
// 128-bit blocks so that c_j holds column j of each, one FMA a column for all four.
template <int kSlots>
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE void group_v4(const Group& g) {
  const std::uint8_t* joints = group_joints(g.record);
  const std::uint16_t* bits = group_weights(g.record, kSlots);
  alignas(64) float weights[kSlots][kGroup];
  for (int i = 0; i < kSlots; ++i) {
    const __m256i q = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(bits + kGroup * i));
    _mm512_store_ps(weights[i],
                    _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepu16_epi32(q)), _mm512_set1_ps(kWeightUnit)));
  }
  __m512 p[4], n[4];
  for (int s = 0; s < 4; ++s) {
    __m512 m[4];
    for (int q = 0; q < 4; ++q) {
      const int v = 4 * s + q;
      m[q] = _mm512_mul_ps(_mm512_load_ps(g.matrices + 16 * std::size_t{joints[v]}), _mm512_set1_ps(weights[0][v]));
    }
    for (int i = 1; i < kSlots; ++i)
      for (int q = 0; q < 4; ++q) {
        const int v = 4 * s + q;
        m[q] = _mm512_fmadd_ps(_mm512_load_ps(g.matrices + 16 * std::size_t{joints[kGroup * i + v]}),
                               _mm512_set1_ps(weights[i][v]), m[q]);
      }
    const __m512 t0 = _mm512_shuffle_f32x4(m[0], m[1], 0x44), t1 = _mm512_shuffle_f32x4(m[0], m[1], 0xee);
    const __m512 t2 = _mm512_shuffle_f32x4(m[2], m[3], 0x44), t3 = _mm512_shuffle_f32x4(m[2], m[3], 0xee);
    const __m512 c0 = _mm512_shuffle_f32x4(t0, t2, 0x88), c1 = _mm512_shuffle_f32x4(t0, t2, 0xdd);
    const __m512 c2 = _mm512_shuffle_f32x4(t1, t3, 0x88), c3 = _mm512_shuffle_f32x4(t1, t3, 0xdd);
    const __m512i x = _mm512_set_epi32(9, 9, 9, 9, 6, 6, 6, 6, 3, 3, 3, 3, 0, 0, 0, 0);
    const __m512i y = _mm512_add_epi32(x, _mm512_set1_epi32(1)), z = _mm512_add_epi32(x, _mm512_set1_epi32(2));
    const __m512 rp = _mm512_maskz_loadu_ps(0x0fff, g.record + 12 * s);
    p[s] = _mm512_fmadd_ps(
        c2, _mm512_permutexvar_ps(z, rp),
        _mm512_fmadd_ps(c1, _mm512_permutexvar_ps(y, rp), _mm512_fmadd_ps(c0, _mm512_permutexvar_ps(x, rp), c3)));
    if (!g.normals) continue;
    const float* rest = g.record + PackedSkin::kNormalsAt + 12 * s;
    const __m512 rn = _mm512_maskz_loadu_ps(0x0fff, rest);
    const __m512 blended = _mm512_fmadd_ps(
        c2, _mm512_permutexvar_ps(z, rn),
        _mm512_fmadd_ps(c1, _mm512_permutexvar_ps(y, rn), _mm512_mul_ps(c0, _mm512_permutexvar_ps(x, rn))));
    n[s] = normalized4(blended, rest);
  }
  store48(g.positions, p);
  if (g.normals) store48(g.normals, n);
}

// Lane l of output vector kPart (of three) for 16 vertices held as x, y, z vectors:
// float f = 16 kPart + l is coordinate f % 3 of vertex f / 3. The index takes x (0-15)
// or y (16-31) by permutex2var; the lanes of z are the mask's.
template <int kPart>
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE __m512i interleave_index() {
  alignas(64) std::int32_t idx[16];
  for (int l = 0; l < 16; ++l) {
    const int f = 16 * kPart + l;
    idx[l] = (f % 3 == 1 ? 16 : 0) + f / 3;
  }
  return _mm512_load_si512(idx);
}
template <int kPart>
constexpr __mmask16 z_lanes() {
  unsigned mask = 0;
  for (int l = 0; l < 16; ++l) mask |= (16 * kPart + l) % 3 == 2 ? 1u << l : 0u;
  return static_cast<__mmask16>(mask);
}

// 16 vertices' x, y, z as the 48 floats x, y, z a vertex.
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE void store_interleaved(float* out, __m512 x, __m512 y, __m512 z) {
  const __m512 a = _mm512_permutex2var_ps(x, interleave_index<0>(), y);
  const __m512 b = _mm512_permutex2var_ps(x, interleave_index<1>(), y);
  const __m512 c = _mm512_permutex2var_ps(x, interleave_index<2>(), y);
  _mm512_storeu_ps(out, _mm512_mask_permutexvar_ps(a, z_lanes<0>(), interleave_index<0>(), z));
  _mm512_storeu_ps(out + 16, _mm512_mask_permutexvar_ps(b, z_lanes<1>(), interleave_index<1>(), z));
  _mm512_storeu_ps(out + 32, _mm512_mask_permutexvar_ps(c, z_lanes<2>(), interleave_index<2>(), z));
}

// One palette joint's 16 weights, decoded.
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE __m512 palette_weights(const std::uint16_t* bits) {
  const __m256i q = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(bits));
  return _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepu16_epi32(q)), _mm512_set1_ps(kWeightUnit));
}

// Coordinate c of a palette's 16 rest positions, or normals, decoded as packed_vertex does.
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE __m512 decoded_position(const std::uint16_t* codes,
                                                                const PackedSkin::PaletteHeader& h, int c) {
  const __m256i q = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(codes + kGroup * static_cast<std::size_t>(c)));
  return _mm512_fmadd_ps(_mm512_cvtepi32_ps(_mm512_cvtepu16_epi32(q)), _mm512_set1_ps(h.step[c]),
                         _mm512_set1_ps(h.origin[c]));
}
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE __m512 decoded_normal(const std::int16_t* codes,
                                                              const PackedSkin::PaletteHeader& h, int c) {
  const __m256i q = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(codes + kGroup * static_cast<std::size_t>(c)));
  return _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepi16_epi32(q)), _mm512_set1_ps(h.normal_step));
}

// A palette's 16 vertices: the 12 entries of their blended matrices as 16-lane vectors,
// one FMA an entry a joint (its entry broadcast), then x, y, z at once.
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE void palette_v4(const Group& g, std::size_t count) {
  const PaletteRecord pr = palette_record(g.record);
  const PackedSkin::PaletteHeader& h = pr.header;
  const std::uint8_t* joints = pr.joints;
  const std::uint16_t* bits = pr.weights;
  __m512 m[12];  // column c, row r at 3 c + r
  {
    const __m512 w = palette_weights(bits);
    const float* s = g.matrices + 16 * std::size_t{joints[0]};
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) m[3 * c + r] = _mm512_mul_ps(w, _mm512_set1_ps(s[4 * c + r]));
  }
  for (std::size_t i = 1; i < count; ++i) {
    const __m512 w = palette_weights(bits + kGroup * i);
    const float* s = g.matrices + 16 * std::size_t{joints[i]};
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) m[3 * c + r] = _mm512_fmadd_ps(w, _mm512_set1_ps(s[4 * c + r]), m[3 * c + r]);
  }
  const __m512 x = decoded_position(pr.positions, h, 0), y = decoded_position(pr.positions, h, 1),
               z = decoded_position(pr.positions, h, 2);
  __m512 p[3];
  for (int r = 0; r < 3; ++r)
    p[r] = _mm512_fmadd_ps(m[6 + r], z, _mm512_fmadd_ps(m[3 + r], y, _mm512_fmadd_ps(m[r], x, m[9 + r])));
  store_interleaved(g.positions, p[0], p[1], p[2]);
  if (!g.normals) return;
  const __m512 nx = decoded_normal(pr.normals, h, 0), ny = decoded_normal(pr.normals, h, 1),
               nz = decoded_normal(pr.normals, h, 2);
  __m512 n[3];
  for (int r = 0; r < 3; ++r)
    n[r] = _mm512_fmadd_ps(m[6 + r], nz, _mm512_fmadd_ps(m[3 + r], ny, _mm512_mul_ps(m[r], nx)));
  // 1 / |n|: rsqrt14 and a Newton step where the squared length is a normal float;
  // exactly elsewhere, and the rest normal for length 0 (as normalized4).
  const __m512 sum = _mm512_fmadd_ps(n[2], n[2], _mm512_fmadd_ps(n[1], n[1], _mm512_mul_ps(n[0], n[0])));
  const __m512 r = _mm512_rsqrt14_ps(sum), half = _mm512_set1_ps(0.5f);
  const __m512 inverse = _mm512_fmadd_ps(r, _mm512_fnmadd_ps(_mm512_mul_ps(_mm512_mul_ps(half, sum), r), r, half), r);
  const __mmask16 ok = _mm512_cmp_ps_mask(sum, _mm512_set1_ps(FLT_MIN), _CMP_GE_OQ) &
                       _mm512_cmp_ps_mask(sum, _mm512_set1_ps(FLT_MAX), _CMP_LE_OQ);
  if (ok == 0xffff) {
    store_interleaved(g.normals, _mm512_mul_ps(n[0], inverse), _mm512_mul_ps(n[1], inverse),
                      _mm512_mul_ps(n[2], inverse));
    return;
  }
  const __mmask16 positive = _mm512_cmp_ps_mask(sum, _mm512_setzero_ps(), _CMP_GT_OQ) & ~ok;
  const __m512 length = _mm512_sqrt_ps(sum);
  __m512 u[3] = {nx, ny, nz};  // the rest normal where neither
  for (int c = 0; c < 3; ++c) {
    u[c] = _mm512_mask_mul_ps(u[c], ok, n[c], inverse);
    u[c] = _mm512_mask_div_ps(u[c], positive, n[c], length);
  }
  store_interleaved(g.normals, u[0], u[1], u[2]);
}

// Four normals (one a vector) divided by their lengths, stored at stride 3 (each
// 16-byte store's last float is overwritten by the next, `out` has one float more):
// rsqrt and a Newton step where the squared length is a normal float, exactly (the
// rest normal for length 0) elsewhere.
SKINLAB_TARGET_V3 SKINLAB_ALWAYS_INLINE void store_normalized4(const __m128 (&n)[4], const float* rest, float* out) {
  __m128 x = n[0], y = n[1], z = n[2], w = n[3];
  _MM_TRANSPOSE4_PS(x, y, z, w);
  const __m128 sum = _mm_fmadd_ps(z, z, _mm_fmadd_ps(y, y, _mm_mul_ps(x, x)));
  const __m128 r = _mm_rsqrt_ps(sum), half = _mm_set1_ps(0.5f);
  const __m128 inverse = _mm_fmadd_ps(r, _mm_fnmadd_ps(_mm_mul_ps(_mm_mul_ps(half, sum), r), r, half), r);
  x = _mm_mul_ps(x, inverse), y = _mm_mul_ps(y, inverse), z = _mm_mul_ps(z, inverse);
  _MM_TRANSPOSE4_PS(x, y, z, w);
  const __m128 unit[4] = {x, y, z, w};
  const int ok =
      _mm_movemask_ps(_mm_and_ps(_mm_cmpge_ps(sum, _mm_set1_ps(FLT_MIN)), _mm_cmple_ps(sum, _mm_set1_ps(FLT_MAX))));
  for (int q = 0; q < 4; ++q) {
    if (ok & (1 << q)) {
      _mm_storeu_ps(out + 3 * q, unit[q]);
      continue;
    }
    alignas(16) float blended[4];
    _mm_store_ps(blended, n[q]);
    const float length = std::sqrt(blended[0] * blended[0] + blended[1] * blended[1] + blended[2] * blended[2]);
    for (int c = 0; c < 3; ++c) out[3 * q + c] = length > 0.0f ? blended[c] / length : rest[3 * q + c];
  }
}

// Sixteen vertices, kSlots influences each: a vertex's mat4 blended as two 8-vectors,
// each column then times a broadcast coordinate; outputs through stack buffers.
template <int kSlots>
SKINLAB_TARGET_V3 SKINLAB_ALWAYS_INLINE void group_v3(const Group& g) {
  const std::uint8_t* joints = group_joints(g.record);
  const std::uint16_t* bits = group_weights(g.record, kSlots);
  alignas(32) float weights[kSlots][kGroup];
  for (int i = 0; i < kSlots; ++i)
    for (int h = 0; h < 2; ++h) {
      const __m128i q = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bits + kGroup * i + 8 * h));
      _mm256_store_ps(weights[i] + 8 * h,
                      _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(q)), _mm256_set1_ps(kWeightUnit)));
    }
  alignas(16) float positions[3 * kGroup + 4], normals[3 * kGroup + 4];
  const float* rest_normals = g.record + PackedSkin::kNormalsAt;
  for (int s = 0; s < 4; ++s) {
    __m128 n[4];
    for (int q = 0; q < 4; ++q) {
      const int v = 4 * s + q;
      const float* m0 = g.matrices + 16 * std::size_t{joints[v]};
      __m256 c01 = _mm256_mul_ps(_mm256_load_ps(m0), _mm256_set1_ps(weights[0][v]));
      __m256 c23 = _mm256_mul_ps(_mm256_load_ps(m0 + 8), _mm256_set1_ps(weights[0][v]));
      for (int i = 1; i < kSlots; ++i) {
        const float* m = g.matrices + 16 * std::size_t{joints[kGroup * i + v]};
        c01 = _mm256_fmadd_ps(_mm256_load_ps(m), _mm256_set1_ps(weights[i][v]), c01);
        c23 = _mm256_fmadd_ps(_mm256_load_ps(m + 8), _mm256_set1_ps(weights[i][v]), c23);
      }
      const __m128 c0 = _mm256_castps256_ps128(c01), c1 = _mm256_extractf128_ps(c01, 1);
      const __m128 c2 = _mm256_castps256_ps128(c23), c3 = _mm256_extractf128_ps(c23, 1);
      const float* rp = g.record + 3 * v;
      _mm_storeu_ps(positions + 3 * v,
                    _mm_fmadd_ps(c2, _mm_set1_ps(rp[2]),
                                 _mm_fmadd_ps(c1, _mm_set1_ps(rp[1]), _mm_fmadd_ps(c0, _mm_set1_ps(rp[0]), c3))));
      const float* rn = rest_normals + 3 * v;
      n[q] = _mm_fmadd_ps(c2, _mm_set1_ps(rn[2]),
                          _mm_fmadd_ps(c1, _mm_set1_ps(rn[1]), _mm_mul_ps(c0, _mm_set1_ps(rn[0]))));
    }
    if (g.normals) store_normalized4(n, rest_normals + 12 * s, normals + 12 * s);
  }
  std::memcpy(g.positions, positions, 3 * kGroup * sizeof(float));
  if (g.normals) std::memcpy(g.normals, normals, 3 * kGroup * sizeof(float));
}

// Eight vertices' x, y, z (an 8-vector each) as the 24 floats x, y, z a vertex: per
// 128-bit lane four (x, y, z, 0), stored 12 bytes apart (each store's last float is
// overwritten by the next; `out` has room for one float more).
SKINLAB_TARGET_V3 SKINLAB_ALWAYS_INLINE void store_interleaved8(float* out, __m256 x, __m256 y, __m256 z) {
  const __m256 zero = _mm256_setzero_ps();
  const __m256 xy_lo = _mm256_unpacklo_ps(x, y), xy_hi = _mm256_unpackhi_ps(x, y);      // x0 y0 x1 y1, x2 y2 x3 y3
  const __m256 z_lo = _mm256_unpacklo_ps(z, zero), z_hi = _mm256_unpackhi_ps(z, zero);  // z0 0 z1 0, z2 0 z3 0
  const __m256 v[4] = {
      _mm256_shuffle_ps(xy_lo, z_lo, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(xy_lo, z_lo, _MM_SHUFFLE(3, 2, 3, 2)),
      _mm256_shuffle_ps(xy_hi, z_hi, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(xy_hi, z_hi, _MM_SHUFFLE(3, 2, 3, 2))};
  for (int q = 0; q < 4; ++q) _mm_storeu_ps(out + 3 * q, _mm256_castps256_ps128(v[q]));
  for (int q = 0; q < 4; ++q) _mm_storeu_ps(out + 12 + 3 * q, _mm256_extractf128_ps(v[q], 1));
}

// A palette's 16 vertices as two halves of eight, as palette_v4 (with AVX2 the
// broadcasts take a load each); outputs through stack buffers.
SKINLAB_TARGET_V3 SKINLAB_ALWAYS_INLINE void palette_v3(const Group& g, std::size_t count) {
  const PaletteRecord pr = palette_record(g.record);
  const PackedSkin::PaletteHeader& h = pr.header;
  alignas(32) float positions[3 * kGroup + 4], normals[3 * kGroup + 4];
  for (std::size_t first = 0; first < kGroup; first += 8) {
    __m256 m[12];
    for (__m256& e : m) e = _mm256_setzero_ps();
    for (std::size_t i = 0; i < count; ++i) {
      const __m128i q = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pr.weights + kGroup * i + first));
      const __m256 w = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(q)), _mm256_set1_ps(kWeightUnit));
      const float* s = g.matrices + 16 * std::size_t{pr.joints[i]};
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) m[3 * c + r] = _mm256_fmadd_ps(w, _mm256_broadcast_ss(s + 4 * c + r), m[3 * c + r]);
    }
    __m256 rp[3], rn[3];
    for (std::size_t c = 0; c < 3; ++c) {  // decoded as packed_vertex decodes
      const __m128i pq = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pr.positions + kGroup * c + first));
      const __m128i nq = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pr.normals + kGroup * c + first));
      rp[c] = _mm256_fmadd_ps(_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(pq)), _mm256_set1_ps(h.step[c]),
                              _mm256_set1_ps(h.origin[c]));
      rn[c] = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(nq)), _mm256_set1_ps(h.normal_step));
    }
    __m256 p[3], n[3];
    for (int r = 0; r < 3; ++r) {
      p[r] = _mm256_fmadd_ps(m[6 + r], rp[2], _mm256_fmadd_ps(m[3 + r], rp[1], _mm256_fmadd_ps(m[r], rp[0], m[9 + r])));
      n[r] = _mm256_fmadd_ps(m[6 + r], rn[2], _mm256_fmadd_ps(m[3 + r], rn[1], _mm256_mul_ps(m[r], rn[0])));
    }
    store_interleaved8(positions + 3 * first, p[0], p[1], p[2]);
    if (!g.normals) continue;
    const __m256 sum = _mm256_fmadd_ps(n[2], n[2], _mm256_fmadd_ps(n[1], n[1], _mm256_mul_ps(n[0], n[0])));
    const __m256 r = _mm256_rsqrt_ps(sum), half = _mm256_set1_ps(0.5f);
    const __m256 inverse = _mm256_fmadd_ps(r, _mm256_fnmadd_ps(_mm256_mul_ps(_mm256_mul_ps(half, sum), r), r, half), r);
    __m256 unit[3] = {_mm256_mul_ps(n[0], inverse), _mm256_mul_ps(n[1], inverse), _mm256_mul_ps(n[2], inverse)};
    const int ok = _mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(sum, _mm256_set1_ps(FLT_MIN), _CMP_GE_OQ),
                                                    _mm256_cmp_ps(sum, _mm256_set1_ps(FLT_MAX), _CMP_LE_OQ)));
    if (ok != 0xff) {  // exactly, or the rest normal for length 0, lane by lane
      alignas(32) float blended[3][8], fixed[3][8], rest[3][8];
      for (int c = 0; c < 3; ++c)
        _mm256_store_ps(blended[c], n[c]), _mm256_store_ps(fixed[c], unit[c]), _mm256_store_ps(rest[c], rn[c]);
      for (int l = 0; l < 8; ++l) {
        if (ok & (1 << l)) continue;
        const float length =
            std::sqrt(blended[0][l] * blended[0][l] + blended[1][l] * blended[1][l] + blended[2][l] * blended[2][l]);
        for (int c = 0; c < 3; ++c) fixed[c][l] = length > 0.0f ? blended[c][l] / length : rest[c][l];
      }
      for (int c = 0; c < 3; ++c) unit[c] = _mm256_load_ps(fixed[c]);
    }
    store_interleaved8(normals + 3 * first, unit[0], unit[1], unit[2]);
  }
  std::memcpy(g.positions, positions, 3 * kGroup * sizeof(float));
  if (g.normals) std::memcpy(g.normals, normals, 3 * kGroup * sizeof(float));
}

// The AVX-512 and AVX2 kernels' pieces for skin_groups, each marked with its level's
// target and not always inlined (simd_targets.hpp says why).
struct V4 {
  SKINLAB_TARGET_V4 static void palette(const Group& g, std::size_t count) { palette_v4(g, count); }
  template <int kSlots>
  SKINLAB_TARGET_V4 static void slots(const Group& g) {
    group_v4<kSlots>(g);
  }
};
struct V3 {
  SKINLAB_TARGET_V3 static void palette(const Group& g, std::size_t count) { palette_v3(g, count); }
  template <int kSlots>
  SKINLAB_TARGET_V3 static void slots(const Group& g) {
    group_v3<kSlots>(g);
  }
};
#endif

// The plain loops' pieces for skin_groups.
struct Portable {
  static void palette(const Group& g, std::size_t count) { palette_portable(g, count); }
  template <int kSlots>
  static void slots(const Group& g) {
    group_portable(g, kSlots);
  }
};

// Groups [begin, end) by one level's pieces (V4, V3 or Portable): each group's record
// prefetched kPrefetchAhead groups ahead, then blended as a palette or by its number of
// slots, the last group's outputs through the tail buffers.
template <class Level>
SKINLAB_ALWAYS_INLINE void skin_groups(const Range& r, std::size_t begin, std::size_t end) {
  TailBuffers tail;
  for (std::size_t g = begin; g < end; ++g) {
    r.prefetch(g + kPrefetchAhead, end);
    const Group group = r.group(g, tail);
    const PackedSkin::GroupShape shape = r.skin->shapes[g];
    if (shape.palette) {
      Level::palette(group, shape.count);
      r.finish(g, tail);
      continue;
    }
    static_assert(kMaxInfluences == 6, "a case per influence count, 1 to kMaxInfluences");
    switch (shape.count) {
      case 1: Level::template slots<1>(group); break;
      case 2: Level::template slots<2>(group); break;
      case 3: Level::template slots<3>(group); break;
      case 4: Level::template slots<4>(group); break;
      case 5: Level::template slots<5>(group); break;
      default: Level::template slots<6>(group); break;
    }
    r.finish(g, tail);
  }
}

// The three builds of the kernel (simd_dispatch.hpp).
using Kernel = void (*)(const Range& r, std::size_t begin, std::size_t end);

void skin_portable(const Range& r, std::size_t begin, std::size_t end) { skin_groups<Portable>(r, begin, end); }

#if SKINLAB_SIMD_X86
SKINLAB_TARGET_V4 SKINLAB_FLATTEN void skin_v4(const Range& r, std::size_t begin, std::size_t end) {
  skin_groups<V4>(r, begin, end);
}
SKINLAB_TARGET_V3 SKINLAB_FLATTEN void skin_v3(const Range& r, std::size_t begin, std::size_t end) {
  skin_groups<V3>(r, begin, end);
}
#endif

Kernel choose_kernel(const SimdJob& job) {
#if SKINLAB_SIMD_X86
  return job.chosen(skin_v4, skin_v3, skin_portable);
#else
  (void)job;
  return skin_portable;
#endif
}

}  // namespace

bool PackedSkinningJob::validate() const {
  if (!skin) return false;
  const std::size_t n = skin->vertex_count;
  if (positions.size() != n || !(normals.empty() || normals.size() == n)) return false;
  return n == 0 || skinning_matrices.size() >= skin->joints_needed;
}

bool PackedSkinningJob::run() const {
  if (!validate()) return false;
  const std::size_t n = skin->vertex_count;
  if (n == 0) return true;
  // Each matrix loaded whole (64 bytes) from a cache-line aligned copy: at most 256
  // joints (8-bit indices), 16 KB.
  alignas(64) float matrices[PackedSkin::kMaxJoints * 16];
  std::memcpy(matrices, &skinning_matrices[0][0][0], skin->joints_needed * sizeof(glm::mat4));
  const Range range{skin, matrices, &positions[0].x, normals.empty() ? nullptr : &normals[0].x};
  const Kernel kernel = choose_kernel(*this);
  const std::size_t groups = skin->group_count();
  // About eight chunks a thread, at least 256 groups (4096 vertices).
  const auto chunk = [groups](std::size_t parts) { return std::max<std::size_t>(256, groups / (8 * parts)); };
  split(n, groups, chunk, [&](std::size_t begin, std::size_t end) { kernel(range, begin, end); });
  return true;
}

}  // namespace skinlab
