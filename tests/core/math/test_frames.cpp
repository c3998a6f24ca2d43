// Rigid frames, skeletons and interpolation against values derived by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/model/cylinder.hpp"
#include "core/math/interpolation.hpp"
#include "core/model/skeleton.hpp"

using namespace skinlab;

namespace {

void require_vec(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
  INFO("got (" << a.x << ", " << a.y << ", " << a.z << ") expected (" << b.x << ", " << b.y << ", " << b.z << ")");
  REQUIRE(glm::length(a - b) < eps);
}

// The angle of rotation about +x encoded by q (assumed to be about x).
float angle_about_x_degrees(const glm::quat& q) { return glm::degrees(2.0f * std::atan2(q.x, q.w)); }

}  // namespace

TEST_CASE("question 7: the cylinder's joints in global coordinates", "[skeleton]") {
  const std::vector<int> parents{-1, 0, 1};
  const std::vector<RigidFrame> local = cylinder_bind_pose(50.0f);
  require_vec(local[1].translation, {0, 0, 25});  // joint 1 relative to joint 0
  const std::vector<RigidFrame> global = local_to_global(parents, local);
  require_vec(global[0].translation, {0, 0, 0});
  require_vec(global[1].translation, {0, 0, 25});
  require_vec(global[2].translation, {0, 0, 50});  // joint 2 relative to joint 0
  for (const RigidFrame& g : global) REQUIRE(rotation_angle_degrees(g.rotation) == Approx(0.0f).margin(1e-4));
}

TEST_CASE("question 9: composing quaternions and translations", "[frame]") {
  // Parent: 90 degrees about z, then (1, 2, 3). Child: 90 degrees about x, then (1, 0, 0).
  const RigidFrame parent{axis_angle({0, 0, 1}, 90), {1, 2, 3}};
  const RigidFrame child{axis_angle({1, 0, 0}, 90), {1, 0, 0}};
  const RigidFrame g = parent * child;
  // t = t_p + q_p t_c = (1,2,3) + Rz90 (1,0,0) = (1,3,3).
  require_vec(g.translation, {1, 3, 3});
  // The child's point (0,1,0): Rx90 -> (0,0,1), +(1,0,0) -> (1,0,1); Rz90 -> (0,1,1), +(1,2,3) -> (1,3,4).
  require_vec(transform_point(g, {0, 1, 0}), {1, 3, 4});
  // q = q_p q_c: x -> Rz90 Rx90 x = Rz90 x = y; y -> Rz90 z = z; z -> Rz90 (-y) = x.
  require_vec(transform_vector(g, {1, 0, 0}), {0, 1, 0});
  require_vec(transform_vector(g, {0, 1, 0}), {0, 0, 1});
  require_vec(transform_vector(g, {0, 0, 1}), {1, 0, 0});
  // The 4x4 matrix agrees with the frame.
  const glm::vec4 m = to_mat4(g) * glm::vec4(0, 1, 0, 1);
  require_vec(glm::vec3(m), {1, 3, 4});
}

TEST_CASE("a frame times its inverse is the identity", "[frame]") {
  const RigidFrame f{glm::normalize(glm::quat(0.3f, -0.5f, 0.7f, 0.2f)), {4, -7, 2.5f}};
  for (const RigidFrame& id : {f * inverse(f), inverse(f) * f}) {
    require_vec(id.translation, {0, 0, 0});
    REQUIRE(rotation_angle_degrees(id.rotation) == Approx(0.0f).margin(0.05));
  }
  const std::vector<RigidFrame> pose{f, RigidFrame{axis_angle({0, 1, 0}, 40), {1, 1, 1}}};
  const std::vector<RigidFrame> ids = multiply(pose, inverse(pose));
  for (const RigidFrame& id : ids) require_vec(transform_point(id, {3, 5, -2}), {3, 5, -2}, 1e-4f);
}

TEST_CASE("inverse undoes a frame on points", "[frame]") {
  const RigidFrame f{axis_angle({1, 2, 3}, 70), {-3, 8, 1}};
  const glm::vec3 p(2, -1, 5);
  require_vec(transform_point(inverse(f), transform_point(f, p)), p, 1e-5f);
}

TEST_CASE("slerp at 0.25 from 30 to 60 degrees gives 37.5 degrees", "[interpolation]") {
  const glm::quat a = axis_angle({1, 0, 0}, 30), b = axis_angle({1, 0, 0}, 60);
  REQUIRE(angle_about_x_degrees(slerp_shortest(a, b, 0.25f)) == Approx(37.5f).epsilon(1e-5));
  REQUIRE(angle_about_x_degrees(slerp_shortest(a, b, 0.0f)) == Approx(30.0f).epsilon(1e-5));
  REQUIRE(angle_about_x_degrees(slerp_shortest(a, b, 1.0f)) == Approx(60.0f).epsilon(1e-5));
  const RigidFrame f = interpolate(RigidFrame{a, {0, 0, 0}}, RigidFrame{b, {4, 8, -4}}, 0.25f);
  require_vec(f.translation, {1, 2, -1});  // question 21: p = (1 - a) p1 + a p2
}

TEST_CASE("slerp across a sign-flipped quaternion takes the short way", "[interpolation]") {
  const glm::quat a = axis_angle({1, 0, 0}, 10);
  const glm::quat b = -axis_angle({1, 0, 0}, 20);  // the same rotation as +20 degrees
  const glm::quat mid = slerp_shortest(a, b, 0.5f);
  // The short way passes through 15 degrees; the long way would pass through 195.
  REQUIRE(rotation_angle_degrees(mid) == Approx(15.0f).epsilon(1e-4));
  REQUIRE(glm::length(mid) == Approx(1.0f).epsilon(1e-6));
  // Nearly parallel inputs fall back to a normalized lerp and stay unit length.
  const glm::quat c = axis_angle({0, 1, 0}, 0.01f);
  REQUIRE(glm::length(slerp_shortest(glm::quat(1, 0, 0, 0), c, 0.5f)) == Approx(1.0f).epsilon(1e-6));
}

TEST_CASE("global_to_local undoes local_to_global", "[skeleton]") {
  const std::vector<int> parents{-1, 0, 1, 0};
  const std::vector<RigidFrame> local{{axis_angle({0, 0, 1}, 30), {1, 2, 3}},
                                      {axis_angle({1, 0, 0}, 45), {0, 0, 25}},
                                      {axis_angle({0, 1, 0}, -60), {0, 4, 0}},
                                      {axis_angle({1, 1, 0}, 90), {2, 0, 0}}};
  const std::vector<RigidFrame> global = local_to_global(parents, local);
  std::vector<RigidFrame> back(local.size());
  global_to_local(parents, global, back);
  for (std::size_t j = 0; j < local.size(); ++j) {
    require_vec(back[j].translation, local[j].translation);
    REQUIRE(std::abs(glm::dot(back[j].rotation, local[j].rotation)) == Approx(1.0f).margin(1e-5));
  }
}

TEST_CASE("extract_bones gives one segment per non-root joint", "[skeleton]") {
  const std::vector<int> parents{-1, 0, 1};
  const std::vector<RigidFrame> global = local_to_global(parents, cylinder_bind_pose(50.0f));
  const std::vector<Bone> bones = extract_bones(parents, global);
  REQUIRE(bones.size() == 2);
  REQUIRE(bones[0].joint == 1);
  require_vec(bones[0].from, {0, 0, 0});
  require_vec(bones[0].to, {0, 0, 25});
  require_vec(bones[1].from, {0, 0, 25});
  require_vec(bones[1].to, {0, 0, 50});
}

TEST_CASE("parents must be -1 or an earlier joint", "[skeleton]") {
  REQUIRE_FALSE(validate_parents(std::vector<int>{-1, 0, 0, 2}));
  REQUIRE_FALSE(validate_parents(std::vector<int>{-1, -1}));
  const auto self = validate_parents(std::vector<int>{-1, 1});
  REQUIRE(self);
  REQUIRE(self->find("joint 1") != std::string::npos);
  REQUIRE(validate_parents(std::vector<int>{-1, 2, 0}));  // a later joint
  REQUIRE(validate_parents(std::vector<int>{-2}));
  Skeleton s{{-1, 0}, {"a"}};
  REQUIRE(validate(s));  // names and parents disagree in number
}
