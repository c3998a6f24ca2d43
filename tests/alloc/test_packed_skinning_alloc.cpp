// The packed skinning job allocates nothing per call, on one thread or split over a
// pool (the builder, run once per model, does).
#include <catch2/catch.hpp>

#include <vector>

#include "core/model/skin_weights.hpp"
#include "core/skin/packed_skinning.hpp"
#include "core/skin/thread_pool.hpp"
#include "counting_new.hpp"

using namespace skinlab;
using skinlab::alloc_test::allocations_during;

TEST_CASE("packed skinning allocates nothing per call", "[alloc][fast_skinning]") {
  const std::size_t n = 3 * PackedSkinningJob::kMinVerticesPerPart + 3;
  std::vector<glm::vec3> rest_p(n, glm::vec3(1, 2, 3)), rest_n(n, glm::vec3(0, 0, 1)), p(n), nn(n);
  std::vector<std::int32_t> joints(n * kMaxInfluences);
  std::vector<float> weights(n * kMaxInfluences, 1.0f / kMaxInfluences);
  for (std::size_t i = 0; i < joints.size(); ++i) joints[i] = static_cast<std::int32_t>(i % 7);
  const std::vector<glm::mat4> matrices(7, glm::mat4(1.0f));
  const PackedSkinResult built = build_packed_skin(rest_p, rest_n, joints, weights);
  REQUIRE(built.error.empty());
  ThreadPool pool(3);
  PackedSkinningJob job{&built.skin, matrices, p, nn, &pool};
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
  REQUIRE(glm::length(p[n - 1] - glm::vec3(1, 2, 3)) < 1e-5f);  // identity matrices: the rest position
}
