#pragma once
// What the benchmarks (cmd_bench.cpp, bench_gpu.cpp) share: the median of timed runs.
#include <algorithm>
#include <vector>

namespace skinlab::cli {

// The median of `x` (not empty): the middle value, or the mean of the middle two.
inline double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

}  // namespace skinlab::cli
