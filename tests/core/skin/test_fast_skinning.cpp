// The optimized skinning path against the scalar reference (LinearBlendSkinningJob)
// on random data with a fixed seed, against a vertex worked out by hand, and the
// thread pool it splits over.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/skin/fast_skinning.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "core/skin/thread_pool.hpp"
#include "random_skin.hpp"

using namespace skinlab;
using skinlab::test::Data;
using skinlab::test::Matrices;
using skinlab::test::random_skin;

namespace {

struct Output {
  std::vector<glm::vec3> positions, normals;
};

Output reference(const Data& d, bool with_normals) {
  Output o{std::vector<glm::vec3>(d.rest_positions.size()), {}};
  if (with_normals) o.normals.resize(d.rest_positions.size());
  LinearBlendSkinningJob job;
  job.rest_positions = d.rest_positions;
  if (with_normals) job.rest_normals = d.rest_normals;
  job.joints = d.joints;
  job.weights = d.weights;
  job.skinning_matrices = d.matrices;
  job.positions = o.positions;
  job.normals = o.normals;
  REQUIRE(job.run());
  return o;
}

FastSkinningJob fast_job(const Data& d, Output& o, bool with_normals, ThreadPool* pool) {
  o.positions.assign(d.rest_positions.size(), glm::vec3(-7.0f));
  o.normals.assign(with_normals ? d.rest_positions.size() : 0, glm::vec3(-7.0f));
  FastSkinningJob job;
  job.rest_positions = d.rest_positions;
  if (with_normals) job.rest_normals = d.rest_normals;
  job.joints = d.joints;
  job.weights = d.weights;
  job.skinning_matrices = d.matrices;
  job.positions = o.positions;
  job.normals = o.normals;
  job.pool = pool;
  return job;
}

// How far two float evaluations of the same blend may differ, derived rather than
// tuned (the order of the sums, FMA contraction and the rsqrt step differ between the
// kernels, the reference and optimization levels). u = 2^-24, gamma(n) = n u / (1 - n u):
// a sum of n products computed in any order, with or without FMA, is within
// gamma(n) * sum |terms| of the exact sum (Higham, Accuracy and Stability, 3.1).
// - Blend: m = sum_i w_i S_i, six products an element: gamma(6) * sum_i w_i |S_i|.
// - Position p_k = sum_l m_kl r_l + m_k3 (four more terms): within gamma(10) * P_k of the
//   exact value, P_k = sum_i w_i (sum_l |S_i,kl| |r_l| + |S_i,k3|).
// - Normal before normalizing, n_k = sum_l m_kl r_l (three terms): gamma(9) * N_k, N_k
//   the same sum without the translation. Normalizing: |a/|a| - b/|b|| <= 2 |a - b| / |b|,
//   so the unit normal is within 2 gamma(9) |N| / |n| of the exact one (short blends
//   of diverging joints, |n| << 1, lose the most), plus its own rounding: the reference's
//   sqrt and division are within 4 u, the kernels' 12-bit rsqrt estimate (relative
//   error at most 1.5 * 2^-12) after one Newton step within 1.5 (1.5 * 2^-12)^2 + 4 u,
//   under 8 u.
// Two evaluations each within such a bound of the exact value: twice the first terms.
struct Bounds {
  float position, normal;
};

double gamma_n(int n) {
  const double u = std::ldexp(1.0, -24);
  return n * u / (1.0 - n * u);
}

Bounds derived_bounds(const Data& d, std::size_t v) {
  const double u = std::ldexp(1.0, -24);
  glm::dvec3 P(0.0), N(0.0), n(0.0);  // magnitudes, and the exact normal in double
  for (int i = 0; i < kMaxInfluences; ++i) {
    const double w = d.weights[kMaxInfluences * v + static_cast<std::size_t>(i)];
    const glm::dmat4 S(
        d.matrices[static_cast<std::size_t>(d.joints[kMaxInfluences * v + static_cast<std::size_t>(i)])]);
    for (int k = 0; k < 3; ++k) {
      double rotated_p = 0.0, rotated_n = 0.0;
      for (int l = 0; l < 3; ++l) {
        rotated_p += std::abs(S[l][k]) * std::abs(double{d.rest_positions[v][l]});
        rotated_n += std::abs(S[l][k]) * std::abs(double{d.rest_normals[v][l]});
        n[k] += w * S[l][k] * d.rest_normals[v][l];
      }
      P[k] += w * (rotated_p + std::abs(S[3][k]));
      N[k] += w * rotated_n;
    }
  }
  const double length = glm::length(n);
  const double normal = length > 0.0 ? 2.0 * (2.0 * gamma_n(9) * glm::length(N) / length) + (4.0 + 8.0) * u : 0.0;
  return {static_cast<float>(2.0 * gamma_n(10) * glm::length(P)), static_cast<float>(normal)};
}

// Every vertex within its derived bound of the reference (a vertex blended to a zero
// normal keeps its rest normal in both: bound 0).
void require_equal(const Output& got, const Output& want, const Data& d) {
  REQUIRE(got.positions.size() == want.positions.size());
  REQUIRE(got.normals.size() == want.normals.size());
  for (std::size_t v = 0; v < want.positions.size(); ++v) {
    const Bounds b = derived_bounds(d, v);
    const float e = glm::length(got.positions[v] - want.positions[v]);
    if (!(e <= b.position)) FAIL("vertex " << v << ": position error " << e << " above its bound " << b.position);
    if (want.normals.empty()) continue;
    const float en = glm::length(got.normals[v] - want.normals[v]);
    if (!(en <= b.normal)) FAIL("vertex " << v << ": normal error " << en << " above its bound " << b.normal);
  }
}

}  // namespace

TEST_CASE("fast skinning: one vertex worked out by hand", "[fast_skinning]") {
  // S0 moves by (2, 0, 0); S1 turns 90 degrees about z. Vertex (1, 0, 0), normal +x,
  // weights 0.25 and 0.75: p = 0.25 (3, 0, 0) + 0.75 (0, 1, 0) = (0.75, 0.75, 0);
  // n = normalize(0.25 (1, 0, 0) + 0.75 (0, 1, 0)) = (1, 3, 0) / sqrt(10).
  const std::vector<glm::mat4> m = {glm::translate(glm::mat4(1.0f), {2, 0, 0}),
                                    glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1})};
  const std::vector<glm::vec3> rest_p = {{1, 0, 0}}, rest_n = {{1, 0, 0}};
  const std::vector<std::int32_t> joints = {0, 1, 0, 0, 0, 0};
  const std::vector<float> weights = {0.25f, 0.75f, 0, 0, 0, 0};
  std::vector<glm::vec3> p(1), n(1);
  FastSkinningJob job;
  job.rest_positions = rest_p;
  job.rest_normals = rest_n;
  job.joints = joints;
  job.weights = weights;
  job.skinning_matrices = m;
  job.positions = p;
  job.normals = n;
  REQUIRE(job.validate());
  REQUIRE(job.run());
  REQUIRE(p[0].x == Approx(0.75f).margin(1e-6));
  REQUIRE(p[0].y == Approx(0.75f).margin(1e-6));
  REQUIRE(p[0].z == Approx(0.0f).margin(1e-6));
  REQUIRE(n[0].x == Approx(1.0f / std::sqrt(10.0f)).margin(1e-6));
  REQUIRE(n[0].y == Approx(3.0f / std::sqrt(10.0f)).margin(1e-6));
  REQUIRE(n[0].z == Approx(0.0f).margin(1e-6));
}

TEST_CASE("fast skinning equals the reference on every vertex", "[fast_skinning]") {
  // Counts around the four-vertex kernel (tails of 1-3), and above the size at
  // which run() splits the range over 2, 3 and 4 parts.
  const std::size_t split = FastSkinningJob::kMinVerticesPerPart;
  const std::size_t count =
      GENERATE_COPY(std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}, std::size_t{5}, std::size_t{7},
                    std::size_t{1001}, 2 * split + 1, 4 * split + 6);
  const Matrices kind = GENERATE(Matrices::rigid, Matrices::affine);
  const bool with_normals = GENERATE(true, false);
  const Data d = random_skin(count, 39, kind, 1234u + static_cast<unsigned>(count));
  const Output want = reference(d, with_normals);
  // Both builds of the kernel: the one this CPU runs and the portable one.
  for (const bool portable : {false, true}) {
    for (const int threads : {1, 2, 3, 4}) {
      INFO(count << " vertices, " << threads << " threads, normals " << with_normals << ", affine "
                 << (kind == Matrices::affine) << ", portable kernel " << portable);
      ThreadPool pool(threads);
      Output got;
      FastSkinningJob job = fast_job(d, got, with_normals, &pool);
      job.portable_only = portable;
      REQUIRE(job.validate());
      REQUIRE(job.run());
      require_equal(got, want, d);
    }
  }
}

TEST_CASE("fast skinning: more joints than the aligned copy holds, and odd vertex counts", "[fast_skinning]") {
  // 300 matrices: read where the caller keeps them (no 64-byte aligned copy); the
  // counts leave tails after the blocks of 64 and of 16 and of 4.
  const int joint_count = GENERATE(39, 300);
  const std::size_t count =
      GENERATE(std::size_t{63}, std::size_t{64}, std::size_t{65}, std::size_t{80}, std::size_t{127}, std::size_t{130});
  INFO(count << " vertices, " << joint_count << " joints");
  const Data d = random_skin(count, joint_count, Matrices::rigid, 77u + static_cast<unsigned>(count));
  Output got;
  REQUIRE(fast_job(d, got, true, nullptr).run());
  require_equal(got, reference(d, true), d);
  Output positions_only;
  REQUIRE(fast_job(d, positions_only, false, nullptr).run());
  require_equal(positions_only, reference(d, false), d);
}

TEST_CASE("fast skinning: blocks of sixteen vertices using fewer than six influences", "[fast_skinning]") {
  // Block b of 16 vertices uses slots 0 .. b % 6 only (the kernels blend just those);
  // every third vertex has its slot 0 at zero and its weight in the block's
  // last slot, so a block's count comes from its last non-zero slot, not its first.
  Data d = random_skin(16 * 13 + 5, 39, Matrices::affine, 2024u);
  for (std::size_t v = 0; v < d.rest_positions.size(); ++v) {
    const std::size_t used = 1 + (v / 16) % kMaxInfluences;
    float* w = &d.weights[kMaxInfluences * v];
    float sum = 0.0f;
    for (std::size_t i = 0; i < kMaxInfluences; ++i)
      sum += w[i] = i < used ? 0.1f + 0.2f * static_cast<float>(i) : 0.0f;
    if (v % 3 == 0 && used > 1) sum -= w[0], w[0] = 0.0f;
    for (std::size_t i = 0; i < kMaxInfluences; ++i) w[i] /= sum;
  }
  for (const bool with_normals : {true, false}) {
    for (const bool portable : {false, true}) {
      INFO("normals " << with_normals << ", portable kernel " << portable);
      Output got;
      FastSkinningJob job = fast_job(d, got, with_normals, nullptr);
      job.portable_only = portable;
      REQUIRE(job.run());
      require_equal(got, reference(d, with_normals), d);
    }
  }
}

TEST_CASE("fast skinning: a vertex whose weights are all zero keeps its rest normal", "[fast_skinning]") {
  const Data d = random_skin(9, 5, Matrices::rigid, 99u);  // vertex 3 has six zero weights
  Output got;
  REQUIRE(fast_job(d, got, true, nullptr).run());
  REQUIRE(got.positions[3] == glm::vec3(0.0f));
  REQUIRE(got.normals[3] == d.rest_normals[3]);
}

TEST_CASE("fast skinning: max_threads limits the parts, results unchanged", "[fast_skinning]") {
  const Data d = random_skin(3 * FastSkinningJob::kMinVerticesPerPart + 3, 12, Matrices::rigid, 7u);
  const Output want = reference(d, true);
  ThreadPool pool(3);
  for (const int max_threads : {0, 1, 2, 3, 8}) {
    Output got;
    FastSkinningJob job = fast_job(d, got, true, &pool);
    job.max_threads = max_threads;
    REQUIRE(job.run());
    require_equal(got, want, d);
  }
}

TEST_CASE("fast skinning: validation", "[fast_skinning]") {
  Data d = random_skin(10, 4, Matrices::rigid, 5u);
  Output o;
  SECTION("sizes that disagree: run() fails and writes nothing") {
    FastSkinningJob job = fast_job(d, o, true, nullptr);
    job.weights = job.weights.first(job.weights.size() - 1);
    REQUIRE_FALSE(job.validate_sizes());
    REQUIRE_FALSE(job.validate());
    REQUIRE_FALSE(job.run());
    for (const glm::vec3& p : o.positions) REQUIRE(p == glm::vec3(-7.0f));
    job = fast_job(d, o, true, nullptr);
    job.normals = job.normals.first(5);
    REQUIRE_FALSE(job.run());
    job = fast_job(d, o, true, nullptr);
    job.skinning_matrices = {};
    REQUIRE_FALSE(job.run());
  }
  SECTION("positions only: both normal spans empty") {
    FastSkinningJob job = fast_job(d, o, false, nullptr);
    REQUIRE(job.validate());
    job.rest_normals = d.rest_normals;  // normals in, none out
    REQUIRE_FALSE(job.validate_sizes());
  }
  SECTION("joint indices out of range: validate() reports them, run() reads the last matrix") {
    for (const std::int32_t bad : {4, 1000, -1}) {
      Data e = d;
      e.joints[6 * 2 + 0] = bad;
      e.weights[6 * 2 + 0] = 1.0f;
      for (int i = 1; i < 6; ++i) e.weights[6 * 2 + static_cast<std::size_t>(i)] = 0.0f;
      FastSkinningJob job = fast_job(e, o, true, nullptr);
      REQUIRE(job.validate_sizes());
      REQUIRE_FALSE(job.validate());
      REQUIRE(job.run());
      const glm::vec3 want = glm::vec3(e.matrices[3] * glm::vec4(e.rest_positions[2], 1.0f));
      REQUIRE(glm::length(o.positions[2] - want) < 1e-5f);
      // Every vertex, those sharing the bad one's batch of four included, as if the
      // index had been the last joint.
      Data clamped = e;
      clamped.joints[6 * 2 + 0] = 3;
      require_equal(o, reference(clamped, true), clamped);
    }
  }
  SECTION("joint indices out of range inside a block of 64 and in the tail after it") {
    Data e = random_skin(150, 4, Matrices::rigid, 6u);
    Data clamped = e;
    for (const std::size_t v : {std::size_t{70}, std::size_t{148}}) {
      e.joints[6 * v + 1] = v == 70 ? 9 : -3;
      clamped.joints[6 * v + 1] = 3;
      for (std::size_t i = 0; i < kMaxInfluences; ++i) e.weights[6 * v + i] = clamped.weights[6 * v + i] = i == 1;
    }
    FastSkinningJob job = fast_job(e, o, true, nullptr);
    REQUIRE_FALSE(job.validate());
    REQUIRE(job.run());
    require_equal(o, reference(clamped, true), clamped);
  }
  SECTION("no vertices") {
    Data e;
    Output none;
    REQUIRE(fast_job(e, none, true, nullptr).run());
  }
}

TEST_CASE("thread pool: each part runs once per run, many runs in a row", "[thread_pool]") {
  ThreadPool pool(3);
  REQUIRE(pool.size() == 3);
  std::atomic<int> calls[4] = {};
  for (int round = 0; round < 2000; ++round) {
    const int parts = 1 + round % 4;  // 4 is clamped to the pool's 3
    pool.run(parts, [&](int part) { calls[part].fetch_add(1); });
  }
  // parts 1, 2, 3, 3 (clamped) in turn, 500 rounds each.
  REQUIRE(calls[0] == 2000);
  REQUIRE(calls[1] == 1500);
  REQUIRE(calls[2] == 1000);
  REQUIRE(calls[3] == 0);
  REQUIRE(ThreadPool(0).size() == 1);
  REQUIRE(ThreadPool::hardware_threads() >= 1);
}
