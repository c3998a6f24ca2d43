// The optimized skinning path allocates nothing per call, on one thread or split
// over a pool: counted by the replaced operator new of this executable.
#include <catch2/catch.hpp>

#include <vector>

#include "core/skin/fast_skinning.hpp"
#include "core/skin/skinning_spans.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/thread_pool.hpp"
#include "counting_new.hpp"
#include "skinning_runs.hpp"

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
  alloc_test::SkinningInputs in(n);
  ThreadPool pool(3);
  FastSkinningJob job;
  set_spans(job, in.rest_p, in.rest_n, in.weights, in.p, in.nn);
  job.skinning_matrices = in.matrices;
  job.pool = &pool;
  REQUIRE(job.validate());
  alloc_test::require_runs_allocate_nothing(job);
  REQUIRE(in.p[n - 1] == glm::vec3(1, 2, 3));  // identity matrices: the rest position
}
