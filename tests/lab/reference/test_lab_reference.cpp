// The reference in the lab's terms, against values derived by hand from the
// sheet (the cylinder of length 50, its 60 degree bend of figure 4).
#include <catch2/catch.hpp>

#include <cmath>

#include "lab/reference/lab_reference.hpp"

using namespace skinlab;
namespace ref = lab_reference;

namespace {

void check_near(const glm::vec3& got, const glm::vec3& expected) {
  INFO("got (" << got.x << ", " << got.y << ", " << got.z << ")");
  CHECK(glm::length(got - expected) < 1e-4f);
}

}  // namespace

TEST_CASE("reference: the cylinder's skeleton (Q7-Q10)", "[lab][reference]") {
  const lab::skeleton_geometry bind = ref::cylinder_bind_pose(50);
  REQUIRE(bind.size() == 3);
  check_near(bind[2].translation, {0, 0, 25});  // local to joint 1
  CHECK(ref::cylinder_parent_id() == lab::skeleton_parent_id{-1, 0, 1});
  const lab::skeleton_geometry global = ref::local_to_global(bind, ref::cylinder_parent_id());
  check_near(global[1].translation, {0, 0, 25});
  check_near(global[2].translation, {0, 0, 50});
  const std::vector<glm::vec3> bones = ref::extract_bones(global, ref::cylinder_parent_id());
  REQUIRE(bones.size() == 4);
  check_near(bones[1], {0, 0, 25});
  check_near(bones[2], {0, 0, 25});
}

TEST_CASE("reference: the bend's key 2 and figure 4's vertex (Q13, Q17-Q19)", "[lab][reference]") {
  const lab::skeleton_geometry key = ref::cylinder_animation(50)[2];
  // 60 degrees about x: (cos 30, sin 30, 0, 0).
  CHECK(key[1].rotation.w == Approx(std::cos(glm::radians(30.0f))));
  CHECK(key[1].rotation.x == Approx(0.5f));
  const lab::skeleton_parent_id parents = ref::cylinder_parent_id();
  const lab::skeleton_geometry s = ref::binded_skeleton(ref::local_to_global(key, parents),
                                                        ref::local_to_global(ref::cylinder_bind_pose(50), parents));
  // S_1 = T_1 B_1^-1: R60 about x, t = (0, 0, 25) - R60 (0, 0, 25) = (0, 25 sin 60, 25 - 25 cos 60).
  check_near(s[1].translation, {0, 25 * std::sin(glm::radians(60.0f)), 12.5f});
  lab::mesh_skinned tip;
  tip.positions = {{4, 0, 50}, {4, 0, 10}};
  tip.weights.resize(2);
  tip.weights[0].influences[0] = {1, 1.0f};
  tip.weights[1].influences[0] = {0, 1.0f};
  const std::vector<glm::vec3> p = ref::apply_skinning(tip, s);
  // 25 above joint 1, turned 60 degrees: (4, -25 sin 60, 25 + 25 cos 60); below it, unmoved.
  check_near(p[0], {4, -25 * std::sin(glm::radians(60.0f)), 37.5f});
  check_near(p[1], {4, 0, 10});
}

TEST_CASE("reference: weights, keys, interpolation (Q15-Q16, Q20-Q23, Q25)", "[lab][reference]") {
  lab::mesh_skinned m;
  m.positions = {{4, 0, 10}, {4, 0, 40}};
  const auto rigid = ref::rigid_weights(m, 50), linear = ref::linear_weights(m, 50);
  CHECK(rigid[0].influences[0].joint == 0);
  CHECK(rigid[1].influences[1].weight == 1.0f);  // slot 1 is joint 1's
  CHECK(linear[0].influences[1].weight == Approx(0.2f));
  CHECK(linear[1].influences[0].weight == Approx(0.2f));
  CHECK(ref::current_key(1999, 500, 4) == 3);
  CHECK(ref::current_key(2000, 500, 4) == 0);
  check_near(ref::lerp({0, 0, 0}, {4, 8, 12}, 0.25f), {1, 2, 3});
  const glm::quat q = ref::slerp(glm::quat(1, 0, 0, 0), -glm::angleAxis(glm::radians(80.0f), glm::vec3(1, 0, 0)), 0.5f);
  CHECK(std::fabs(q.w) == Approx(std::cos(glm::radians(20.0f))));  // 40 degrees: the short way
  const lab::skeleton_geometry loop = ref::pose_at(ref::cylinder_animation(50), ref::cylinder_parent_id(), 3, 0.5f);
  CHECK(std::fabs(loop[1].rotation.w) == Approx(std::cos(glm::radians(22.5f))));  // halfway from 90 back to 0
  lab::vertex_weight_parameter w;
  w.influences[0] = {0, 0.25f};
  w.influences[1] = {1, 0.75f};
  check_near(ref::weight_colour(w, {{1, 0, 0}, {0, 1, 0}}), {0.25f, 0.75f, 0});
}
