#pragma once
// What the skinning jobs' allocation tests share: the same inputs (identity matrices,
// six equal weights over 7 joints, enough vertices for three parts and a tail of 3), and
// the check that run() allocates nothing, with the optimized and the portable kernel,
// on 1, 2 and 3 threads of a pool.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/skin_weights.hpp"
#include "counting_new.hpp"

namespace skinlab::alloc_test {

struct SkinningInputs {
  explicit SkinningInputs(std::size_t n)
      : rest_p(n, glm::vec3(1, 2, 3)), rest_n(n, glm::vec3(0, 0, 1)), p(n), nn(n), matrices(7, glm::mat4(1.0f)) {
    weights.resize(n);
    for (std::size_t v = 0; v < n; ++v)
      for (int i = 0; i < kMaxInfluences; ++i)
        weights.set(v, i, static_cast<int>((v * kMaxInfluences + static_cast<std::size_t>(i)) % 7),
                    1.0f / kMaxInfluences);
  }
  std::vector<glm::vec3> rest_p, rest_n, p, nn;
  SkinWeights weights;
  std::vector<glm::mat4> matrices;
};

// `job` (pool set) runs 20 times per kernel and thread count without allocating.
template <class Job>
void require_runs_allocate_nothing(Job& job) {
  for (const bool portable : {false, true}) {
    job.portable_only = portable;
    for (const int threads : {1, 2, 3}) {
      job.max_threads = threads;
      bool ok = true;
      const long count = allocations_during([&] {
        for (int call = 0; call < 20; ++call) ok = job.run() && ok;
      });
      INFO(threads << " threads, portable kernel " << portable);
      REQUIRE(ok);
      REQUIRE(count == 0);
    }
  }
}

}  // namespace skinlab::alloc_test
