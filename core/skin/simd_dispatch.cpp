#include "core/skin/simd_dispatch.hpp"

#include <cstdlib>

#include "core/skin/simd_targets.hpp"  // SKINLAB_SIMD_X86
#if SKINLAB_SIMD_X86
#include <cpuid.h>  // the x86-64-v3 features clang 14's __builtin_cpu_supports cannot name
#endif

namespace skinlab {

namespace {

#if SKINLAB_SIMD_X86
// Each feature of x86-64-v3 (and v2 below it), which the kernels' target lets the
// compiler use: clang 14's __builtin_cpu_supports takes no level names (gcc 12 does),
// nor "f16c", "lzcnt" or "movbe", read here from CPUID (leaf 1 ECX, leaf 0x80000001 ECX).
bool cpu_has_x86_64_v3() {
  unsigned eax = 0, ebx = 0, ecx1 = 0, ecx81 = 0, edx = 0;
  if (!__get_cpuid(1, &eax, &ebx, &ecx1, &edx) || !__get_cpuid(0x80000001, &eax, &ebx, &ecx81, &edx)) return false;
  const bool by_cpuid = (ecx1 & bit_F16C) && (ecx1 & bit_MOVBE) && (ecx81 & bit_LZCNT);
  return by_cpuid && __builtin_cpu_supports("sse3") && __builtin_cpu_supports("ssse3") &&
         __builtin_cpu_supports("sse4.1") && __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt") &&
         __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
         __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
}

// x86-64-v4: v3 and the AVX-512 subsets F, BW, CD, DQ and VL.
bool cpu_has_x86_64_v4() {
  return cpu_has_x86_64_v3() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
}

int level_of_this_cpu() {
  if (cpu_has_x86_64_v4() && !std::getenv("SKINLAB_NO_V4")) return 4;
  if (cpu_has_x86_64_v3()) return 3;
  return 0;
}
#else
int level_of_this_cpu() { return 0; }
#endif

}  // namespace

int x86_64_level() {
  static const int level = level_of_this_cpu();
  return level;
}

const char* simd_kernels_name() {
  switch (x86_64_level()) {
    case 4: return "x86-64-v4 (AVX-512)";
    case 3: return "x86-64-v3 (AVX2+FMA)";
    default: return "portable (the build's target)";
  }
}

}  // namespace skinlab
