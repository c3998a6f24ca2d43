// The packed skin (16-bit weights, 8-bit joints, palette and slot groups, 16-bit rest
// positions and normals in palettes) and its job: the builder's layouts worked out by
// hand, and every kernel (AVX-512, AVX2 under SKINLAB_NO_V4 in the
// packed_skinning.without_avx512 test, the portable loop) against a double-precision
// blend of the original float inputs, within a bound derived from the weights', the
// positions' and the normals' rounding and the float arithmetic.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model/skin_weights.hpp"
#include "app/cli/packed/packed_skin.hpp"
#include "app/cli/packed/packed_skinning.hpp"
#include "core/skin/thread_pool.hpp"
#include "tests/core/skin/random_skin.hpp"

using namespace skinlab;
using skinlab::test::Data;

namespace {

// The shared random data, with vertices 16 to 31 on one influence each (a group of one
// slot, its joints spread). With `palettes`, two groups in three draw their joints from
// three neighbours (a vertex then may name one joint twice), as a mesh's do: palette
// groups, the others slot groups.
Data random_skin(std::size_t n, int joint_count, bool affine, unsigned seed, bool palettes = false) {
  Data d = test::random_skin(n, joint_count, affine ? test::Matrices::affine : test::Matrices::rigid, seed);
  for (std::size_t v = 16; v < std::min<std::size_t>(n, 32); ++v)
    for (std::size_t i = 0; i < kMaxInfluences; ++i) d.weights[kMaxInfluences * v + i] = i == 0 ? 1.0f : 0.0f;
  if (!palettes) return d;
  for (std::size_t v = 0; v < n; ++v) {
    const std::size_t g = v / PackedSkin::kGroup;
    if (g % 3 == 2) continue;
    for (std::size_t i = 0; i < kMaxInfluences; ++i)
      d.joints[kMaxInfluences * v + i] =
          static_cast<std::int32_t>((3 * g + (v + i) % 3) % static_cast<std::size_t>(joint_count));
  }
  return d;
}

// How far packing may move a rest position or normal, an axis: none in a slot group; in
// a palette half a step of its box (extent / 65535, rounded), the float rounding of the
// step, of the FMA that decodes it; for normals half a step of max |n| / 32767.
struct Extent {
  glm::dvec3 position{0.0};  // of the vertex's group
  double normal = 0.0;       // its largest normal coordinate
};
Extent group_extent(const Data& d, std::size_t v) {
  const std::size_t first = v / PackedSkin::kGroup * PackedSkin::kGroup;
  const std::size_t end = std::min(first + PackedSkin::kGroup, d.rest_positions.size());
  glm::dvec3 lo(d.rest_positions[first]), hi = lo;
  Extent e;
  for (std::size_t u = first; u < end; ++u) {
    lo = glm::min(lo, glm::dvec3(d.rest_positions[u])), hi = glm::max(hi, glm::dvec3(d.rest_positions[u]));
    for (int c = 0; c < 3; ++c) e.normal = std::max(e.normal, std::abs(double{d.rest_normals[u][c]}));
  }
  e.position = hi - lo;
  return e;
}
void require_packing_error_bounded(const Data& d, const PackedSkin& skin, std::size_t v, bool with_normals) {
  const PackedVertex p = packed_vertex(skin, v);
  const Extent e = group_extent(d, v);
  const double u = std::ldexp(1.0, -24);
  for (int c = 0; c < 3; ++c) {
    const double dp = std::abs(double{p.position[c]} - d.rest_positions[v][c]);
    const double dn = with_normals ? std::abs(double{p.normal[c]} - d.rest_normals[v][c]) : 0.0;
    if (!p.palette) {
      REQUIRE(dp == 0.0);
      REQUIRE(dn == 0.0);
      continue;
    }
    REQUIRE(dp <= e.position[c] / 131070.0 + 4 * u * (e.position[c] + std::abs(double{d.rest_positions[v][c]})));
    REQUIRE(dn <= e.normal / 65534.0 + 4 * u * e.normal);
  }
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

// Vertex v in double with the original inputs, and how far the job may be from it.
// The job blends the decoded weights w'_j (a joint's weights added), the decoded rest
// position p' and normal n' (packed_vertex). Against sum_j w_j S_j p, that moves the
// position by at most sum_j |w'_j - w_j| |S_j p'| + sum_j w_j |S_j (p' - p)| (|S x|
// bounded by sum_l |S_kl| |x_l| (+ |S_k3|) a row), the blended normal likewise; the float
// arithmetic on w' adds gamma(10) P (a position row is ten products and sums; a
// palette's zero weights add exactly 0) and gamma(9) N (fast_skinning's test derives
// these); normalizing doubles the blended normal's error over |n| and adds 12 u
// (rsqrt14 and a Newton step, or the exact division).
struct Expected {
  glm::dvec3 position, normal;
  double position_bound, normal_bound;
};

Expected expected(const Data& d, const PackedSkin& skin, std::size_t v) {
  const PackedVertex packed = packed_vertex(skin, v);
  std::map<std::int32_t, double> original, decoded;  // a vertex's weight on each joint
  for (int i = 0; i < kMaxInfluences; ++i) {
    const std::size_t k = kMaxInfluences * v + static_cast<std::size_t>(i);
    if (d.weights[k] != 0.0f) original[d.joints[k]] += d.weights[k];
  }
  for (int i = 0; i < packed.pairs; ++i) decoded[packed.joints[i]] += packed.weights[i];
  for (const auto& [joint, w] : decoded) original.try_emplace(joint, 0.0);  // every joint of either
  const glm::dvec3 rest_p(d.rest_positions[v]), rest_n(d.rest_normals[v]);
  const glm::dvec3 stored_p(packed.position), stored_n(packed.normal);
  glm::dvec3 p(0.0), n(0.0), P_quantized(0.0), N_quantized(0.0), P_float(0.0), N_float(0.0);
  for (const auto& [joint, w] : original) {
    const auto found = decoded.find(joint);
    const double w_decoded = found == decoded.end() ? 0.0 : found->second;
    const double error = std::abs(w_decoded - w);
    const glm::dmat4 S(d.matrices[static_cast<std::size_t>(joint)]);
    for (int r = 0; r < 3; ++r) {
      double mp = std::abs(S[3][r]), mn = 0.0, moved_p = 0.0, moved_n = 0.0;
      for (int l = 0; l < 3; ++l) {
        p[r] += w * S[l][r] * rest_p[l] + (l == 0 ? w * S[3][r] : 0.0);
        n[r] += w * S[l][r] * rest_n[l];
        mp += std::abs(S[l][r]) * std::abs(stored_p[l]);
        mn += std::abs(S[l][r]) * std::abs(stored_n[l]);
        moved_p += std::abs(S[l][r]) * std::abs(stored_p[l] - rest_p[l]);
        moved_n += std::abs(S[l][r]) * std::abs(stored_n[l] - rest_n[l]);
      }
      P_quantized[r] += error * mp + w * moved_p, N_quantized[r] += error * mn + w * moved_n;
      P_float[r] += w_decoded * mp, N_float[r] += w_decoded * mn;
    }
  }
  const double u = std::ldexp(1.0, -24), length = glm::length(n);
  Expected e{p, length > 0.0 ? n / length : rest_n, 0.0, 0.0};
  e.position_bound = glm::length(P_quantized) + gamma_n(10) * glm::length(P_float) + 1e-30;
  const double blended = glm::length(N_quantized) + gamma_n(9) * glm::length(N_float);
  // Length 0: the job gives the rest normal as stored.
  e.normal_bound = length > 0.0 ? 2.0 * blended / length + 12.0 * u : glm::length(stored_n - rest_n);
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
    // The measure: within 1e-4 of the size (the data's diagonal, 20 sqrt 3).
    REQUIRE(ep <= 1e-4 * 20.0 * std::sqrt(3.0));
    if (got.normals.empty()) continue;
    const double en = glm::length(glm::dvec3(got.normals[v]) - e.normal);
    if (!(en <= e.normal_bound)) FAIL("vertex " << v << ": normal error " << en << " above " << e.normal_bound);
  }
}

}  // namespace

TEST_CASE("packed skin: palette groups worked out by hand", "[packed]") {
  // 17 vertices: two groups. Vertex 0: 0.25 on joint 1, 0.75 on joint 2 (65535 x:
  // 16383.75 and 49151.25, rounded 16384 and 49151, summing to 65535). Vertex 1: six
  // sixths (10922.5 each rounds to 10923, 65538 in all: the 3 over come off the first,
  // the largest: 10920). Vertex 2: 0.5 twice on joint 3 (one weight of 65535). The
  // others 1 on joint 0; vertex 16: 1 on joint 7, alone in group 1. Group 0 names
  // joints 0 to 5 (six, at most six a vertex: a palette pays), group 1 joint 7.
  const std::size_t n = 17;
  std::vector<glm::vec3> positions(n), normals(n, glm::vec3(0, 0, 1));
  // Group 0's box: x from 0 to 15 and z from -3 to 4.5 in 65535 steps (15 / 65535 and
  // 7.5 / 65535: vertex k's codes are 4369 k), y 2 throughout (step 0, code 0).
  for (std::size_t k = 0; k < n; ++k)
    positions[k] = glm::vec3(static_cast<float>(k), 2.0f, -3.0f + 0.5f * static_cast<float>(k));
  normals[1] = glm::vec3(0.6f, 0.0f, -0.8f);  // largest coordinate 1: steps of 1 / 32767
  SkinWeights w;
  w.resize(n);
  for (std::size_t v = 0; v < n; ++v) w.set(v, 0, 0, 1.0f);
  w.set(0, 0, 1, 0.25f);
  w.set(0, 1, 2, 0.75f);
  for (int i = 0; i < 6; ++i) w.set(1, i, i, 1.0f / 6.0f);
  w.set(2, 0, 3, 0.5f);
  w.set(2, 1, 3, 0.5f);
  w.set(16, 0, 7, 1.0f);
  const PackedSkinResult r = build_packed_skin(positions, normals, w.joints, w.weights);
  REQUIRE(r.error.empty());
  const PackedSkin& s = r.skin;
  REQUIRE(s.vertex_count == 17);
  REQUIRE(s.group_count() == 2);
  REQUIRE(s.shapes == std::vector<PackedSkin::GroupShape>{{6, true}, {1, true}});
  REQUIRE(s.joints_needed == 8);
  // Header, positions and normals (32 + 96 + 96 bytes), the joints' unit: 15 units, and
  // two a joint: 27 for group 0, 17 for group 1.
  REQUIRE(s.offsets == std::vector<std::uint32_t>{0, 27});
  REQUIRE(s.data.size() == 27 + 17);
  REQUIRE(s.bytes() == 44 * 16 + 2 * 2 + 2 * 4);
  // The record's bytes: the box, the codes, the palette.
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(s.data.data());
  PackedSkin::PaletteHeader h;
  std::memcpy(&h, bytes, sizeof h);
  REQUIRE(h.origin[0] == 0.0f);
  REQUIRE(h.origin[1] == 2.0f);
  REQUIRE(h.origin[2] == -3.0f);
  REQUIRE(h.step[0] == static_cast<float>(15.0 / 65535.0));
  REQUIRE(h.step[1] == 0.0f);
  REQUIRE(h.step[2] == static_cast<float>(7.5 / 65535.0));
  REQUIRE(h.normal_step == 1.0f / 32767.0f);
  std::uint16_t codes[48];
  std::int16_t normal_codes[48];
  std::memcpy(codes, bytes + PackedSkin::kPalettePositionsAt, sizeof codes);
  std::memcpy(normal_codes, bytes + PackedSkin::kPaletteNormalsAt, sizeof normal_codes);
  for (std::uint16_t k = 0; k < 16; ++k) {
    REQUIRE(codes[k] == 4369 * k);
    REQUIRE(codes[16 + k] == 0);
    REQUIRE(codes[32 + k] == 4369 * k);
  }
  REQUIRE(normal_codes[1] == 19660);    // 0.6 x 32767 = 19660.2
  REQUIRE(normal_codes[33] == -26214);  // -0.8 x 32767 = -26213.6
  REQUIRE(normal_codes[32] == 32767);
  REQUIRE(normal_codes[0] == 0);
  const std::uint8_t palette[6] = {0, 1, 2, 3, 4, 5};
  REQUIRE(std::memcmp(bytes + PackedSkin::kPaletteJointsAt, palette, 6) == 0);
  // Decoded as the kernels decode.
  const PackedVertex v0 = packed_vertex(s, 0), v1 = packed_vertex(s, 1), v2 = packed_vertex(s, 2),
                     v5 = packed_vertex(s, 5), v16 = packed_vertex(s, 16);
  REQUIRE(v0.palette);
  REQUIRE(v0.pairs == 2);
  REQUIRE(v0.blended == 6);
  REQUIRE(v0.joints[0] == 1);
  REQUIRE(v0.joints[1] == 2);
  REQUIRE(v0.weights[0] == 16384.0f / 65535.0f);
  REQUIRE(v0.weights[1] == 49151.0f / 65535.0f);
  REQUIRE(v1.pairs == 6);
  REQUIRE(v1.weights[0] == 10920.0f / 65535.0f);
  for (int i = 1; i < 6; ++i) REQUIRE(v1.weights[i] == 10923.0f / 65535.0f);
  REQUIRE(v1.normal == glm::vec3(19660.0f * h.normal_step, 0.0f, -26214.0f * h.normal_step));
  REQUIRE(v2.pairs == 1);
  REQUIRE(v2.joints[0] == 3);
  REQUIRE(v2.weights[0] == 1.0f);
  REQUIRE(v5.position == glm::vec3(std::fma(21845.0f, h.step[0], 0.0f), 2.0f, std::fma(21845.0f, h.step[2], -3.0f)));
  REQUIRE(v5.position.x == Approx(5.0f).margin(1e-6));
  REQUIRE(v5.position.z == Approx(-0.5f).margin(1e-6));
  REQUIRE(v16.pairs == 1);
  REQUIRE(v16.blended == 1);
  REQUIRE(v16.joints[0] == 7);
  REQUIRE(v16.weights[0] == 1.0f);
  REQUIRE(v16.position == glm::vec3(16, 2, 5));  // a box of one point: step 0, the origin
  REQUIRE(v16.normal == glm::vec3(0, 0, 1));
}

TEST_CASE("packed skin: a group over many joints keeps slots and float rest data", "[packed]") {
  // 16 vertices, vertex k on joint k; vertex 0 half on joint 0, half on joint 15: two
  // slots a vertex over 16 joints, where a palette would blend 16 joints a vertex.
  const std::size_t n = 16;
  std::vector<glm::vec3> positions(n), normals(n, glm::vec3(0, 1, 0));
  for (std::size_t k = 0; k < n; ++k) positions[k] = glm::vec3(0.1f * static_cast<float>(k), 1.0f / 3.0f, 7.0f);
  SkinWeights w;
  w.resize(n);
  for (std::size_t k = 0; k < n; ++k) w.set(k, 0, static_cast<std::int32_t>(k), 1.0f);
  w.set(0, 0, 0, 0.5f);
  w.set(0, 1, 15, 0.5f);
  const PackedSkinResult r = build_packed_skin(positions, normals, w.joints, w.weights);
  REQUIRE(r.error.empty());
  const PackedSkin& s = r.skin;
  REQUIRE(s.shapes == std::vector<PackedSkin::GroupShape>{{2, false}});
  REQUIRE(s.joints_needed == 16);
  // 16 x 24 floats of positions and normals (384 bytes) and 2 slots of 16 vertices at 3 bytes (96).
  REQUIRE(s.data.size() == 30);
  const PackedVertex v0 = packed_vertex(s, 0), v9 = packed_vertex(s, 9);
  REQUIRE_FALSE(v0.palette);
  REQUIRE(v0.pairs == 2);
  REQUIRE(v0.joints[0] == 0);
  REQUIRE(v0.joints[1] == 15);
  REQUIRE(v0.weights[0] == 32767.0f / 65535.0f);  // 32767.5 both, rounded up: 1 over, off the first
  REQUIRE(v0.weights[1] == 32768.0f / 65535.0f);
  REQUIRE(v9.pairs == 2);  // its slot 1 the padding
  REQUIRE(v9.joints[0] == 9);
  REQUIRE(v9.weights[1] == 0.0f);
  REQUIRE(v9.position == positions[9]);  // floats, unchanged
  REQUIRE(v9.normal == normals[9]);
}

TEST_CASE("packed skin: a group a palette's rounding would change keeps slots", "[packed]") {
  // Each group alone would be a palette (two joints), but: vertex 0 weighs 0.7 twice on
  // joint 0 (1.4, past unorm16's 1; the slots keep 0.7 and 0.7); coordinates near
  // FLT_MAX (a box whose top decodes past it, to infinity); an extent of 1e-35 (a
  // subnormal step). The last group, ordinary, is a palette.
  const std::size_t n = 64;
  std::vector<glm::vec3> positions(n), normals(n, glm::vec3(0, 0, 1));
  for (std::size_t k = 0; k < n; ++k) positions[k] = glm::vec3(0.25f * static_cast<float>(k % 16), 1.0f, 2.0f);
  for (std::size_t k = 16; k < 32; ++k) positions[k].x = k % 2 ? FLT_MAX : -FLT_MAX;
  for (std::size_t k = 32; k < 48; ++k) positions[k] = glm::vec3(k % 2 ? 1e-35f : 0.0f, 0.0f, 0.0f);
  SkinWeights w;
  w.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    w.set(k, 0, 0, 0.5f);
    w.set(k, 1, 1, 0.5f);
  }
  w.set(0, 0, 0, 0.7f);
  w.set(0, 1, 0, 0.7f);
  w.set(0, 2, 1, 0.2f);
  const PackedSkinResult r = build_packed_skin(positions, normals, w.joints, w.weights);
  REQUIRE(r.error.empty());
  REQUIRE(r.skin.shapes == std::vector<PackedSkin::GroupShape>{{3, false}, {2, false}, {2, false}, {2, true}});
  // Skinned by the identity: each vertex at its rest position times its weights' sum
  // (1.6 for vertex 0), finite.
  const std::vector<glm::mat4> identity(2, glm::mat4(1.0f));
  for (const bool portable : {false, true}) {
    std::vector<glm::vec3> p(n), nn(n);
    PackedSkinningJob job{SimdJob{}, &r.skin, identity, p, nn};
    job.portable_only = portable;
    REQUIRE(job.run());
    REQUIRE(p[0].y == Approx(1.6).epsilon(1e-4));
    for (std::size_t k = 1; k < n; ++k) {
      INFO("vertex " << k << ", portable " << portable);
      REQUIRE(std::isfinite(p[k].x));
      REQUIRE(p[k].x == Approx(positions[k].x).epsilon(1e-4).margin(1e-38));
      REQUIRE(nn[k] == glm::vec3(0, 0, 1));
    }
  }
}

TEST_CASE("packed skin: a palette pays for few joints a group, at most 16", "[packed]") {
  REQUIRE(palette_pays(1, 1));
  REQUIRE(palette_pays(6, 6));
  REQUIRE(palette_pays(16, 6));
  REQUIRE_FALSE(palette_pays(17, 6));
  REQUIRE_FALSE(palette_pays(16, 1));
}

TEST_CASE("packed skin: what cannot be packed is refused with a reason", "[packed]") {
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
  std::vector<glm::vec3> far = positions;
  far[1].y = INFINITY;
  REQUIRE(build_packed_skin(far, normals, w.joints, w.weights).error == "vertex 1: its position is not finite");
  std::vector<glm::vec3> bad_normals = normals;
  bad_normals[0].z = NAN;
  REQUIRE(build_packed_skin(positions, bad_normals, w.joints, w.weights).error == "vertex 0: its normal is not finite");
  REQUIRE_FALSE(build_packed_skin(positions, std::vector<glm::vec3>(1), w.joints, w.weights).error.empty());
  REQUIRE_FALSE(
      build_packed_skin(positions, normals, std::span(w.joints).first(6), std::span(w.weights).first(6)).error.empty());
}

TEST_CASE("packed skinning: one vertex worked out by hand", "[packed]") {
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
    PackedSkinningJob job{SimdJob{}, &r.skin, m, p, n};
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

TEST_CASE("packed skinning: every kernel within the weights' rounding of the double blend", "[packed]") {
  const std::size_t split = PackedSkinningJob::kMinVerticesPerPart;
  const std::size_t count = GENERATE_COPY(std::size_t{1}, std::size_t{5}, std::size_t{16}, std::size_t{17},
                                          std::size_t{33}, std::size_t{1001}, 2 * split + 5);
  const bool affine = GENERATE(false, true);
  const bool with_normals = GENERATE(true, false);
  const bool palettes_in_data = GENERATE(false, true);
  const Data d = random_skin(count, 39, affine, 4321u + static_cast<unsigned>(count), palettes_in_data);
  const PackedSkin skin = pack(d, with_normals);
  // Each vertex's decoded weights, a joint's added: every one within half a unit of its
  // float weight but the largest, which takes the rounding left over: at most one unit
  // a non-zero weight in all. The rest positions and normals within their rounding.
  std::size_t palettes = 0;
  for (std::size_t v = 0; v < count; ++v) {
    const PackedVertex p = packed_vertex(skin, v);
    palettes += p.palette;
    std::map<std::int32_t, double> original, decoded;
    double sum = 0.0, float_sum = 0.0, error = 0.0;
    for (int i = 0; i < p.pairs; ++i) sum += p.weights[i], decoded[p.joints[i]] += p.weights[i];
    for (int i = 0; i < kMaxInfluences; ++i) {
      const std::size_t k = kMaxInfluences * v + static_cast<std::size_t>(i);
      float_sum += d.weights[k];
      if (d.weights[k] != 0.0f) original[d.joints[k]] += d.weights[k];
    }
    for (const auto& [joint, w] : decoded) original.try_emplace(joint, 0.0);
    std::size_t weighed = 0;  // joints with a weight in either (not a slot group's padding)
    for (const auto& [joint, w] : original) {
      error += std::abs(decoded[joint] - w);
      weighed += w != 0.0 || decoded[joint] != 0.0;
    }
    REQUIRE(error <= static_cast<double>(weighed) / 65535.0 + 1e-7);
    // round(65535 x the float sum) / 65535 (1, or 0 for a row of zeros), up to float decoding.
    REQUIRE(sum == Approx(float_sum).margin(0.5 / 65535.0 + p.pairs * 1e-7));
    require_packing_error_bounded(d, skin, v, with_normals);
  }
  // Both shapes where the data has both (the palette data's third groups spread their joints).
  INFO(palettes << " of " << count << " vertices in palettes");
  if (palettes_in_data && count > 48) REQUIRE((palettes > 0 && palettes < count));
  if (palettes_in_data && count == 1001) REQUIRE(palettes >= 600);  // 42 of its 63 groups at least
  for (const bool portable : {false, true}) {
    for (const int threads : {1, 2, 3}) {
      INFO(count << " vertices, " << threads << " threads, normals " << with_normals << ", affine " << affine
                 << ", portable " << portable << ", palettes " << palettes_in_data);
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

TEST_CASE("packed skinning: zero weights, the last group's tail and validation", "[packed]") {
  const Data d = random_skin(21, 6, false, 11u);  // vertex 3: no weights; 21 = 16 + 5
  const PackedSkin skin = pack(d, true);
  for (const bool portable : {false, true}) {
    // Outputs inside larger arrays: nothing past the 21 vertices is written.
    std::vector<glm::vec3> positions(24, glm::vec3(-7.0f)), normals(24, glm::vec3(-7.0f));
    PackedSkinningJob job{SimdJob{}, &skin, d.matrices, std::span(positions).first(21), std::span(normals).first(21)};
    job.portable_only = portable;
    REQUIRE(job.run());
    REQUIRE(positions[3] == glm::vec3(0.0f));
    REQUIRE(normals[3] == packed_vertex(skin, 3).normal);  // the rest normal as stored
    REQUIRE(glm::length(normals[3] - d.rest_normals[3]) < 1e-4f);
    for (std::size_t v = 21; v < 24; ++v) REQUIRE((positions[v] == glm::vec3(-7.0f) && normals[v] == glm::vec3(-7.0f)));
  }
  std::vector<glm::vec3> p(21, glm::vec3(-7.0f)), n(21);
  PackedSkinningJob job{SimdJob{}, &skin, d.matrices, p, n};
  REQUIRE(job.validate());
  job.skinning_matrices = std::span(d.matrices).first(skin.joints_needed - 1);
  REQUIRE_FALSE(job.run());
  job = PackedSkinningJob{SimdJob{}, &skin, d.matrices, std::span(p).first(20), n};
  REQUIRE_FALSE(job.run());
  job = PackedSkinningJob{SimdJob{}, nullptr, d.matrices, p, n};
  REQUIRE_FALSE(job.run());
  for (const glm::vec3& q : p) REQUIRE(q == glm::vec3(-7.0f));
}

TEST_CASE("packed skinning: blended normals too short for rsqrt are divided exactly", "[packed]") {
  // Every joint a rotation about z by 90 degrees scaled by 1e-20: a blended normal of
  // length 1e-20, its square 1e-40 below FLT_MIN (a subnormal): the kernels divide by
  // the exact length there. Normal (1, 0, 0) turns to (0, 1, 0), whatever the scale.
  // All on joint 0 (a palette), or vertex k on joint k (a slot group over 16 joints).
  for (const bool palette : {true, false}) {
    const std::size_t n = 16;
    std::vector<glm::vec3> positions(n, glm::vec3(1, 2, 3)), normals(n, glm::vec3(1, 0, 0));
    SkinWeights w;
    w.resize(n);
    for (std::size_t k = 0; k < n; ++k) w.set(k, 0, palette ? 0 : static_cast<std::int32_t>(k), 1.0f);
    const std::vector<glm::mat4> m(n, 1e-20f * glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1}));
    const PackedSkinResult r = build_packed_skin(positions, normals, w.joints, w.weights);
    REQUIRE(r.error.empty());
    REQUIRE(r.skin.shapes[0].palette == palette);
    for (const bool portable : {false, true}) {
      INFO("palette " << palette << ", portable " << portable);
      std::vector<glm::vec3> p(n), nn(n);
      PackedSkinningJob job{SimdJob{}, &r.skin, m, p, nn};
      job.portable_only = portable;
      REQUIRE(job.run());
      for (std::size_t k = 0; k < n; ++k) {
        REQUIRE(nn[k].x == Approx(0.0).margin(1e-6));
        REQUIRE(nn[k].y == Approx(1.0).margin(1e-6));
        REQUIRE(nn[k].z == Approx(0.0).margin(1e-6));
        REQUIRE(glm::length(p[k]) < 1e-19f);
      }
    }
  }
}
