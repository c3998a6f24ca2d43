// inspect's axis of a rotation (core/analysis/inspection.hpp's frame_numbers): a unit
// vector along the quaternion's vector part, whatever the quaternion's own length
// (a rounding away from 1, or a small turn whose w rounds to 1 in float).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/analysis/inspection.hpp"

using namespace skinlab;

TEST_CASE("frame_numbers: the axis is a unit vector along the rotation's axis", "[inspection]") {
  struct Case {
    glm::quat q;  // w, x, y, z
    glm::vec3 axis;
  };
  const float c = std::cos(0.3f), s = std::sin(0.3f);
  const Case cases[] = {
      {glm::quat(c, s, 0.0f, 0.0f), {1, 0, 0}},            // unit, 0.6 rad about +x
      {1.0003f * glm::quat(c, 0.0f, s, 0.0f), {0, 1, 0}},  // 3e-4 too long: sqrt(1 - w^2) gave 1.0003..
      {glm::quat(-c, 0.0f, 0.0f, -s), {0, 0, 1}},          // -q: the same turn, axis of the shorter
      {glm::quat(1.0f, 2e-4f, 0.0f, 0.0f), {1, 0, 0}},     // w rounds to 1: the vector part still says +x
      {glm::quat(0.99999994f, 0.0f, 1e-4f, 1e-4f), {0, std::sqrt(0.5f), std::sqrt(0.5f)}},
  };
  for (const Case& k : cases) {
    RigidFrame f;
    f.rotation = k.q;
    const FrameNumbers n = frame_numbers(f);
    INFO("q = (" << k.q.w << ", " << k.q.x << ", " << k.q.y << ", " << k.q.z << ")");
    CHECK(glm::length(n.axis) == Approx(1.0f).margin(1e-6));
    CHECK(glm::distance(n.axis, k.axis) < 1e-5f);
  }
  // No turn: +x by convention.
  const FrameNumbers none = frame_numbers(RigidFrame{});
  CHECK(none.axis == glm::vec3(1, 0, 0));
}
