// Additive layers: a delta taken against a reference and applied on a base.
#include <catch2/catch.hpp>

#include <cstring>

#include "core/anim/additive.hpp"

using namespace skinlab;

TEST_CASE("a full-weight delta turns the reference into the key", "[additive]") {
  const RigidFrame reference{axis_angle({0, 1, 0}, 20), {1, 2, 3}};
  const RigidFrame key{axis_angle({0, 1, 0}, 50), {1, 2, 5}};
  const RigidFrame d = additive_delta(reference, key);
  // Delta of a rotation about the same axis: 30 degrees; translation (0,0,2) seen from the reference.
  REQUIRE(rotation_angle_degrees(d.rotation) == Approx(30.0f).epsilon(1e-4));
  std::vector<RigidFrame> pose{reference};
  apply_additive(std::vector<RigidFrame>{d}, 1.0f, pose);
  REQUIRE(glm::length(pose[0].translation - key.translation) < 1e-5f);
  REQUIRE(std::abs(glm::dot(pose[0].rotation, key.rotation)) == Approx(1.0f).epsilon(1e-6));
  // Half weight: half the angle.
  REQUIRE(rotation_angle_degrees(scale_delta(d, 0.5f).rotation) == Approx(15.0f).epsilon(1e-4));
}

TEST_CASE("a zero-weight layer leaves the pose bit for bit", "[additive]") {
  std::vector<RigidFrame> pose{{glm::normalize(glm::quat(0.3f, 0.1f, -0.7f, 0.2f)), {0.1f, -3.7f, 2.2f}}};
  const std::vector<RigidFrame> before = pose;
  apply_additive(std::vector<RigidFrame>{{axis_angle({1, 0, 0}, 40), {1, 1, 1}}}, 0.0f, pose);
  REQUIRE(std::memcmp(pose.data(), before.data(), sizeof(RigidFrame)) == 0);
}
