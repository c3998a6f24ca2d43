// CPU linear blend skinning of the cylinder, checked against positions worked
// out by hand, and the validation of skin weights.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/model/cylinder.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/linear_blend_skinning.hpp"

using namespace skinlab;

namespace {

void require_vec(const glm::vec3& a, const glm::vec3& b, float eps = 2e-4f) {
  INFO("got (" << a.x << ", " << a.y << ", " << a.z << ") expected (" << b.x << ", " << b.y << ", " << b.z << ")");
  REQUIRE(glm::length(a - b) < eps);
}

// Vertex k of ring i in the default 40 x 40 cylinder (41 vertices a ring with the seam).
std::size_t vertex(int ring, int k) { return static_cast<std::size_t>(ring * 41 + k); }

struct Skinned {
  std::vector<glm::vec3> positions, normals;
};

Skinned skin_at_frame(CylinderWeights w, double frame) {
  CylinderParams p;
  p.weights = w;
  const Model model = make_cylinder(p);
  Pose pose;
  evaluate_pose(model, 0, frame, ClipEnd::clamp, pose);
  Skinned s;
  skin_linear_blend(model, pose, s.positions, s.normals);
  return s;
}

const float kSqrt3 = std::sqrt(3.0f);

}  // namespace

TEST_CASE("the cylinder mesh follows question 3", "[cylinder]") {
  const Mesh m = build_cylinder_mesh(4, 50, 40, 40);
  REQUIRE(m.vertex_count() == 40 * 41);
  REQUIRE(m.triangle_count() == 39 * 40 * 2);
  require_vec(m.positions[vertex(0, 0)], {4, 0, 0});
  require_vec(m.positions[vertex(39, 10)], {0, 4, 50});  // a quarter turn round, top ring
  require_vec(m.positions[vertex(13, 20)], {-4, 0, 50.0f / 3.0f});
  require_vec(m.normals[vertex(5, 30)], {0, -1, 0});
  // The first triangle's winding faces outwards (its normal agrees with the vertex normals).
  const glm::vec3 a = m.positions[m.indices[0]], b = m.positions[m.indices[1]], c = m.positions[m.indices[2]];
  REQUIRE(glm::dot(glm::cross(b - a, c - a), m.normals[m.indices[0]]) > 0.0f);
}

TEST_CASE("rigid weights at 60 degrees: each half follows one joint", "[skinning][cylinder]") {
  const Skinned s = skin_at_frame(CylinderWeights::rigid, 2.0);  // key 2: 60 degrees
  // Below z = 25 (ring 10, z = 12.82): joint 0, unmoved.
  require_vec(s.positions[vertex(10, 0)], {4, 0, 500.0f / 39.0f});
  // Top ring, (0, 4, 50): (0,0,25) + Rx60 (0, 4, 25) = (0, 2 - 12.5 sqrt3, 37.5 + 2 sqrt3).
  require_vec(s.positions[vertex(39, 10)], {0, 2 - 12.5f * kSqrt3, 37.5f + 2 * kSqrt3});
  // Ring 26 (z = 100/3), (4, 0, z): (4, -(25/3) sin60, 25 + (25/3) cos60).
  require_vec(s.positions[vertex(26, 0)], {4, -25 * kSqrt3 / 6, 25 + 25.0f / 6});
  // Normal (0, 1, 0) turned by 60 degrees about x.
  require_vec(s.normals[vertex(39, 10)], {0, 0.5f, kSqrt3 / 2}, 1e-5f);
}

TEST_CASE("linear weights at 60 degrees: w1 = z / L", "[skinning][cylinder]") {
  const Skinned s = skin_at_frame(CylinderWeights::linear, 2.0);
  // z = 0: w1 = 0, unmoved.
  require_vec(s.positions[vertex(0, 10)], {0, 4, 0});
  // z = 50: w1 = 1, fully joint 1 (as rigid).
  require_vec(s.positions[vertex(39, 10)], {0, 2 - 12.5f * kSqrt3, 37.5f + 2 * kSqrt3});
  // Ring 26, (4, 0, 100/3), w1 = 2/3:
  //   (1/3) (4, 0, 100/3) + (2/3) (4, -25 sqrt3 / 6, 175/6) = (4, -25 sqrt3 / 9, 275/9).
  require_vec(s.positions[vertex(26, 0)], {4, -25 * kSqrt3 / 9, 275.0f / 9});
}

TEST_CASE("frame 1.25 interpolates to 37.5 degrees", "[skinning][cylinder]") {
  const Skinned s = skin_at_frame(CylinderWeights::rigid, 1.25);
  const float a = glm::radians(37.5f);
  // Top ring, (0, 4, 50) -> (0, 4 cos a - 25 sin a, 25 + 4 sin a + 25 cos a).
  require_vec(s.positions[vertex(39, 10)],
              {0, 4 * std::cos(a) - 25 * std::sin(a), 25 + 4 * std::sin(a) + 25 * std::cos(a)});
}

TEST_CASE("the bind pose skins every vertex onto itself", "[skinning][cylinder]") {
  CylinderParams p;
  p.weights = CylinderWeights::smooth;
  const Model model = make_cylinder(p);
  Pose pose;
  evaluate_bind_pose(model, pose);
  std::vector<glm::vec3> pos, nrm;
  skin_linear_blend(model, pose, pos, nrm);
  for (std::size_t v = 0; v < pos.size(); ++v) REQUIRE(glm::length(pos[v] - model.mesh.positions[v]) < 1e-5f);
}

TEST_CASE("smooth weights blend over the band and stay rigid outside it", "[cylinder]") {
  const Mesh m = build_cylinder_mesh(4, 50, 8, 101);  // rings every 0.5
  const SkinWeights w = cylinder_weights(m, CylinderWeights::smooth, 50, 10);
  auto w1_at_ring = [&](int ring) { return w.weights[static_cast<std::size_t>(ring * 9) * kMaxInfluences + 1]; };
  REQUIRE(w1_at_ring(40) == 0.0f);              // z = 20: band starts at 20
  REQUIRE(w1_at_ring(50) == Approx(0.5f));      // z = 25: the centre
  REQUIRE(w1_at_ring(45) == Approx(0.15625f));  // s = 0.25: 3s^2 - 2s^3
  REQUIRE(w1_at_ring(60) == 1.0f);              // z = 30: band ends
}

TEST_CASE("weights are normalized to sum 1", "[weights]") {
  SkinWeights w;
  w.resize(2);
  w.set(0, 0, 0, 0.5f);
  w.set(0, 1, 2, 0.52f);  // sums to 1.02, like the course's cat
  w.set(1, 0, 1, 3.0f);
  REQUIRE_FALSE(validate_and_normalize(w, 3));
  REQUIRE(w.weights[0] == Approx(0.5f / 1.02f));
  REQUIRE(w.weights[1] == Approx(0.52f / 1.02f));
  REQUIRE(w.weights[6] == Approx(1.0f));
  REQUIRE(max_influences(w) == 2);
}

TEST_CASE("each invalid weight row is reported with its vertex", "[weights]") {
  auto error_for = [](int joint, float weight) {
    SkinWeights w;
    w.resize(3);
    for (std::size_t v = 0; v < 3; ++v) w.set(v, 0, 0, 1.0f);
    w.set(2, 1, joint, weight);
    const SkinWeights before = w;
    auto e = validate_and_normalize(w, 4);
    REQUIRE(std::memcmp(w.weights.data(), before.weights.data(), w.weights.size() * sizeof(float)) == 0);  // unchanged
    return e.value_or("");
  };
  REQUIRE(error_for(4, 0.5f).find("vertex 2: joint 4 is outside") == 0);
  REQUIRE(error_for(-1, 0.5f).find("vertex 2: joint -1 is outside") == 0);
  REQUIRE(error_for(1, -0.25f).find("negative") != std::string::npos);
  REQUIRE(error_for(1, std::numeric_limits<float>::quiet_NaN()).find("not a finite") != std::string::npos);
  REQUIRE(error_for(1, std::numeric_limits<float>::infinity()).find("not a finite") != std::string::npos);
  SkinWeights zero;
  zero.resize(1);
  REQUIRE(validate_and_normalize(zero, 1).value_or("").find("vertex 0: the weights sum to 0") == 0);
}

TEST_CASE("the skinning job refuses inconsistent inputs", "[skinning]") {
  const std::vector<glm::vec3> rest{{0, 0, 0}}, out_init{{9, 9, 9}};
  std::vector<glm::vec3> out = out_init;
  const std::vector<std::int32_t> joints{0, 0, 0, 0, 0, 3};
  const std::vector<float> weights{1, 0, 0, 0, 0, 0};
  const std::vector<glm::mat4> mats(2, glm::mat4(1.0f));
  LinearBlendSkinningJob job;
  job.rest_positions = rest;
  job.joints = joints;
  job.weights = weights;
  job.skinning_matrices = mats;
  job.positions = out;
  REQUIRE_FALSE(job.validate());  // joint 3 of 2 matrices
  REQUIRE_FALSE(job.run());
  REQUIRE(out == out_init);
}
