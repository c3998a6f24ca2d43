#include "core/fast_skinning.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "core/skin_weights.hpp"

namespace skinlab {

namespace {

// GCC/Clang vector extensions: one source that compiles to SSE, AVX or any other
// target's vectors. Loads and stores go through memcpy (unaligned, no aliasing issue).
typedef float v4 __attribute__((vector_size(16)));
typedef float v8 __attribute__((vector_size(32)));
typedef std::uint32_t v4u __attribute__((vector_size(16)));
// The helpers taking and returning v8 are always inlined: no call passes a v8, so
// GCC's note that the AVX calling convention differs without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#define SKINLAB_ALWAYS_INLINE inline __attribute__((always_inline))

// On x86-64 the kernels are compiled twice: for x86-64-v3 (AVX2, FMA), chosen at run
// time on CPUs that have it, and for the build's own target (portable).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SKINLAB_X86_64_V3 1
#else
#define SKINLAB_X86_64_V3 0
#endif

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
SKINLAB_ALWAYS_INLINE void store4(float* p, v4 x) { std::memcpy(p, &x, sizeof x); }

// Eight floats, two columns of a matrix: the unit of the blend. Wide8 is one
// 8-vector (one AVX register); Split8 is two 4-vectors, for targets without AVX,
// where GCC would take an 8-vector apart through the stack.
struct Wide8 {
  v8 x;
  static SKINLAB_ALWAYS_INLINE Wide8 load(const float* p) { return {load8(p)}; }
  SKINLAB_ALWAYS_INLINE Wide8 operator*(float w) const { return {x * w}; }
  SKINLAB_ALWAYS_INLINE void add_scaled(float w, const Wide8& m) { x += w * m.x; }
  SKINLAB_ALWAYS_INLINE v4 low() const { return __builtin_shufflevector(x, x, 0, 1, 2, 3); }
  SKINLAB_ALWAYS_INLINE v4 high() const { return __builtin_shufflevector(x, x, 4, 5, 6, 7); }
};

struct Split8 {
  v4 lo, hi;
  static SKINLAB_ALWAYS_INLINE Split8 load(const float* p) { return {load4(p), load4(p + 4)}; }
  SKINLAB_ALWAYS_INLINE Split8 operator*(float w) const { return {lo * w, hi * w}; }
  SKINLAB_ALWAYS_INLINE void add_scaled(float w, const Split8& m) {
    lo += w * m.lo;
    hi += w * m.hi;
  }
  SKINLAB_ALWAYS_INLINE v4 low() const { return lo; }
  SKINLAB_ALWAYS_INLINE v4 high() const { return hi; }
};

SKINLAB_ALWAYS_INLINE v4 sqrt4(v4 x) {
#if defined(__SSE__)
  return reinterpret_cast<v4>(_mm_sqrt_ps(reinterpret_cast<__m128>(x)));
#else
  for (int i = 0; i < 4; ++i) x[i] = std::sqrt(x[i]);
  return x;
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

// The blended matrix's four columns, top three rows (the fourth lane is not used).
struct Columns {
  v4 c0, c1, c2, c3;
};

// Whether the 24 joint indices of vertices v .. v+3 are all inside the matrices
// (as unsigned numbers, so negative ones are not): one vector check for the four,
// cheaper than clamping each index.
SKINLAB_ALWAYS_INLINE bool joints_in_range(const Arrays& a, std::size_t v) {
  const std::int32_t* j = a.joints + v * kMaxInfluences;
  v4u largest;
  std::memcpy(&largest, j, sizeof largest);
  for (int k = 4; k < 4 * kMaxInfluences; k += 4) {
    v4u x;
    std::memcpy(&x, j + k, sizeof x);
    largest = x > largest ? x : largest;
  }
  const std::uint32_t m = std::max(std::max(largest[0], largest[1]), std::max(largest[2], largest[3]));
  return m <= a.last_joint;
}

// sum_i w_i S_{j_i}, all six influences: columns 0-1 and 2-3 as two Eight's.
// kClamp: an index outside the matrices reads the last one (the batch failed
// joints_in_range); otherwise the indices are used as they are.
template <class Eight, bool kClamp>
SKINLAB_ALWAYS_INLINE Columns blend(const Arrays& a, std::size_t v) {
  const std::int32_t* j = a.joints + v * kMaxInfluences;
  const float* w = a.weights + v * kMaxInfluences;
  const auto matrix = [&](int i) {
    const auto joint = static_cast<std::uint32_t>(j[i]);
    return a.matrices + 16 * std::size_t{kClamp ? std::min(joint, a.last_joint) : joint};
  };
  const float* m = matrix(0);
  Eight c01 = Eight::load(m) * w[0];
  Eight c23 = Eight::load(m + 8) * w[0];
  for (int i = 1; i < kMaxInfluences; ++i) {
    m = matrix(i);
    c01.add_scaled(w[i], Eight::load(m));
    c23.add_scaled(w[i], Eight::load(m + 8));
  }
  return {c01.low(), c01.high(), c23.low(), c23.high()};
}

// Four (x, y, z, -) vectors to twelve packed floats: three 16-byte stores.
SKINLAB_ALWAYS_INLINE void store_packed(float* out, v4 p0, v4 p1, v4 p2, v4 p3) {
  store4(out, __builtin_shufflevector(p0, p1, 0, 1, 2, 4));      // x0 y0 z0 x1
  store4(out + 4, __builtin_shufflevector(p1, p2, 1, 2, 4, 5));  // y1 z1 x2 y2
  store4(out + 8, __builtin_shufflevector(p2, p3, 2, 4, 5, 6));  // z2 x3 y3 z3
}

// n / |n| for four normals at once (as x, y, z vectors), stored packed; a normal
// of length 0 (or NaN) becomes the rest normal, as in the reference.
SKINLAB_ALWAYS_INLINE void store_normalized(const Arrays& a, std::size_t v, const v4 (&n)[4]) {
  const v4 xy01 = __builtin_shufflevector(n[0], n[1], 0, 4, 1, 5);  // x0 x1 y0 y1
  const v4 xy23 = __builtin_shufflevector(n[2], n[3], 0, 4, 1, 5);
  const v4 z01 = __builtin_shufflevector(n[0], n[1], 2, 6, 2, 6);   // z0 z1 - -
  const v4 z23 = __builtin_shufflevector(n[2], n[3], 2, 6, 2, 6);
  v4 x = __builtin_shufflevector(xy01, xy23, 0, 1, 4, 5);
  v4 y = __builtin_shufflevector(xy01, xy23, 2, 3, 6, 7);
  v4 z = __builtin_shufflevector(z01, z23, 0, 1, 4, 5);
  const v4 length = sqrt4(x * x + y * y + z * z);
  x /= length;
  y /= length;
  z /= length;

  float* out = a.normals + 3 * v;
  const v4 xy = __builtin_shufflevector(x, y, 0, 4, 1, 5);  // x0 y0 x1 y1
  const v4 yz = __builtin_shufflevector(y, z, 1, 5, 2, 6);  // y1 z1 y2 z2
  const v4 xy3 = __builtin_shufflevector(x, y, 3, 7, 3, 7);  // x3 y3 - -
  store4(out, __builtin_shufflevector(xy, z, 0, 1, 4, 2));       // x0 y0 z0 x1
  store4(out + 4, __builtin_shufflevector(yz, x, 0, 1, 6, 2));   // y1 z1 x2 y2
  store4(out + 8, __builtin_shufflevector(z, xy3, 2, 4, 5, 3));  // z2 x3 y3 z3

  const auto ok = length > 0.0f;  // false for 0 and NaN
  if (all_true(ok)) return;
  for (int k = 0; k < 4; ++k)
    if (!ok[k]) std::memcpy(out + 3 * k, a.rest_normals + 3 * (v + static_cast<std::size_t>(k)), 3 * sizeof(float));
}

// Vertices v .. v+3.
template <class Eight, bool kNormals, bool kClamp>
SKINLAB_ALWAYS_INLINE void skin4_with(const Arrays& a, std::size_t v) {
  v4 p[4], n[4];
  for (std::size_t k = 0; k < 4; ++k) {
    const Columns c = blend<Eight, kClamp>(a, v + k);
    const float* rp = a.rest_positions + 3 * (v + k);
    p[k] = c.c0 * rp[0] + c.c1 * rp[1] + c.c2 * rp[2] + c.c3;
    if constexpr (kNormals) {
      const float* rn = a.rest_normals + 3 * (v + k);
      n[k] = c.c0 * rn[0] + c.c1 * rn[1] + c.c2 * rn[2];
    }
  }
  store_packed(a.positions + 3 * v, p[0], p[1], p[2], p[3]);
  if constexpr (kNormals) store_normalized(a, v, n);
}

template <class Eight, bool kNormals>
SKINLAB_ALWAYS_INLINE void skin4(const Arrays& a, std::size_t v) {
  if (joints_in_range(a, v)) skin4_with<Eight, kNormals, false>(a, v);
  else skin4_with<Eight, kNormals, true>(a, v);
}

// The last 1-3 vertices: the four-vertex kernel on zero-padded copies.
template <class Eight, bool kNormals>
SKINLAB_ALWAYS_INLINE void skin_tail(const Arrays& a, std::size_t v, std::size_t count) {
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
  std::size_t v = begin;
  for (; v + 4 <= end; v += 4) skin4<Eight, kNormals>(a, v);
  if (v < end) skin_tail<Eight, kNormals>(a, v, end - v);
}

using Kernel = void (*)(const Arrays& a, std::size_t begin, std::size_t end);

void skin_portable(const Arrays& a, std::size_t begin, std::size_t end) { skin_range<Split8, true>(a, begin, end); }
void skin_portable_positions(const Arrays& a, std::size_t begin, std::size_t end) {
  skin_range<Split8, false>(a, begin, end);
}

#if SKINLAB_X86_64_V3
__attribute__((target("arch=x86-64-v3"))) void skin_v3(const Arrays& a, std::size_t begin, std::size_t end) {
  skin_range<Wide8, true>(a, begin, end);
}
__attribute__((target("arch=x86-64-v3"))) void skin_v3_positions(const Arrays& a, std::size_t begin,
                                                                  std::size_t end) {
  skin_range<Wide8, false>(a, begin, end);
}

bool cpu_has_x86_64_v3() {
  static const bool has = __builtin_cpu_supports("x86-64-v3");
  return has;
}
#endif

Kernel choose_kernel(bool with_normals, bool portable_only) {
#if SKINLAB_X86_64_V3
  if (!portable_only && cpu_has_x86_64_v3()) return with_normals ? skin_v3 : skin_v3_positions;
#endif
  (void)portable_only;
  return with_normals ? skin_portable : skin_portable_positions;
}

}  // namespace

const char* fast_skinning_isa() {
#if SKINLAB_X86_64_V3
  if (cpu_has_x86_64_v3()) return "x86-64-v3 (AVX2+FMA)";
#endif
  return "portable (the build's target)";
}

bool FastSkinningJob::validate_sizes() const {
  const std::size_t n = rest_positions.size();
  if (positions.size() != n) return false;
  if (joints.size() != n * kMaxInfluences || weights.size() != n * kMaxInfluences) return false;
  if (rest_normals.size() != normals.size()) return false;
  if (!rest_normals.empty() && rest_normals.size() != n) return false;
  if (n > 0 && skinning_matrices.empty()) return false;
  return true;
}

bool FastSkinningJob::validate() const {
  if (!validate_sizes()) return false;
  const auto joint_count = static_cast<std::int64_t>(skinning_matrices.size());
  for (const std::int32_t j : joints)
    if (j < 0 || j >= joint_count) return false;
  return true;
}

bool FastSkinningJob::run() const {
  if (!validate_sizes()) return false;
  const std::size_t n = rest_positions.size();
  if (n == 0) return true;
  const bool with_normals = !normals.empty();
  const Arrays a{&rest_positions[0].x,
                 with_normals ? &rest_normals[0].x : nullptr,
                 joints.data(),
                 weights.data(),
                 &skinning_matrices[0][0][0],
                 static_cast<std::uint32_t>(skinning_matrices.size() - 1),
                 &positions[0].x,
                 with_normals ? &normals[0].x : nullptr};
  const Kernel skin = choose_kernel(with_normals, portable_only);

  std::size_t parts = pool ? static_cast<std::size_t>(pool->size()) : 1;
  if (max_threads > 0) parts = std::min(parts, static_cast<std::size_t>(max_threads));
  parts = std::clamp<std::size_t>(n / kMinVerticesPerPart, 1, parts);
  if (parts == 1) {
    skin(a, 0, n);
    return true;
  }
  // The threads take chunks in turn from a shared counter rather than one fixed
  // share each, so a thread the system keeps waiting (a busy machine) holds up at
  // most the chunk it has: the others take the rest. About eight chunks a thread, of
  // at least kMinVerticesPerPart / 2 vertices, a multiple of four so only the last
  // chunk has a tail.
  const std::size_t chunk = std::max(kMinVerticesPerPart / 2, (n / (8 * parts) + 3) / 4 * 4);
  std::atomic<std::size_t> next{0};
  pool->run(static_cast<int>(parts), [&](int) {
    for (std::size_t begin; (begin = next.fetch_add(chunk, std::memory_order_relaxed)) < n;)
      skin(a, begin, std::min(n, begin + chunk));
  });
  return true;
}

}  // namespace skinlab
