// Bone heat against what can be derived by hand: a two-bone bar whose equation is
// the 1D one with a closed-form solution, and the lab sheet's cylinder.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/analysis/deformation_measures.hpp"
#include "core/anim/pose.hpp"
#include "core/model/cylinder.hpp"
#include "core/rig/heat_diffusion.hpp"
#include "tests/core/rig/rig_cases.hpp"

using namespace skinlab;
using namespace rig_test;

// An open prism of 8 sides of radius r = 1 around the x axis from 0 to L = 30, rings
// h = 0.025 apart; bones 0 -> 1 from x = 0 to 15 and 1 -> 2 from 15 to 30. Every
// vertex is r from the axis and sees it, so H = c / r^2 everywhere; each side is a
// flat strip of right triangles, whose cotangent Laplacian on a function of x is the
// 3-point second difference; the open ends are free. So w_0 solves
//   -w'' + k^2 w = k^2 p,  k = sqrt(c) / r,  p = 1 for x < 15, 1/2 at 15 (a tie), 0 beyond,
// which on a bar long against 1/k is
//   w_0 = 1 - e^(-k (15 - x)) / 2  for x <= 15,   e^(-k (x - 15)) / 2  beyond,
// up to the second difference's error, (k h)^2 / 24 of the exponent (below 2e-5 here).
TEST_CASE("bone heat on a two-bone bar is the 1D closed-form solution within 1e-4", "[rig][heat]") {
  constexpr int kSides = 8, kRings = 1201;
  constexpr double kLength = 30.0, kMiddle = 15.0, kRadius = 1.0;
  RigCase c;
  c.joint(-1, {0.0f, 0.0f, 0.0f});
  c.joint(0, {static_cast<float>(kMiddle), 0.0f, 0.0f});
  c.joint(1, {static_cast<float>(kLength), 0.0f, 0.0f});
  for (int i = 0; i < kRings; ++i)
    for (int s = 0; s < kSides; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSides;
      add_vertex(c.mesh,
                 glm::vec3(static_cast<float>(kLength * i / (kRings - 1)), static_cast<float>(kRadius * std::cos(a)),
                           static_cast<float>(kRadius * std::sin(a))));
    }
  for (int i = 0; i + 1 < kRings; ++i)
    for (int s = 0; s < kSides; ++s) {
      const auto at = [&](int ring, int side) { return static_cast<std::uint32_t>(ring * kSides + side % kSides); };
      c.mesh.indices.insert(c.mesh.indices.end(),
                            {at(i, s), at(i + 1, s), at(i + 1, s + 1), at(i, s), at(i + 1, s + 1), at(i, s + 1)});
    }
  const ComputedWeights w = c.weights(WeightMethod::heat);
  require_every_vertex_weighted(c.mesh, w.weights, 3);
  CHECK(w.report.direct == c.mesh.vertex_count());
  const double k = std::sqrt(kHeatC) / kRadius;
  std::size_t compared = 0;
  double worst = 0.0;
  for (std::size_t v = 0; v < c.mesh.vertex_count(); ++v) {
    const double x = c.mesh.positions[v].x;
    const double expected =
        x <= kMiddle ? 1.0 - 0.5 * std::exp(-k * (kMiddle - x)) : 0.5 * std::exp(-k * (x - kMiddle));
    // Where both weights are above the fade (keep_largest's kWeightFadeEnd), the row is the solution.
    if (expected < 0.06 || expected > 0.94) continue;
    worst = std::max(worst, std::fabs(weight_of(w.weights, v, 0) - expected));
    ++compared;
  }
  CHECK(compared > 80 * kSides);  // |x - 15| within ln(1 / 0.12) / k: 85 rings
  CHECK(worst <= 1e-4);
}

TEST_CASE("bone heat on the cylinder: monotone along the axis, symmetric about it, the bend as round as smooth's",
          "[rig][heat]") {
  const Model smooth = make_cylinder({.weights = CylinderWeights::smooth});
  Model heat = smooth;
  heat.weights = compute_weights(heat.mesh, heat.skeleton.parents, heat.bind_global, WeightMethod::heat, 2).weights;
  require_every_vertex_weighted(heat.mesh, heat.weights, 3);
  const CylinderParams p;
  const int ring = p.samples_around + 1;
  double previous_0 = 2.0, previous_12 = -1.0;
  for (int i = 0; i < p.samples_along; ++i) {
    const std::size_t first = static_cast<std::size_t>(i * ring);
    const double w0 = weight_of(heat.weights, first, 0);
    const double w12 = weight_of(heat.weights, first, 1) + weight_of(heat.weights, first, 2);
    // Along the axis: joint 0's share falls, that of joint 1 and its child (which moves
    // with it in the bend) rises.
    CHECK(w0 <= previous_0 + 1e-6);
    CHECK(w12 >= previous_12 - 1e-6);
    previous_0 = w0;
    previous_12 = w12;
    for (int k = 1; k < ring; ++k)  // about the axis: every vertex of a ring alike
      for (int j = 0; j < 3; ++j)
        CHECK(weight_of(heat.weights, first + static_cast<std::size_t>(k), j) ==
              Approx(weight_of(heat.weights, first, j)).margin(1e-5));
  }
  CHECK(weight_of(heat.weights, 0, 0) > 0.99);                             // the free end follows joint 0
  CHECK(weight_of(heat.weights, heat.mesh.vertex_count() - 1, 0) < 0.01);  // the other joint 1's
  // The bend at 90 degrees (the bend clip's key 3): the section at the middle joint.
  Pose pose;
  evaluate_pose(heat, heat.find_clip("bend"), 3.0, ClipEnd::clamp, pose);
  const DeformationMeasures a = measure_deformation(smooth, pose, SkinningMethod::linear_blend, 0.5f * p.length);
  const DeformationMeasures b = measure_deformation(heat, pose, SkinningMethod::linear_blend, 0.5f * p.length);
  REQUIRE(a.radius_ratio);
  REQUIRE(b.radius_ratio);
  CHECK(*b.radius_ratio >= *a.radius_ratio - 1e-6);
}
