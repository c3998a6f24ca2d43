// The optimized skinning path allocates nothing per call, on one thread or split
// over a pool: counted by the replaced operator new of this executable.
#include <catch2/catch.hpp>

#include <vector>

#include "core/skin/fast_skinning.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/thread_pool.hpp"
#include "counting_new.hpp"

using namespace skinlab;
using skinlab::alloc_test::allocations_during;

TEST_CASE("the allocation counter sees allocations, on other threads too", "[alloc]") {
  // ::operator new called directly: a new-expression could be optimized away.
  REQUIRE(allocations_during([] { ::operator delete(::operator new(16)); }) == 1);
  ThreadPool pool(3);
  REQUIRE(allocations_during([&] { pool.run(3, [](int) { ::operator delete(::operator new(8)); }); }) == 3);
}

TEST_CASE("fast skinning allocates nothing per call", "[alloc][fast_skinning]") {
  // Enough vertices for run() to split over all three parts, and a tail of 3.
  const std::size_t n = 3 * FastSkinningJob::kMinVerticesPerPart + 3;
  std::vector<glm::vec3> rest_p(n, glm::vec3(1, 2, 3)), rest_n(n, glm::vec3(0, 0, 1)), p(n), nn(n);
  std::vector<std::int32_t> joints(n * kMaxInfluences);
  std::vector<float> weights(n * kMaxInfluences, 1.0f / kMaxInfluences);
  for (std::size_t i = 0; i < joints.size(); ++i) joints[i] = static_cast<std::int32_t>(i % 7);
  const std::vector<glm::mat4> matrices(7, glm::mat4(1.0f));
  ThreadPool pool(3);
  FastSkinningJob job;
  job.rest_positions = rest_p;
  job.rest_normals = rest_n;
  job.joints = joints;
  job.weights = weights;
  job.skinning_matrices = matrices;
  job.positions = p;
  job.normals = nn;
  job.pool = &pool;
  REQUIRE(job.validate());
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
  REQUIRE(p[n - 1] == glm::vec3(1, 2, 3));  // identity matrices: the rest position
}
