// What the SIMD jobs share (simd_dispatch.hpp): the kernel chosen for the machine's
// level, and the split of a run over a pool, part counts worked out by hand.
#include <catch2/catch.hpp>

#include <cstring>
#include <mutex>
#include <utility>
#include <vector>

#include "core/skin/simd_dispatch.hpp"
#include "core/skin/thread_pool.hpp"

using namespace skinlab;

namespace {

// Each kernel call's range, and the part counts the chunk rule was asked for.
struct Calls {
  std::mutex mutex;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  std::vector<std::size_t> parts;
};

void run_split(const SimdJob& job, std::size_t vertices, std::size_t count, std::size_t chunk, Calls& calls) {
  job.split(
      vertices, count,
      [&](std::size_t parts) {
        calls.parts.push_back(parts);
        return chunk;
      },
      [&](std::size_t begin, std::size_t end) {
        const std::lock_guard<std::mutex> lock(calls.mutex);
        calls.ranges.emplace_back(begin, end);
      });
}

// The ranges cover [0, count) once each, `chunk` long but the last.
void require_chunks(Calls& calls, std::size_t count, std::size_t chunk) {
  std::vector<int> covered(count, 0);
  for (const auto& [begin, end] : calls.ranges) {
    REQUIRE(begin % chunk == 0);
    REQUIRE(end == std::min(count, begin + chunk));
    for (std::size_t i = begin; i < end; ++i) ++covered[i];
  }
  for (std::size_t i = 0; i < count; ++i) REQUIRE(covered[i] == 1);
  REQUIRE(calls.ranges.size() == (count + chunk - 1) / chunk);
}

}  // namespace

TEST_CASE("simd dispatch: the kernel for the machine's level, the portable one on request",
          "[simd_dispatch][fast_skinning]") {
  const int level = x86_64_level();
  REQUIRE((level == 0 || level == 3 || level == 4));
  SimdJob job;
  const int chosen = job.chosen(4, 3, 0);
  REQUIRE(chosen == level);
  const char* const names[] = {"portable (the build's target)", "x86-64-v3 (AVX2+FMA)", "x86-64-v4 (AVX-512)"};
  REQUIRE(std::strcmp(simd_kernels_name(), names[level == 0 ? 0 : level - 2]) == 0);
  job.portable_only = true;
  REQUIRE(job.chosen(4, 3, 0) == 0);
}

TEST_CASE("simd dispatch: a run splits one part per kMinVerticesPerPart vertices, at most the pool's",
          "[simd_dispatch]") {
  constexpr std::size_t kPart = SimdJob::kMinVerticesPerPart;
  ThreadPool pool(3);
  SimdJob job;
  job.pool = &pool;

  SECTION("under two parts' vertices: the whole range at once, no chunk rule") {
    Calls calls;
    run_split(job, 2 * kPart - 1, 1000, 7, calls);
    REQUIRE(calls.parts.empty());
    REQUIRE(calls.ranges == std::vector<std::pair<std::size_t, std::size_t>>{{0, 1000}});
  }
  SECTION("no pool: the calling thread, whatever the size") {
    job.pool = nullptr;
    Calls calls;
    run_split(job, 100 * kPart, 1000, 7, calls);
    REQUIRE(calls.parts.empty());
    REQUIRE(calls.ranges.size() == 1);
  }
  SECTION("two parts' vertices: two threads") {
    Calls calls;
    run_split(job, 2 * kPart, 1000, 64, calls);
    REQUIRE(calls.parts == std::vector<std::size_t>{2});
    require_chunks(calls, 1000, 64);
  }
  SECTION("many parts' vertices: the pool's three, or max_threads") {
    Calls calls;
    run_split(job, 10 * kPart, 1001, 100, calls);
    REQUIRE(calls.parts == std::vector<std::size_t>{3});
    require_chunks(calls, 1001, 100);
    Calls limited;
    job.max_threads = 2;
    run_split(job, 10 * kPart, 1001, 100, limited);
    REQUIRE(limited.parts == std::vector<std::size_t>{2});
    require_chunks(limited, 1001, 100);
  }
}
