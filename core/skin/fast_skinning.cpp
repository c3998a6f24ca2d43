#include "core/skin/fast_skinning.hpp"

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "core/model/skin_weights.hpp"
#include "core/skin/simd_targets.hpp"  // on x86-64 immintrin.h, for used_slots16
#include "core/skin/skinning_spans.hpp"

namespace skinlab {

namespace {

// GCC/Clang vector extensions: one source that compiles to SSE, AVX or any other
// target's vectors. Loads and stores go through memcpy (unaligned, no aliasing issue).
typedef float v4 __attribute__((vector_size(16)));
typedef float v8 __attribute__((vector_size(32)));
typedef float v16 __attribute__((vector_size(64)));
typedef std::uint32_t v4u __attribute__((vector_size(16)));
typedef std::uint32_t v16u __attribute__((vector_size(64)));
// The helpers taking and returning v8 or v16 are always inlined: no call passes one, so
// GCC's note that the AVX calling convention differs without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

SKINLAB_ALWAYS_INLINE v4 load4(const float* p) {
  v4 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
SKINLAB_ALWAYS_INLINE v8 load8(const float* p) {
  v8 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
SKINLAB_ALWAYS_INLINE v16 load16(const float* p) {
  v16 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
SKINLAB_ALWAYS_INLINE void store4(float* p, v4 x) { std::memcpy(p, &x, sizeof x); }

// The blend accumulates the top three rows of a column-major mat4 (16 floats, the
// fourth row unused) in whatever vectors the target has: Wide16 is one 16-vector (one
// AVX-512 register: one FMA an influence; its own loop, skin_range_in_blocks), Wide8
// two 8-vectors (AVX), Split4 four 4-vectors (targets without AVX, where GCC would
// take an 8-vector apart through the stack). kApproxRsqrt: renormalize the normals
// with rsqrt and a Newton step.
struct Wide16 {
  v16 x;
  static SKINLAB_ALWAYS_INLINE Wide16 load(const float* p) { return {load16(p)}; }
  SKINLAB_ALWAYS_INLINE Wide16 operator*(float w) const { return {x * w}; }
  SKINLAB_ALWAYS_INLINE void add_scaled(float w, const Wide16& m) { x += w * m.x; }
};

struct Wide8 {
  v8 c01, c23;
  static constexpr bool kApproxRsqrt = true;
  static SKINLAB_ALWAYS_INLINE Wide8 load(const float* p) { return {load8(p), load8(p + 8)}; }
  SKINLAB_ALWAYS_INLINE Wide8 operator*(float w) const { return {c01 * w, c23 * w}; }
  SKINLAB_ALWAYS_INLINE void add_scaled(float w, const Wide8& m) {
    c01 += w * m.c01;
    c23 += w * m.c23;
  }
  template <int kC>
  SKINLAB_ALWAYS_INLINE v4 col() const {
    const v8 h = kC < 2 ? c01 : c23;
    return __builtin_shufflevector(h, h, 4 * (kC % 2), 4 * (kC % 2) + 1, 4 * (kC % 2) + 2, 4 * (kC % 2) + 3);
  }
};

struct Split4 {
  v4 c[4];
  static constexpr bool kApproxRsqrt = false;
  static SKINLAB_ALWAYS_INLINE Split4 load(const float* p) {
    return {{load4(p), load4(p + 4), load4(p + 8), load4(p + 12)}};
  }
  SKINLAB_ALWAYS_INLINE Split4 operator*(float w) const { return {{c[0] * w, c[1] * w, c[2] * w, c[3] * w}}; }
  SKINLAB_ALWAYS_INLINE void add_scaled(float w, const Split4& m) {
    for (int k = 0; k < 4; ++k) c[k] += w * m.c[k];
  }
  template <int kC>
  SKINLAB_ALWAYS_INLINE v4 col() const {
    return c[kC];
  }
};

SKINLAB_ALWAYS_INLINE v4 sqrt4(v4 x) {
#if defined(__SSE__)
  return reinterpret_cast<v4>(_mm_sqrt_ps(reinterpret_cast<__m128>(x)));
#else
  for (int i = 0; i < 4; ++i) x[i] = std::sqrt(x[i]);
  return x;
#endif
}

// 1 / sqrt(x) to 12 bits (x86), or exactly.
SKINLAB_ALWAYS_INLINE v4 rsqrt_estimate4(v4 x) {
#if defined(__SSE__)
  return reinterpret_cast<v4>(_mm_rsqrt_ps(reinterpret_cast<__m128>(x)));
#else
  return 1.0f / sqrt4(x);
#endif
}

// One Newton step on an estimate r of 1 / sqrt(x): r + r (1 - x r^2) / 2, the
// correction small enough that its own rounding hardly counts.
template <class V>
SKINLAB_ALWAYS_INLINE V refine_rsqrt(V x, V r) {
  return r + r * (0.5f - (0.5f * x * r) * r);
}

// 1 / sqrt(x) to a few ulp: the estimate (12 bits) and one Newton step, far cheaper
// than a square root and a division. Only for normal floats 0 < x < inf.
SKINLAB_ALWAYS_INLINE v4 rsqrt4(v4 x) {
#if defined(__SSE__)
  return refine_rsqrt(x, rsqrt_estimate4(x));
#else
  return 1.0f / sqrt4(x);
#endif
}

template <class Mask>
SKINLAB_ALWAYS_INLINE bool all_true(Mask m) {
#if defined(__SSE__)
  return _mm_movemask_ps(reinterpret_cast<__m128>(m)) == 0xf;
#else
  return m[0] && m[1] && m[2] && m[3];
#endif
}

// The job's arrays as flat floats: 3 per vec3, 16 per mat4 (column-major).
struct Arrays {
  const float* rest_positions;
  const float* rest_normals;
  const std::int32_t* joints;
  const float* weights;
  const float* matrices;
  std::uint32_t last_joint;
  float* positions;
  float* normals;
};

SKINLAB_ALWAYS_INLINE std::uint32_t largest_lane(v4u x) { return std::max(std::max(x[0], x[1]), std::max(x[2], x[3])); }
SKINLAB_ALWAYS_INLINE std::uint32_t largest_lane(v16u x) {
  const v16u h8 = __builtin_shufflevector(x, x, 8, 9, 10, 11, 12, 13, 14, 15, 0, 1, 2, 3, 4, 5, 6, 7);
  x = h8 > x ? h8 : x;
  const v16u h4 = __builtin_shufflevector(x, x, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3);
  x = h4 > x ? h4 : x;
  return largest_lane(v4u{x[0], x[1], x[2], x[3]});
}

// Whether the joint indices of vertices v .. v+3 (U = v4u) or v .. v+15 (v16u) are
// all inside the matrices (as unsigned numbers, so negative ones are not): one
// vector check for the batch, cheaper than clamping each index.
template <class U>
SKINLAB_ALWAYS_INLINE bool joints_in_range(const Arrays& a, std::size_t v) {
  constexpr int kLanes = sizeof(U) / sizeof(std::uint32_t);
  const std::int32_t* j = a.joints + v * kMaxInfluences;
  U largest;
  std::memcpy(&largest, j, sizeof largest);
  for (int k = kLanes; k < kLanes * kMaxInfluences; k += kLanes) {
    U x;
    std::memcpy(&x, j + k, sizeof x);
    largest = x > largest ? x : largest;
  }
  return largest_lane(largest) <= a.last_joint;
}

// sum_i w_i S_{j_i}, all six influences, in order (as the reference sums them:
// summing in another order costs the normals of short blends a few more bits).
// kClamp: an index outside the matrices reads the last one (the batch failed
// joints_in_range); otherwise the indices are used as they are.
// kSlots: only the first kSlots influences, the others known to weigh 0 (used_slots16).
template <class Matrix, bool kClamp, int kSlots = kMaxInfluences>
SKINLAB_ALWAYS_INLINE Matrix blend(const Arrays& a, std::size_t v) {
  const std::int32_t* j = a.joints + v * kMaxInfluences;
  const float* w = a.weights + v * kMaxInfluences;
  // Returns a pointer, not a vector: a lambda is not always inlined, and a vector
  // returned through a call would cross the generic calling convention.
  const auto matrix = [&](int i) {
    const auto joint = static_cast<std::uint32_t>(j[i]);
    return a.matrices + 16 * std::size_t{kClamp ? std::min(joint, a.last_joint) : joint};
  };
  Matrix sum = Matrix::load(matrix(0)) * w[0];
  for (int i = 1; i < kSlots; ++i) sum.add_scaled(w[i], Matrix::load(matrix(i)));
  return sum;
}

// The blended matrix applied to a rest position (w = 1) and normal (w = 0), column
// by column: each column times a broadcast coordinate.
template <class Matrix, bool kNormals>
SKINLAB_ALWAYS_INLINE void apply(const Matrix& m, const float* rp, const float* rn, v4& p, v4& n) {
  const v4 c0 = m.template col<0>(), c1 = m.template col<1>(), c2 = m.template col<2>(), c3 = m.template col<3>();
  p = c0 * rp[0] + c1 * rp[1] + c2 * rp[2] + c3;
  if constexpr (kNormals) n = c0 * rn[0] + c1 * rn[1] + c2 * rn[2];
}

// Four (x, y, z, -) vectors to twelve packed floats: three 16-byte stores.
SKINLAB_ALWAYS_INLINE void store_packed(float* out, v4 p0, v4 p1, v4 p2, v4 p3) {
  store4(out, __builtin_shufflevector(p0, p1, 0, 1, 2, 4));      // x0 y0 z0 x1
  store4(out + 4, __builtin_shufflevector(p1, p2, 1, 2, 4, 5));  // y1 z1 x2 y2
  store4(out + 8, __builtin_shufflevector(p2, p3, 2, 4, 5, 6));  // z2 x3 y3 z3
}

// n / |n| for four normals at once (as x, y, z vectors), stored packed; a normal
// of length 0 (or NaN) becomes the rest normal, as in the reference. kApprox: by
// rsqrt4 where the squared length is a normal float, exactly (as the reference)
// for the rare others.
template <bool kApprox>
SKINLAB_ALWAYS_INLINE void store_normalized(const Arrays& a, std::size_t v, const v4 (&n)[4]) {
  const v4 xy01 = __builtin_shufflevector(n[0], n[1], 0, 4, 1, 5);  // x0 x1 y0 y1
  const v4 xy23 = __builtin_shufflevector(n[2], n[3], 0, 4, 1, 5);
  const v4 z01 = __builtin_shufflevector(n[0], n[1], 2, 6, 2, 6);  // z0 z1 - -
  const v4 z23 = __builtin_shufflevector(n[2], n[3], 2, 6, 2, 6);
  v4 x = __builtin_shufflevector(xy01, xy23, 0, 1, 4, 5);
  v4 y = __builtin_shufflevector(xy01, xy23, 2, 3, 6, 7);
  v4 z = __builtin_shufflevector(z01, z23, 0, 1, 4, 5);
  const v4 squared = x * x + y * y + z * z;
  float* out = a.normals + 3 * v;
  if constexpr (kApprox) {
    const v4 inverse = rsqrt4(squared);
    x *= inverse;
    y *= inverse;
    z *= inverse;
  } else {
    const v4 length = sqrt4(squared);
    x /= length;
    y /= length;
    z /= length;
  }

  const v4 xy = __builtin_shufflevector(x, y, 0, 4, 1, 5);       // x0 y0 x1 y1
  const v4 yz = __builtin_shufflevector(y, z, 1, 5, 2, 6);       // y1 z1 y2 z2
  const v4 xy3 = __builtin_shufflevector(x, y, 3, 7, 3, 7);      // x3 y3 - -
  store4(out, __builtin_shufflevector(xy, z, 0, 1, 4, 2));       // x0 y0 z0 x1
  store4(out + 4, __builtin_shufflevector(yz, x, 0, 1, 6, 2));   // y1 z1 x2 y2
  store4(out + 8, __builtin_shufflevector(z, xy3, 2, 4, 5, 3));  // z2 x3 y3 z3

  // false for 0 and NaN (and, approximated, for subnormal and infinite squares)
  const auto ok = kApprox ? (squared >= FLT_MIN) & (squared <= FLT_MAX) : squared > 0.0f;
  if (all_true(ok)) return;
  for (int k = 0; k < 4; ++k) {
    if (ok[k]) continue;
    const float* rest = a.rest_normals + 3 * (v + static_cast<std::size_t>(k));
    const float length = std::sqrt(squared[k]);
    const float exact[3] = {n[k][0] / length, n[k][1] / length, n[k][2] / length};
    std::memcpy(out + 3 * k, length > 0.0f ? exact : rest, 3 * sizeof(float));
  }
}

// Twelve packed floats (four x, y, z) into a 16-vector, the last four lanes unused.
// An 8- and a 4-vector load joined in registers (a 48-byte memcpy into the vector
// would go through the stack).
SKINLAB_ALWAYS_INLINE v16 load12(const float* p) {
  const v8 low = load8(p);
  const v4 high4 = load4(p + 8);
  const v8 high = __builtin_shufflevector(high4, high4, 0, 1, 2, 3, 0, 1, 2, 3);
  return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}

// Lanes 4k .. 4k+3 of the result all hold coordinate kI of vertex k, from twelve packed floats.
template <int kI>
SKINLAB_ALWAYS_INLINE v16 spread(v16 packed) {
  return __builtin_shufflevector(packed, packed, kI, kI, kI, kI, 3 + kI, 3 + kI, 3 + kI, 3 + kI, 6 + kI, 6 + kI, 6 + kI,
                                 6 + kI, 9 + kI, 9 + kI, 9 + kI, 9 + kI);
}

// Four (x, y, z, -) lane groups stored as twelve packed floats.
SKINLAB_ALWAYS_INLINE void store12(float* out, v16 x) {
  const v8 low = __builtin_shufflevector(x, x, 0, 1, 2, 4, 5, 6, 8, 9);
  const v4 high = __builtin_shufflevector(x, x, 10, 12, 13, 14);
  std::memcpy(out, &low, sizeof low);
  store4(out + 8, high);
}

// Blocks kI and kJ (four floats each) of a, then blocks kI and kJ of b.
template <int kI, int kJ>
SKINLAB_ALWAYS_INLINE v16 join_blocks(v16 a, v16 b) {
  return __builtin_shufflevector(a, b, 4 * kI, 4 * kI + 1, 4 * kI + 2, 4 * kI + 3, 4 * kJ, 4 * kJ + 1, 4 * kJ + 2,
                                 4 * kJ + 3, 16 + 4 * kI, 17 + 4 * kI, 18 + 4 * kI, 19 + 4 * kI, 16 + 4 * kJ,
                                 17 + 4 * kJ, 18 + 4 * kJ, 19 + 4 * kJ);
}

// Vertices v .. v+3 with whole-register AVX-512 arithmetic: the four blended
// matrices are transposed by 128-bit blocks, so that C_j holds column j of each of
// the four, and one FMA a column transforms all four positions (or normals). The
// normals are stored as blended, not yet unit: normalize16 does sixteen at a time.
template <bool kNormals, bool kClamp, int kSlots>
SKINLAB_ALWAYS_INLINE void skin4_transposed(const Arrays& a, std::size_t v) {
  const v16 m0 = blend<Wide16, kClamp, kSlots>(a, v).x, m1 = blend<Wide16, kClamp, kSlots>(a, v + 1).x;
  const v16 m2 = blend<Wide16, kClamp, kSlots>(a, v + 2).x, m3 = blend<Wide16, kClamp, kSlots>(a, v + 3).x;
  const v16 t0 = join_blocks<0, 1>(m0, m1), t1 = join_blocks<2, 3>(m0, m1);
  const v16 t2 = join_blocks<0, 1>(m2, m3), t3 = join_blocks<2, 3>(m2, m3);
  const v16 c0 = join_blocks<0, 2>(t0, t2), c1 = join_blocks<1, 3>(t0, t2);
  const v16 c2 = join_blocks<0, 2>(t1, t3), c3 = join_blocks<1, 3>(t1, t3);

  const v16 rp = load12(a.rest_positions + 3 * v);
  store12(a.positions + 3 * v, c0 * spread<0>(rp) + c1 * spread<1>(rp) + c2 * spread<2>(rp) + c3);
  if constexpr (kNormals) {
    const v16 rn = load12(a.rest_normals + 3 * v);
    const v16 n = c0 * spread<0>(rn) + c1 * spread<1>(rn) + c2 * spread<2>(rn);
    store12(a.normals + 3 * v, n);
  }
}

// Vertices v .. v+3.
template <class Eight, bool kNormals, bool kClamp, int kSlots = kMaxInfluences>
SKINLAB_ALWAYS_INLINE void skin4_with(const Arrays& a, std::size_t v) {
  if constexpr (std::is_same_v<Eight, Wide16>) {
    skin4_transposed<kNormals, kClamp, kSlots>(a, v);
  } else {
    v4 p[4], n[4];
    for (std::size_t k = 0; k < 4; ++k) {
      const Eight m = blend<Eight, kClamp, kSlots>(a, v + k);
      apply<Eight, kNormals>(m, a.rest_positions + 3 * (v + k), kNormals ? a.rest_normals + 3 * (v + k) : nullptr, p[k],
                             n[k]);
    }
    store_packed(a.positions + 3 * v, p[0], p[1], p[2], p[3]);
    if constexpr (kNormals) store_normalized<Eight::kApproxRsqrt>(a, v, n);
  }
}

template <class Eight, bool kNormals, int kSlots = kMaxInfluences>
SKINLAB_ALWAYS_INLINE void skin4(const Arrays& a, std::size_t v) {
  if (joints_in_range<v4u>(a, v)) skin4_with<Eight, kNormals, false, kSlots>(a, v);
  else skin4_with<Eight, kNormals, true, kSlots>(a, v);
}

typedef std::uint32_t v8u __attribute__((vector_size(32)));

// How many leading influences of vertices v .. v+15 carry all their non-zero weights
// (at least 1), with the target's vectors: the 96 weights' bit patterns OR-ed by slot
// (float f's slot is f % 6), folding 96 floats to 24, 12 and 6 (-0 counts as used).
SKINLAB_ALWAYS_INLINE int used_slots16_portable(const Arrays& a, std::size_t v) {
  static_assert(kMaxInfluences == 6, "the fold below reads a vertex's weights as six floats");
  const float* w = a.weights + kMaxInfluences * v;
  v8u g[3] = {};
  for (int k = 0; k < 12; ++k) {
    v8u x;
    std::memcpy(&x, w + 8 * k, sizeof x);
    g[k % 3] |= x;  // floats f and f + 24 share a slot
  }
  // Floats 0..11 with 12..23: g0 with g1[4..7] g2[0..3], g1[0..3] with g2[4..7].
  const v8u h0 = g[0] | __builtin_shufflevector(g[1], g[2], 4, 5, 6, 7, 8, 9, 10, 11);
  const v8u h1 = g[1] | __builtin_shufflevector(g[2], g[2], 4, 5, 6, 7, 4, 5, 6, 7);
  // Floats 0..5 with 6..11: h0[6, 7] and h1[0..3].
  const v8u r = h0 | __builtin_shufflevector(h0, h1, 6, 7, 8, 9, 10, 11, 0, 0);
  for (int slot = kMaxInfluences - 1; slot > 0; --slot)
    if (r[slot]) return slot + 1;
  return 1;
}

// Vertices v .. v+15 by four, their first kSlots influences blended.
template <class Eight, bool kNormals, int kSlots>
SKINLAB_ALWAYS_INLINE void skin16(const Arrays& a, std::size_t v) {
  for (std::size_t k = 0; k < 16; k += 4) skin4<Eight, kNormals, kSlots>(a, v + k);
}

// The last 1-3 vertices: the four-vertex kernel on zero-padded copies.
template <class Eight, bool kNormals>
SKINLAB_ALWAYS_INLINE void skin_tail(const Arrays& a, std::size_t v, std::size_t count) {
  static_assert(kMaxInfluences == 6, "the padded copies hold four vertices of six influences");
  float rest_positions[12] = {}, rest_normals[12] = {}, weights[24] = {}, positions[12], normals[12];
  std::int32_t joints[24] = {};
  std::memcpy(rest_positions, a.rest_positions + 3 * v, 3 * count * sizeof(float));
  if constexpr (kNormals) std::memcpy(rest_normals, a.rest_normals + 3 * v, 3 * count * sizeof(float));
  std::memcpy(joints, a.joints + kMaxInfluences * v, kMaxInfluences * count * sizeof(std::int32_t));
  std::memcpy(weights, a.weights + kMaxInfluences * v, kMaxInfluences * count * sizeof(float));
  Arrays t = a;
  t.rest_positions = rest_positions;
  t.rest_normals = rest_normals;
  t.joints = joints;
  t.weights = weights;
  t.positions = positions;
  t.normals = normals;
  skin4<Eight, kNormals>(t, 0);
  std::memcpy(a.positions + 3 * v, positions, 3 * count * sizeof(float));
  if constexpr (kNormals) std::memcpy(a.normals + 3 * v, normals, 3 * count * sizeof(float));
}

// `a` by value: the pointers stay in registers across the stores.
template <class Eight, bool kNormals>
SKINLAB_ALWAYS_INLINE void skin_range(const Arrays a, std::size_t begin, std::size_t end) {
  static_assert(!std::is_same_v<Eight, Wide16>, "Wide16 leaves the normals to normalize16: skin_range_in_blocks");
  std::size_t v = begin;
  static_assert(kMaxInfluences == 6, "a case per slot count, 1 to kMaxInfluences");
  for (; v + 16 <= end; v += 16) {
    switch (used_slots16_portable(a, v)) {
      case 1: skin16<Eight, kNormals, 1>(a, v); break;
      case 2: skin16<Eight, kNormals, 2>(a, v); break;
      case 3: skin16<Eight, kNormals, 3>(a, v); break;
      case 4: skin16<Eight, kNormals, 4>(a, v); break;
      case 5: skin16<Eight, kNormals, 5>(a, v); break;
      default: skin16<Eight, kNormals, 6>(a, v); break;
    }
  }
  for (; v + 4 <= end; v += 4) skin4<Eight, kNormals>(a, v);
  if (v < end) skin_tail<Eight, kNormals>(a, v, end - v);
}

// The blocked kernel's tail: n / |n| exactly, as the reference (the rest normal for 0).
SKINLAB_ALWAYS_INLINE void normalize_exactly(const Arrays& a, std::size_t begin, std::size_t end) {
  for (std::size_t v = begin; v < end; ++v) {
    float* n = a.normals + 3 * v;
    const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length > 0.0f) {
      for (int i = 0; i < 3; ++i) n[i] /= length;
    } else {
      std::memcpy(n, a.rest_normals + 3 * v, 3 * sizeof(float));
    }
  }
}

// Sixteen (x, y, z) triples packed in three 16-vectors p0, p1, p2 (48 floats):
// float m is coordinate m % 3 of triple m / 3. Either way two two-register shuffles
// a vector, lane l of each taking the index f(l).
#define SKINLAB_SIXTEEN_LANES(f) \
  f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8), f(9), f(10), f(11), f(12), f(13), f(14), f(15)

// Coordinate kI (0 x, 1 y, 2 z) of the sixteen triples: triple k's is float 3k + kI,
// in p0 / p1 below 32, else in p2 (lane 16 + 3k + kI - 32 of the second shuffle).
template <int kI>
SKINLAB_ALWAYS_INLINE v16 coordinate16(v16 p0, v16 p1, v16 p2) {
  constexpr auto from_p01 = [](int k) { return 3 * k + kI < 32 ? 3 * k + kI : 0; };
  constexpr auto with_p2 = [](int k) { return 3 * k + kI < 32 ? k : 3 * k + kI - 16; };
  const v16 t = __builtin_shufflevector(p0, p1, SKINLAB_SIXTEEN_LANES(from_p01));
  return __builtin_shufflevector(t, p2, SKINLAB_SIXTEEN_LANES(with_p2));
}

// The packed vector kB of the triples x, y, z: lane l is float m = 16 kB + l,
// from x (lane m / 3) or y (16 + m / 3), then z (16 + m / 3).
template <int kB>
SKINLAB_ALWAYS_INLINE v16 packed16(v16 x, v16 y, v16 z) {
  constexpr auto from_xy = [](int l) {
    const int m = 16 * kB + l;
    return m % 3 == 2 ? 0 : 16 * (m % 3) + m / 3;
  };
  constexpr auto with_z = [](int l) {
    const int m = 16 * kB + l;
    return m % 3 == 2 ? 16 + m / 3 : l;
  };
  const v16 xy = __builtin_shufflevector(x, y, SKINLAB_SIXTEEN_LANES(from_xy));
  return __builtin_shufflevector(xy, z, SKINLAB_SIXTEEN_LANES(with_z));
}

#undef SKINLAB_SIXTEEN_LANES

// The sixteen normals of vertices v .. v+15 (48 packed floats, blended but not yet
// unit) divided by their lengths, as x, y and z 16-vectors: six two-register
// shuffles take them apart and six put them back, a quarter of what four-vertex
// groups need. 1 / length by rsqrt and a Newton step; vertices whose squared length
// is not a normal float (0, NaN, ...) are done again exactly.
SKINLAB_ALWAYS_INLINE void normalize16(const Arrays& a, std::size_t v) {
  float* out = a.normals + 3 * v;
  const v16 p0 = load16(out), p1 = load16(out + 16), p2 = load16(out + 32);
  v16 x = coordinate16<0>(p0, p1, p2), y = coordinate16<1>(p0, p1, p2), z = coordinate16<2>(p0, p1, p2);
  const v16 squared = x * x + y * y + z * z;

  // The 12-bit estimate a quarter at a time (SSE), joined through 8-vectors (a
  // 16-vector built straight from 4-vectors goes through the stack).
  const v4 r0 = rsqrt_estimate4(__builtin_shufflevector(squared, squared, 0, 1, 2, 3));
  const v4 r1 = rsqrt_estimate4(__builtin_shufflevector(squared, squared, 4, 5, 6, 7));
  const v4 r2 = rsqrt_estimate4(__builtin_shufflevector(squared, squared, 8, 9, 10, 11));
  const v4 r3 = rsqrt_estimate4(__builtin_shufflevector(squared, squared, 12, 13, 14, 15));
  const v8 r01 = __builtin_shufflevector(r0, r1, 0, 1, 2, 3, 4, 5, 6, 7);
  const v8 r23 = __builtin_shufflevector(r2, r3, 0, 1, 2, 3, 4, 5, 6, 7);
  const v16 r = __builtin_shufflevector(r01, r23, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const v16 inverse = refine_rsqrt(squared, r);
  x *= inverse;
  y *= inverse;
  z *= inverse;

  const v16 q0 = packed16<0>(x, y, z), q1 = packed16<1>(x, y, z), q2 = packed16<2>(x, y, z);
  std::memcpy(out, &q0, sizeof q0);
  std::memcpy(out + 16, &q1, sizeof q1);
  std::memcpy(out + 32, &q2, sizeof q2);

  // All sixteen squares normal floats: their bit patterns, less FLT_MIN's, at most
  // FLT_MAX's less FLT_MIN's (NaN and infinity lie above, 0 and subnormals wrap around).
  constexpr std::uint32_t kMin = 0x00800000u, kMax = 0x7f7fffffu;  // FLT_MIN, FLT_MAX
  if (largest_lane(reinterpret_cast<v16u>(squared) - kMin) <= kMax - kMin) return;
  const v16 blended[3] = {p0, p1, p2};
  for (std::size_t k = 0; k < 16; ++k) {
    if (reinterpret_cast<v16u>(squared)[k] - kMin <= kMax - kMin) continue;
    std::memcpy(out + 3 * k, reinterpret_cast<const float*>(blended) + 3 * k, 3 * sizeof(float));
    normalize_exactly(a, v + k, v + k + 1);
  }
}

// The AVX-512 kernel's loop, over blocks of 64 vertices: joint indices checked
// sixteen vertices at a time, and the block's normals renormalized once it is all
// out. Not sooner: reading back 64 bytes just written as 16-byte pieces waits for
// the stores to finish (measured: renormalizing each 16 at once gained nothing,
// after 64 about 10%).
#if SKINLAB_SIMD_X86
// How many leading influences of vertices v .. v+15 carry all their non-zero weights
// (at least 1): the six-wide rows of the sixteen vertices OR-ed together, as a mask of
// the 96 weights' non-zero bit patterns folded by slot (-0 counts as used: harmless).
// Most vertices have one to three (the course's cat: 2.0 on average, 2.6 as the
// largest of each 16), so the blend skips the trailing zero weights, which add nothing.
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE int used_slots16(const Arrays& a, std::size_t v) {
  static_assert(kMaxInfluences == 6, "the folds below read a vertex's weights as six floats");
  const float* w = a.weights + kMaxInfluences * v;
  // Floats f and f + 48 share slot f % 6: OR them, then one bit a float of the 48.
  const __m512i x0 = _mm512_or_si512(_mm512_loadu_si512(w), _mm512_loadu_si512(w + 48));
  const __m512i x1 = _mm512_or_si512(_mm512_loadu_si512(w + 16), _mm512_loadu_si512(w + 64));
  const __m512i x2 = _mm512_or_si512(_mm512_loadu_si512(w + 32), _mm512_loadu_si512(w + 80));
  const std::uint64_t nonzero = std::uint64_t{_mm512_test_epi32_mask(x0, x0)} |
                                std::uint64_t{_mm512_test_epi32_mask(x1, x1)} << 16 |
                                std::uint64_t{_mm512_test_epi32_mask(x2, x2)} << 32;
  std::uint64_t slots = 0;
  for (int k = 0; k < 8; ++k) slots |= nonzero >> (kMaxInfluences * k);
  slots &= (1u << kMaxInfluences) - 1;
  return slots ? 64 - __builtin_clzll(slots) : 1;
}

// Vertices v .. v+15, their joints in range, their first kSlots influences blended.
template <bool kNormals, int kSlots>
SKINLAB_ALWAYS_INLINE void skin16_with(const Arrays& a, std::size_t v) {
  for (std::size_t k = 0; k < 16; k += 4) skin4_with<Wide16, kNormals, false, kSlots>(a, v + k);
}

template <bool kNormals>
SKINLAB_TARGET_V4 SKINLAB_ALWAYS_INLINE void skin_range_in_blocks(const Arrays a, std::size_t begin, std::size_t end) {
  std::size_t v = begin;
  constexpr std::size_t kBlock = 64;
  for (; v + kBlock <= end; v += kBlock) {
    for (std::size_t b = v; b < v + kBlock; b += 16) {
      if (joints_in_range<v16u>(a, b)) {
        static_assert(kMaxInfluences == 6, "a case per slot count, 1 to kMaxInfluences");
        switch (used_slots16(a, b)) {
          case 1: skin16_with<kNormals, 1>(a, b); break;
          case 2: skin16_with<kNormals, 2>(a, b); break;
          case 3: skin16_with<kNormals, 3>(a, b); break;
          case 4: skin16_with<kNormals, 4>(a, b); break;
          case 5: skin16_with<kNormals, 5>(a, b); break;
          default: skin16_with<kNormals, 6>(a, b); break;
        }
      } else {
        for (std::size_t k = 0; k < 16; k += 4) skin4<Wide16, kNormals>(a, b + k);
      }
    }
    if constexpr (kNormals)
      for (std::size_t b = v; b < v + kBlock; b += 16) normalize16(a, b);
  }
  const std::size_t blocks_end = v;
  for (; v + 4 <= end; v += 4) skin4<Wide16, kNormals>(a, v);
  if (v < end) skin_tail<Wide16, kNormals>(a, v, end - v);
  if constexpr (kNormals) normalize_exactly(a, blocks_end, end);
}

#endif

// Matrices copied to a cache-line boundary when there are at most this many (16 KB).
constexpr std::size_t kAlignedMatrices = 256;

using Kernel = void (*)(const Arrays& a, std::size_t begin, std::size_t end);

void skin_portable(const Arrays& a, std::size_t begin, std::size_t end) { skin_range<Split4, true>(a, begin, end); }
void skin_portable_positions(const Arrays& a, std::size_t begin, std::size_t end) {
  skin_range<Split4, false>(a, begin, end);
}

// The three builds of the kernel (simd_dispatch.hpp), for positions and normals or
// positions only.
#if SKINLAB_SIMD_X86
SKINLAB_TARGET_V3 void skin_v3(const Arrays& a, std::size_t begin, std::size_t end) {
  skin_range<Wide8, true>(a, begin, end);
}
SKINLAB_TARGET_V3 void skin_v3_positions(const Arrays& a, std::size_t begin, std::size_t end) {
  skin_range<Wide8, false>(a, begin, end);
}

// AVX-512 (x86-64-v4): a whole mat4 in one register, one FMA an influence, four
// vertices transformed together.
SKINLAB_TARGET_V4 void skin_v4(const Arrays& a, std::size_t begin, std::size_t end) {
  skin_range_in_blocks<true>(a, begin, end);
}
SKINLAB_TARGET_V4 void skin_v4_positions(const Arrays& a, std::size_t begin, std::size_t end) {
  skin_range_in_blocks<false>(a, begin, end);
}
#endif

Kernel choose_kernel(const SimdJob& job, bool with_normals) {
#if SKINLAB_SIMD_X86
  return with_normals ? job.chosen(skin_v4, skin_v3, skin_portable)
                      : job.chosen(skin_v4_positions, skin_v3_positions, skin_portable_positions);
#else
  (void)job;
  return with_normals ? skin_portable : skin_portable_positions;
#endif
}

}  // namespace

bool FastSkinningJob::validate_sizes() const {
  return skinning_spans_agree(rest_positions, rest_normals, joints, weights, positions, normals) &&
         (rest_positions.empty() || !skinning_matrices.empty());
}

bool FastSkinningJob::validate() const { return validate_sizes() && joints_in_range(joints, skinning_matrices.size()); }

bool FastSkinningJob::run() const {
  if (!validate_sizes()) return false;
  const std::size_t n = rest_positions.size();
  if (n == 0) return true;
  const bool with_normals = !normals.empty();
  const Arrays arrays{&rest_positions[0].x,
                      with_normals ? &rest_normals[0].x : nullptr,
                      joints.data(),
                      weights.data(),
                      &skinning_matrices[0][0][0],
                      static_cast<std::uint32_t>(skinning_matrices.size() - 1),
                      &positions[0].x,
                      with_normals ? &normals[0].x : nullptr};
  const Kernel skin = choose_kernel(*this, with_normals);
  // The kernels load each matrix whole (64 bytes): from a copy on a cache-line
  // boundary where there is room, since the caller's (16-byte aligned) matrices
  // straddle two lines and each such load costs two (measured: 15% of the kernel).
  alignas(64) float aligned[kAlignedMatrices * 16];
  Arrays a = arrays;
  if (skinning_matrices.size() <= kAlignedMatrices) {
    std::memcpy(aligned, a.matrices, skinning_matrices.size() * sizeof(glm::mat4));
    a.matrices = aligned;
  }

  // About eight chunks a thread, of at least kMinVerticesPerPart / 2 vertices, a
  // multiple of four so only the last chunk has a tail.
  const auto chunk = [n](std::size_t parts) {
    return std::max(kMinVerticesPerPart / 2, (n / (8 * parts) + 3) / 4 * 4);
  };
  split(n, n, chunk, [&](std::size_t begin, std::size_t end) { skin(a, begin, end); });
  return true;
}

}  // namespace skinlab
