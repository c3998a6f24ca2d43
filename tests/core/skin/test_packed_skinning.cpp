// The packed skin (16-bit weights, 8-bit joints, per-group influence counts) and its
// job: the builder's layout worked out by hand, and every kernel (AVX-512, AVX2 under
// SKINLAB_NO_V4 in the fast_skinning.without_avx512 test, the portable loop) against a
// double-precision blend of the original float weights, within a bound derived from
// the weights' rounding and the float arithmetic.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model/skin_weights.hpp"
#include "core/skin/packed_skin.hpp"
#include "core/skin/packed_skinning.hpp"
#include "core/skin/thread_pool.hpp"
#include "random_skin.hpp"

using namespace skinlab;
using skinlab::test::Data;

namespace {

// The shared random data, with vertices 16 to 31 on one influence each (a group of one slot).
Data random_skin(std::size_t n, int joint_count, bool affine, unsigned seed) {
  Data d = test::random_skin(n, joint_count, affine ? test::Matrices::affine : test::Matrices::rigid, seed);
  for (std::size_t v = 16; v < std::min<std::size_t>(n, 32); ++v)
    for (std::size_t i = 0; i < kMaxInfluences; ++i) d.weights[kMaxInfluences * v + i] = i == 0 ? 1.0f : 0.0f;
  return d;
}

PackedSkin pack(const Data& d, bool with_normals) {
  PackedSkinResult r = build_packed_skin(d.rest_positions, with_normals ? d.rest_normals : std::vector<glm::vec3>{},
                                         d.joints, d.weights);
  REQUIRE(r.error.empty());
  return std::move(r.skin);
}

double gamma_n(int n) {
  const double u = std::ldexp(1.0, -24);
  return n * u / (1.0 - n * u);
}

// Vertex v in double with the original weights, and how far the job may be from it:
// the decoded weights w'_i differ from w_i by d_i, which moves the position by at most
// sum_i |d_i| |S_i p| (|S_i p| bounded by sum_l |S_i,kl| |p_l| + |S_i,k3| a row) and the
// blended normal by sum_i |d_i| |S_i n|; the float arithmetic on w' adds gamma(10) P
// (a position row is ten products and sums) and gamma(9) N (fast_skinning's test
// derives these); normalizing doubles the blended normal's error over |n| and adds
// 12 u (rsqrt14 and a Newton step, or the exact division).
struct Expected {
  glm::dvec3 position, normal;
  double position_bound, normal_bound;
};

Expected expected(const Data& d, const PackedSkin& skin, std::size_t v) {
  const PackedVertex packed = packed_vertex(skin, v);
  glm::dvec3 p(0.0), n(0.0), P_quantized(0.0), N_quantized(0.0), P_float(0.0), N_float(0.0);
  for (int i = 0; i < kMaxInfluences; ++i) {
    const std::size_t k = kMaxInfluences * v + static_cast<std::size_t>(i);
    const double w = d.weights[k];
    if (w == 0.0) continue;
    // Slot s of the packed vertex holds the s-th non-zero weight (in order).
    int slot = 0;
    for (int e = 0; e < i; ++e) slot += d.weights[kMaxInfluences * v + static_cast<std::size_t>(e)] != 0.0f;
    REQUIRE(packed.joints[slot] == d.joints[k]);
    const double error = std::abs(double{packed.weights[slot]} - w);
    const glm::dmat4 S(d.matrices[static_cast<std::size_t>(d.joints[k])]);
    for (int r = 0; r < 3; ++r) {
      double mp = std::abs(S[3][r]), mn = 0.0;
      for (int l = 0; l < 3; ++l) {
        p[r] += w * S[l][r] * d.rest_positions[v][l] + (l == 0 ? w * S[3][r] : 0.0);
        n[r] += w * S[l][r] * d.rest_normals[v][l];
        mp += std::abs(S[l][r]) * std::abs(double{d.rest_positions[v][l]});
        mn += std::abs(S[l][r]) * std::abs(double{d.rest_normals[v][l]});
      }
      P_quantized[r] += error * mp, N_quantized[r] += error * mn;
      P_float[r] += double{packed.weights[slot]} * mp, N_float[r] += double{packed.weights[slot]} * mn;
    }
  }
  const double u = std::ldexp(1.0, -24), length = glm::length(n);
  Expected e{p, length > 0.0 ? n / length : glm::dvec3(d.rest_normals[v]), 0.0, 0.0};
  e.position_bound = glm::length(P_quantized) + gamma_n(10) * glm::length(P_float) + 1e-30;
  const double blended = glm::length(N_quantized) + gamma_n(9) * glm::length(N_float);
  e.normal_bound = length > 0.0 ? 2.0 * blended / length + 12.0 * u : 0.0;
  return e;
}

struct Output {
  std::vector<glm::vec3> positions, normals;
};

PackedSkinningJob packed_job(const PackedSkin& skin, const Data& d, Output& o, bool with_normals, ThreadPool* pool) {
  o.positions.assign(skin.vertex_count, glm::vec3(-7.0f));
  o.normals.assign(with_normals ? skin.vertex_count : 0, glm::vec3(-7.0f));
  PackedSkinningJob job;
  job.skin = &skin;
  job.skinning_matrices = d.matrices;
  job.positions = o.positions;
  job.normals = o.normals;
  job.pool = pool;
  return job;
}

void require_within_bounds(const Output& got, const Data& d, const PackedSkin& skin) {
  for (std::size_t v = 0; v < skin.vertex_count; ++v) {
    const Expected e = expected(d, skin, v);
    const double ep = glm::length(glm::dvec3(got.positions[v]) - e.position);
    if (!(ep <= e.position_bound)) FAIL("vertex " << v << ": position error " << ep << " above " << e.position_bound);
    // The measure: within 1e-4 of the size (the data spans 20 a side) plus |p|.
    REQUIRE(ep <= 1e-4 * (20.0 + glm::length(e.position)));
    if (got.normals.empty()) continue;
    const double en = glm::length(glm::dvec3(got.normals[v]) - e.normal);
    if (!(en <= e.normal_bound)) FAIL("vertex " << v << ": normal error " << en << " above " << e.normal_bound);
  }
}

}  // namespace

TEST_CASE("packed skin: groups, influence counts and 16-bit weights worked out by hand", "[fast_skinning][packed]") {
  // 17 vertices: two groups. Vertex 0: 0.25 on joint 1, 0.75 on joint 2 (65535 x:
  // 16383.75 and 49151.25, rounded 16384 and 49151, summing to 65535). Vertex 1: six
  // sixths (10922.5 each rounds to 10923, 65538 in all: the 3 over come off the first,
  // the largest: 10920). Vertex 16: 1 on joint 7 (65535), alone in group 1.
  const std::size_t n = 17;
  std::vector<glm::vec3> positions(n, glm::vec3(1, 2, 3)), normals(n, glm::vec3(0, 0, 1));
  SkinWeights w;
  w.resize(n);
  for (std::size_t v = 0; v < n; ++v) w.set(v, 0, 0, 1.0f);
  w.set(0, 0, 1, 0.25f);
  w.set(0, 1, 2, 0.75f);
  for (int i = 0; i < 6; ++i) w.set(1, i, i, 1.0f / 6.0f);
  w.set(16, 0, 7, 1.0f);
  const PackedSkinResult r = build_packed_skin(positions, normals, w.joints, w.weights);
  REQUIRE(r.error.empty());
  const PackedSkin& s = r.skin;
  REQUIRE(s.vertex_count == 17);
  REQUIRE(s.group_count() == 2);
  REQUIRE(s.influences == std::vector<std::uint8_t>{6, 1});
  REQUIRE(s.joints_needed == 8);
  // Group 0: 16 x 24 floats of positions and normals (384 bytes) and 6 slots of 16
  // vertices at 3 bytes (288): 42 units of 16 bytes; group 1: (384 + 48) / 16 = 27.
  REQUIRE(s.offsets == std::vector<std::uint32_t>{0, 42});
  REQUIRE(s.data.size() == 42 + 27);
  REQUIRE(s.bytes() == 69 * 16 + 2 + 2 * 4);
  const PackedVertex v0 = packed_vertex(s, 0), v1 = packed_vertex(s, 1), v16 = packed_vertex(s, 16);
  REQUIRE(v0.joints[0] == 1);
  REQUIRE(v0.joints[1] == 2);
  REQUIRE(v0.weights[0] == 16384.0f / 65535.0f);
  REQUIRE(v0.weights[1] == 49151.0f / 65535.0f);
  REQUIRE(v0.weights[2] == 0.0f);  // the padding slots
  REQUIRE(v0.slots == 6);
  REQUIRE(v1.weights[0] == 10920.0f / 65535.0f);
  for (int i = 1; i < 6; ++i) REQUIRE(v1.weights[i] == 10923.0f / 65535.0f);
  REQUIRE(v16.slots == 1);
  REQUIRE(v16.joints[0] == 7);
  REQUIRE(v16.weights[0] == 1.0f);
  REQUIRE(v16.position == glm::vec3(1, 2, 3));
  REQUIRE(v16.normal == glm::vec3(0, 0, 1));
}

TEST_CASE("packed skin: what cannot be packed is refused with a reason", "[fast_skinning][packed]") {
  std::vector<glm::vec3> positions(2, glm::vec3(0)), normals(2, glm::vec3(0, 0, 1));
  SkinWeights w;
  w.resize(2);
  w.set(0, 0, 0, 1.0f);
  w.set(1, 0, 0, 1.0f);
  REQUIRE(build_packed_skin(positions, normals, w.joints, w.weights).error.empty());
  SkinWeights bad = w;
  bad.set(1, 0, 256, 1.0f);
  REQUIRE(build_packed_skin(positions, normals, bad.joints, bad.weights).error ==
          "vertex 1: joint 256 does not fit in 8 bits");
  bad = w;
  bad.set(0, 1, 0, -0.5f);
  REQUIRE(build_packed_skin(positions, normals, bad.joints, bad.weights).error.find("vertex 0: weight") == 0);
  bad = w;
  bad.set(0, 1, 0, 1.5f);
  REQUIRE_FALSE(build_packed_skin(positions, normals, bad.joints, bad.weights).error.empty());
  REQUIRE_FALSE(build_packed_skin(positions, std::vector<glm::vec3>(1), w.joints, w.weights).error.empty());
  REQUIRE_FALSE(
      build_packed_skin(positions, normals, std::span(w.joints).first(6), std::span(w.weights).first(6)).error.empty());
}

TEST_CASE("packed skinning: one vertex worked out by hand", "[fast_skinning][packed]") {
  // S0 moves by (2, 0, 0); S1 turns 90 degrees about z. Vertex (1, 0, 0), normal +x,
  // weights 0.25 and 0.75, stored as 16384 / 65535 and 49151 / 65535 (a = 0.2500038,
  // b = 0.7499962): p = a (3, 0, 0) + b (0, 1, 0); n = (a, b, 0) / |(a, b)|.
  const std::vector<glm::mat4> m = {glm::translate(glm::mat4(1.0f), {2, 0, 0}),
                                    glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1})};
  const std::vector<glm::vec3> rest_p = {{1, 0, 0}}, rest_n = {{1, 0, 0}};
  const std::vector<std::int32_t> joints = {0, 1, 0, 0, 0, 0};
  const std::vector<float> weights = {0.25f, 0.75f, 0, 0, 0, 0};
  const PackedSkinResult r = build_packed_skin(rest_p, rest_n, joints, weights);
  REQUIRE(r.error.empty());
  const double a = 16384.0 / 65535.0, b = 49151.0 / 65535.0;
  for (const bool portable : {false, true}) {
    std::vector<glm::vec3> p(1), n(1);
    PackedSkinningJob job{&r.skin, m, p, n};
    job.portable_only = portable;
    REQUIRE(job.run());
    REQUIRE(p[0].x == Approx(3.0 * a).margin(1e-6));
    REQUIRE(p[0].y == Approx(b).margin(1e-6));
    REQUIRE(p[0].z == Approx(0.0).margin(1e-6));
    REQUIRE(n[0].x == Approx(a / std::hypot(a, b)).margin(1e-6));
    REQUIRE(n[0].y == Approx(b / std::hypot(a, b)).margin(1e-6));
    REQUIRE(n[0].z == Approx(0.0).margin(1e-6));
  }
}

TEST_CASE("packed skinning: every kernel within the weights' rounding of the double blend", "[fast_skinning][packed]") {
  const std::size_t split = PackedSkinningJob::kMinVerticesPerPart;
  const std::size_t count = GENERATE_COPY(std::size_t{1}, std::size_t{5}, std::size_t{16}, std::size_t{17},
                                          std::size_t{33}, std::size_t{1001}, 2 * split + 5);
  const bool affine = GENERATE(false, true);
  const bool with_normals = GENERATE(true, false);
  const Data d = random_skin(count, 39, affine, 4321u + static_cast<unsigned>(count));
  const PackedSkin skin = pack(d, with_normals);
  // Each vertex's decoded weights: every one within half a unit of its float weight but
  // the largest, which takes the rounding left over: at most slots / 65535 in all.
  for (std::size_t v = 0; v < count; ++v) {
    const PackedVertex p = packed_vertex(skin, v);
    double sum = 0.0, float_sum = 0.0, error = 0.0;
    for (int i = 0; i < p.slots; ++i) sum += p.weights[i];
    for (int i = 0, slot = 0; i < kMaxInfluences; ++i) {
      const float w = d.weights[kMaxInfluences * v + static_cast<std::size_t>(i)];
      float_sum += w;
      if (w != 0.0f) error += std::abs(double{p.weights[slot++]} - w);
    }
    REQUIRE(error <= p.slots / 65535.0 + 1e-7);
    // round(65535 x the float sum) / 65535 (1, or 0 for a row of zeros), up to float decoding.
    REQUIRE(sum == Approx(float_sum).margin(0.5 / 65535.0 + p.slots * 1e-7));
  }
  for (const bool portable : {false, true}) {
    for (const int threads : {1, 2, 3}) {
      INFO(count << " vertices, " << threads << " threads, normals " << with_normals << ", affine " << affine
                 << ", portable " << portable);
      ThreadPool pool(threads);
      Output got;
      PackedSkinningJob job = packed_job(skin, d, got, with_normals, &pool);
      job.portable_only = portable;
      REQUIRE(job.validate());
      REQUIRE(job.run());
      require_within_bounds(got, d, skin);
    }
  }
}

TEST_CASE("packed skinning: zero weights, the last group's tail and validation", "[fast_skinning][packed]") {
  const Data d = random_skin(21, 6, false, 11u);  // vertex 3: no weights; 21 = 16 + 5
  const PackedSkin skin = pack(d, true);
  for (const bool portable : {false, true}) {
    // Outputs inside larger arrays: nothing past the 21 vertices is written.
    std::vector<glm::vec3> positions(24, glm::vec3(-7.0f)), normals(24, glm::vec3(-7.0f));
    PackedSkinningJob job{&skin, d.matrices, std::span(positions).first(21), std::span(normals).first(21)};
    job.portable_only = portable;
    REQUIRE(job.run());
    REQUIRE(positions[3] == glm::vec3(0.0f));
    REQUIRE(normals[3] == d.rest_normals[3]);
    for (std::size_t v = 21; v < 24; ++v) REQUIRE((positions[v] == glm::vec3(-7.0f) && normals[v] == glm::vec3(-7.0f)));
  }
  std::vector<glm::vec3> p(21, glm::vec3(-7.0f)), n(21);
  PackedSkinningJob job{&skin, d.matrices, p, n};
  REQUIRE(job.validate());
  job.skinning_matrices = std::span(d.matrices).first(skin.joints_needed - 1);
  REQUIRE_FALSE(job.run());
  job = PackedSkinningJob{&skin, d.matrices, std::span(p).first(20), n};
  REQUIRE_FALSE(job.run());
  job = PackedSkinningJob{nullptr, d.matrices, p, n};
  REQUIRE_FALSE(job.run());
  for (const glm::vec3& q : p) REQUIRE(q == glm::vec3(-7.0f));
}
