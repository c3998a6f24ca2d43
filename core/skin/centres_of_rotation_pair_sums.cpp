#include "core/skin/centres_of_rotation_pair_sums.hpp"

#include <cstdint>
#include <cstring>

// The 32-byte vectors below only pass between always-inline functions of this
// file, never across a call, so the ABI the warning is about is never used.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace skinlab {

namespace {

#define SKINLAB_ALWAYS_INLINE inline __attribute__((always_inline))

// Four bins a step in GCC/clang vector types (AVX2 registers where the CPU has
// them, two SSE2 halves otherwise); the bins are padded to a multiple of four.
typedef double Vec4 __attribute__((vector_size(32)));
typedef std::uint64_t Bits4 __attribute__((vector_size(32)));

// exp(t), t <= 0, branch-free: t = k ln 2 + r with k = round(t / ln 2) (adding
// and taking away 1.5 2^52 rounds, and leaves k in the low bits of the sum),
// |r| <= ln 2 / 2, exp(r) by its Taylor series to r^9 (the rest is below
// 0.347^10 / 10! < 1e-11 relative), times 2^k built in the exponent bits.
template <class V, class B>
SKINLAB_ALWAYS_INLINE V exp_le0(const V& exponent) {
  constexpr double kLog2e = 1.4426950408889634, kLn2Hi = 0.6931471803691238, kLn2Lo = 1.9082149292705877e-10;
  constexpr double kShifter = 6755399441055744.0;  // 1.5 2^52
  const V t = exponent < -700.0 ? -700.0 : exponent;
  const V shifted = t * kLog2e + kShifter;
  const V k = shifted - kShifter;
  const V r = (t - k * kLn2Hi) - k * kLn2Lo;
  V e = r * (1.0 / 362880.0) + 1.0 / 40320.0;
  e = e * r + 1.0 / 5040.0;
  e = e * r + 1.0 / 720.0;
  e = e * r + 1.0 / 120.0;
  e = e * r + 1.0 / 24.0;
  e = e * r + 1.0 / 6.0;
  e = e * r + 0.5;
  e = e * r + 1.0;
  e = e * r + 1.0;
  // The low 12 bits of shifted are k's (two's complement): k + 1023 into the exponent.
  B bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  bits = (bits + 1023u) << 52;
  V scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return e * scale;
}

SKINLAB_ALWAYS_INLINE Vec4 load4(const double* p) {
  Vec4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

SKINLAB_ALWAYS_INLINE double lanes_sum(const Vec4& v) { return (v[0] + v[1]) + (v[2] + v[3]); }

SKINLAB_ALWAYS_INLINE PairSum lanes_sum(const Vec4& den, const Vec4& nx, const Vec4& ny, const Vec4& nz) {
  return {lanes_sum(den), lanes_sum(nx), lanes_sum(ny), lanes_sum(nz)};
}

template <bool kFirstOrder, bool kGradient>
SKINLAB_ALWAYS_INLINE PairSumGradient sum_bins(const PairBins& bins, double a, double b, double inv_sigma2) {
  const std::size_t n = bins.size();
  Vec4 den{}, nx{}, ny{}, nz{};
  Vec4 den_a{}, nx_a{}, ny_a{}, nz_a{}, den_b{}, nx_b{}, ny_b{}, nz_b{};
  for (std::size_t i = 0; i < n; i += 4) {
    const Vec4 x = load4(&bins.x[i]), y = load4(&bins.y[i]), p = load4(&bins.p[i]);
    const Vec4 mx = load4(&bins.mx[i]), my = load4(&bins.my[i]), mz = load4(&bins.mz[i]);
    const Vec4 d = a * y - b * x;
    const Vec4 e = exp_le0<Vec4, Bits4>(-d * d * inv_sigma2);
    // d/dd exp(-d^2 / sigma^2) = -2 d / sigma^2 exp(..)
    const Vec4 slope = (-2.0 * inv_sigma2) * d * e;
    den += e * p;
    if constexpr (kFirstOrder) {
      // num's first-order term: the slope times the bin's sum of (d_g - d) M_g.
      nx += e * mx + slope * (a * load4(&bins.gyx[i]) - b * load4(&bins.gxx[i]));
      ny += e * my + slope * (a * load4(&bins.gyy[i]) - b * load4(&bins.gxy[i]));
      nz += e * mz + slope * (a * load4(&bins.gyz[i]) - b * load4(&bins.gxz[i]));
    } else {
      nx += e * mx, ny += e * my, nz += e * mz;
    }
    if constexpr (kGradient) {
      // dd/da = y, dd/db = -x.
      const Vec4 sa = slope * y, sb = slope * x;
      den_a += sa * p, nx_a += sa * mx, ny_a += sa * my, nz_a += sa * mz;
      den_b -= sb * p, nx_b -= sb * mx, ny_b -= sb * my, nz_b -= sb * mz;
    }
  }
  PairSumGradient out;
  out.value = lanes_sum(den, nx, ny, nz);
  if constexpr (kGradient) {
    out.d_a = lanes_sum(den_a, nx_a, ny_a, nz_a);
    out.d_b = lanes_sum(den_b, nx_b, ny_b, nz_b);
  }
  return out;
}

template <bool kGradient>
SKINLAB_ALWAYS_INLINE PairSumGradient sum_any(const PairBins& bins, double a, double b, double inv_sigma2) {
  return bins.first_order() ? sum_bins<true, kGradient>(bins, a, b, inv_sigma2)
                            : sum_bins<false, kGradient>(bins, a, b, inv_sigma2);
}

PairSumGradient sum_portable(const PairBins& bins, double a, double b, double inv_sigma2, bool gradient) {
  return gradient ? sum_any<true>(bins, a, b, inv_sigma2) : sum_any<false>(bins, a, b, inv_sigma2);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SKINLAB_PAIR_SUMS_AVX2 1
__attribute__((target("avx2,fma"))) PairSumGradient sum_avx2(const PairBins& bins, double a, double b,
                                                             double inv_sigma2, bool gradient) {
  return gradient ? sum_any<true>(bins, a, b, inv_sigma2) : sum_any<false>(bins, a, b, inv_sigma2);
}

bool cpu_has_avx2_fma() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}
#else
#define SKINLAB_PAIR_SUMS_AVX2 0
#endif

PairSumGradient sum_chosen(const PairBins& bins, double a, double b, double inv_sigma2, bool gradient) {
#if SKINLAB_PAIR_SUMS_AVX2
  if (cpu_has_avx2_fma()) return sum_avx2(bins, a, b, inv_sigma2, gradient);
#endif
  return sum_portable(bins, a, b, inv_sigma2, gradient);
}

}  // namespace

PairSum sum_pair(const PairBins& bins, double a, double b, double inv_sigma2) {
  return sum_chosen(bins, a, b, inv_sigma2, false).value;
}

PairSumGradient sum_pair_gradient(const PairBins& bins, double a, double b, double inv_sigma2) {
  return sum_chosen(bins, a, b, inv_sigma2, true);
}

double exp_nonpositive(double t) {
  typedef double Vec1 __attribute__((vector_size(8)));
  typedef std::uint64_t Bits1 __attribute__((vector_size(8)));
  return exp_le0<Vec1, Bits1>(Vec1{t})[0];
}

}  // namespace skinlab
