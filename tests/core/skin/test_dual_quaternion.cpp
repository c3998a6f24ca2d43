// Dual quaternions and CPU dual quaternion skinning, checked against positions
// worked out by hand.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/model/cylinder.hpp"
#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/error.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "core/skin/skinning_spans.hpp"
#include "tests/alloc/counting_new.hpp"  // operator new counted (every form)

using namespace skinlab;

namespace {

void require_vec(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
  INFO("got (" << a.x << ", " << a.y << ", " << a.z << ") expected (" << b.x << ", " << b.y << ", " << b.z << ")");
  REQUIRE(glm::length(a - b) < eps);
}

RigidFrame frame(const glm::vec3& axis, float degrees, const glm::vec3& t) { return {axis_angle(axis, degrees), t}; }

const float kHalfSqrt3 = std::sqrt(3.0f) / 2.0f;

// One vertex with these (joint, weight) pairs, the rest of the row unused.
struct Row {
  std::int32_t joints[kMaxInfluences] = {0, 0, 0, 0, 0, 0};
  float weights[kMaxInfluences] = {0, 0, 0, 0, 0, 0};
};

}  // namespace

TEST_CASE("a rigid frame's dual quaternion moves points as the frame does", "[dual_quaternion]") {
  // 90 degrees about z, then (1, 2, 3): x -> y, then shifted.
  const RigidFrame f = frame({0, 0, 1}, 90, {1, 2, 3});
  const DualQuaternion d = to_dual_quaternion(f);
  require_vec(transform_point(d, {1, 0, 0}), {1, 3, 3});
  require_vec(transform_point(d, {0, 0, 2}), {1, 2, 5});
  require_vec(transform_vector(d, {1, 0, 0}), {0, 1, 0});
  require_vec(translation(d), {1, 2, 3});
  // A unit dual quaternion: |real| = 1, real . dual = 0.
  REQUIRE(glm::length(d.real) == Approx(1.0f));
  REQUIRE(std::fabs(glm::dot(d.real, d.dual)) < 1e-6f);
  const RigidFrame back = to_rigid_frame(d);
  require_vec(back.translation, f.translation);
  REQUIRE(std::fabs(glm::dot(back.rotation, f.rotation)) == Approx(1.0f));
}

TEST_CASE("the dual quaternion product composes frames, the conjugate inverts", "[dual_quaternion]") {
  // a * b: first b (90 degrees about z), then a (shift by x): (1, 0, 0) -> (0, 1, 0) -> (1, 1, 0).
  const RigidFrame a = frame({0, 0, 1}, 0, {1, 0, 0});
  const RigidFrame b = frame({0, 0, 1}, 90, {0, 0, 0});
  const DualQuaternion ab = to_dual_quaternion(a) * to_dual_quaternion(b);
  require_vec(transform_point(ab, {1, 0, 0}), {1, 1, 0});
  const RigidFrame f = frame({1, 2, 3}, 73, {-4, 5, 0.5f});
  const RigidFrame g = frame({0, 1, -1}, 151, {2, -1, 7});
  const DualQuaternion fg = to_dual_quaternion(f) * to_dual_quaternion(g);
  const glm::vec3 p(0.3f, -2.0f, 1.5f);
  require_vec(transform_point(fg, p), transform_point(f * g, p), 1e-4f);
  const DualQuaternion id = to_dual_quaternion(f) * conjugate(to_dual_quaternion(f));
  require_vec(transform_point(id, p), p);
  REQUIRE(id.real.w == Approx(1.0f));
}

TEST_CASE("normalization gives back the unit dual quaternion of a scaled one", "[dual_quaternion]") {
  const DualQuaternion d = to_dual_quaternion(frame({1, 1, 0}, 40, {3, 0, -2}));
  DualQuaternion scaled = 2.5f * d;
  scaled.dual += 0.1f * scaled.real;  // off the unit constraint along the real part
  const DualQuaternion n = normalize(scaled);
  REQUIRE(glm::length(n.real) == Approx(1.0f));
  REQUIRE(std::fabs(glm::dot(n.real, n.dual)) < 1e-6f);
  require_vec(transform_point(n, {1, 2, 3}), transform_point(d, {1, 2, 3}));
}

TEST_CASE("one joint with weight 1 moves a vertex exactly by its rigid transform", "[dual_quaternion][skinning]") {
  const RigidFrame f = frame({0, 0, 1}, 90, {1, 2, 3});
  const DualQuaternion dqs[3] = {DualQuaternion{}, DualQuaternion{}, to_dual_quaternion(f)};
  const glm::vec3 rest[2] = {{1, 0, 0}, {0, 0, 2}};
  const glm::vec3 rest_normals[2] = {{1, 0, 0}, {0, 1, 0}};
  // Weight 1 on joint 2 in slot 3, zeros elsewhere.
  std::int32_t joints[2 * kMaxInfluences] = {0, 0, 0, 2, 0, 0, 1, 2, 0, 0, 0, 0};
  float weights[2 * kMaxInfluences] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0};
  glm::vec3 out[2], out_normals[2];
  DualQuaternionSkinningJob job;
  job.rest_positions = rest;
  job.rest_normals = rest_normals;
  job.joints = joints;
  job.weights = weights;
  job.dual_quaternions = dqs;
  job.positions = out;
  job.normals = out_normals;
  REQUIRE(job.run());
  require_vec(out[0], {1, 3, 3}, 1e-6f);
  require_vec(out[1], {1, 2, 5}, 1e-6f);
  require_vec(out_normals[0], {0, 1, 0}, 1e-6f);
  require_vec(out_normals[1], {-1, 0, 0}, 1e-6f);
}

TEST_CASE("antipodal quaternions blend the short way", "[dual_quaternion][skinning]") {
  // 10 and 50 degrees about z, the second given as -q (the same rotation, the
  // other hemisphere). Half and half is 30 degrees; blending without alignment
  // would pass through the other side (the real parts nearly cancel).
  DualQuaternion a = to_dual_quaternion(frame({0, 0, 1}, 10, {0, 0, 0}));
  DualQuaternion b = to_dual_quaternion(frame({0, 0, 1}, 50, {0, 0, 0}));
  b = -1.0f * b;
  REQUIRE(glm::dot(a.real, b.real) < 0.0f);
  const DualQuaternion dqs[2] = {a, b};
  Row row;
  row.joints[0] = 0, row.weights[0] = 0.5f;
  row.joints[1] = 1, row.weights[1] = 0.5f;
  const DualQuaternion blend = blend_dual_quaternions(row.joints, row.weights, dqs);
  require_vec(transform_point(blend, {1, 0, 0}), {std::cos(glm::radians(30.0f)), 0.5f, 0});

  // Exactly opposite signs of one rotation: the blend is that rotation, not a zero real part.
  const DualQuaternion c = to_dual_quaternion(frame({1, 0, 0}, 70, {0, 2, 0}));
  const DualQuaternion same[2] = {c, -1.0f * c};
  const DualQuaternion d = blend_dual_quaternions(row.joints, row.weights, same);
  require_vec(transform_point(d, {0, 1, 0}), transform_point(c, {0, 1, 0}));
}

TEST_CASE("rotations are aligned to the hemisphere of the most-weighted joint", "[dual_quaternion][skinning]") {
  // 0, 120, 240 degrees about z, half-angles 0, 60, 120; weights 1/4, 1/4, 1/2 with
  // the heaviest in slot 2. Aligned to q(240) = (cos 120, sin 120 z): q(0) flips to
  // (-1, 0), q(120) = (1/2, sqrt3/2 z) stays (dot 1/2). The sum is
  // (-1/4 + 1/8 - 1/4, (sqrt3/8 + sqrt3/4) z) = (-3/8, 3 sqrt3/8 z): half-angle 120,
  // so the vertex turns by 240 degrees. (Aligned to q(0) instead, the sum would be
  // (5/8, -sqrt3/8 z), a turn of about -38 degrees.)
  const DualQuaternion dqs[3] = {to_dual_quaternion(frame({0, 0, 1}, 0, {0, 0, 0})),
                                 to_dual_quaternion(frame({0, 0, 1}, 120, {0, 0, 0})),
                                 to_dual_quaternion(frame({0, 0, 1}, 240, {0, 0, 0}))};
  Row row;
  row.joints[0] = 0, row.weights[0] = 0.25f;
  row.joints[1] = 1, row.weights[1] = 0.25f;
  row.joints[2] = 2, row.weights[2] = 0.5f;
  const DualQuaternion blend = blend_dual_quaternions(row.joints, row.weights, dqs);
  require_vec(transform_point(blend, {1, 0, 0}), {-0.5f, -kHalfSqrt3, 0});
}

TEST_CASE("dual quaternion skinning of the bent cylinder turns each ring about the joint",
          "[dual_quaternion][skinning][cylinder]") {
  // Joint 1 at (0, 0, 25) turned 60 degrees about x. Its skinning transform is a
  // rotation about the line through the joint along x, and the blend of it with
  // the identity at weight w is the rotation about that line by phi with
  // tan(phi / 2) = w sin 30 / (1 - w + w cos 30).
  const Model model = make_cylinder(CylinderParams{});
  Pose pose;
  evaluate_pose(model, 0, 2.0, ClipEnd::clamp, pose);
  std::vector<DualQuaternion> dqs;
  std::vector<glm::vec3> positions, normals;
  skin_dual_quaternion(model, pose, dqs, positions, normals);
  REQUIRE(dqs.size() == 3);
  float worst = 0.0f, worst_normal = 0.0f;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const glm::vec3 p = model.mesh.positions[v], n = model.mesh.normals[v];
    const float w = p.z / 50.0f;
    const float half = glm::radians(30.0f);
    const float phi = 2.0f * std::atan2(w * std::sin(half), 1.0f - w + w * std::cos(half));
    const auto rot = [&](glm::vec3 q) {
      return glm::vec3(q.x, q.y * std::cos(phi) - q.z * std::sin(phi), q.y * std::sin(phi) + q.z * std::cos(phi));
    };
    const glm::vec3 j(0, 0, 25);
    worst = std::fmax(worst, glm::length(positions[v] - (j + rot(p - j))));
    worst_normal = std::fmax(worst_normal, glm::length(normals[v] - rot(n)));
  }
  REQUIRE(worst < 1e-4f);
  REQUIRE(worst_normal < 1e-5f);
}

TEST_CASE("the dual quaternion skinning job validates its spans", "[dual_quaternion][skinning]") {
  const DualQuaternion dqs[1] = {DualQuaternion{}};
  const glm::vec3 rest[1] = {{1, 2, 3}};
  std::int32_t joints[kMaxInfluences] = {1, 0, 0, 0, 0, 0};  // joint 1 of 1
  float weights[kMaxInfluences] = {1, 0, 0, 0, 0, 0};
  glm::vec3 out[1] = {{9, 9, 9}};
  DualQuaternionSkinningJob job;
  job.rest_positions = rest;
  job.joints = joints;
  job.weights = weights;
  job.dual_quaternions = dqs;
  job.positions = out;
  REQUIRE_FALSE(job.validate());
  REQUIRE_FALSE(job.run());
  require_vec(out[0], {9, 9, 9});  // nothing written
  joints[0] = 0;
  REQUIRE(job.run());
  require_vec(out[0], {1, 2, 3});
  job.positions = {};
  REQUIRE_FALSE(job.validate());
}

TEST_CASE("skinning dual quaternions are S_j = T_j B_j^-1, as the matrices", "[dual_quaternion][skinning]") {
  const Model model = make_cylinder(CylinderParams{});
  Pose pose;
  evaluate_pose(model, 1, 1.5, ClipEnd::clamp, pose);  // twist, 90 degrees
  std::vector<DualQuaternion> dqs(3);
  skinning_dual_quaternions(model, pose, dqs);
  for (std::size_t j = 0; j < 3; ++j)
    for (const glm::vec3 p : {glm::vec3(4, 0, 10), glm::vec3(0, -4, 30), glm::vec3(1, 2, 50)})
      require_vec(transform_point(dqs[j], p), glm::vec3(pose.skinning[j] * glm::vec4(p, 1)), 1e-4f);
  // Joint 1 turns about the z axis itself: a pure rotation, no translation.
  require_vec(translation(dqs[1]), {0, 0, 0}, 1e-5f);
  REQUIRE(rotation_angle_degrees(dqs[1].real) == Approx(90.0f).margin(1e-3));
}

TEST_CASE("dual quaternion skinning refuses scaled joints and names them", "[dual_quaternion][skinning]") {
  REQUIRE_FALSE(why_not_rigid(to_mat4(frame({1, 2, 3}, 40, {5, 6, 7}))));
  glm::mat4 m = to_mat4(frame({0, 0, 1}, 30, {0, 0, 0}));
  m[1] *= 2.0f;
  const auto non_uniform = why_not_rigid(m);
  REQUIRE(non_uniform);
  REQUIRE(non_uniform->find("non-uniform scale") != std::string::npos);
  REQUIRE(non_uniform->find("1, 2, 1") != std::string::npos);
  glm::mat4 projective(1.0f);
  projective[0][3] = 0.5f;
  REQUIRE(why_not_rigid(projective)->find("not affine") != std::string::npos);
  glm::mat4 uniform(1.0f);
  uniform[0][0] = uniform[1][1] = uniform[2][2] = 1.5f;
  REQUIRE(why_not_rigid(uniform)->find("has a scale") != std::string::npos);
  glm::mat4 shear(1.0f);
  shear[1] = glm::vec4(glm::normalize(glm::vec3(1, 1, 0)), 0);
  REQUIRE(why_not_rigid(shear)->find("shear") != std::string::npos);
  glm::mat4 mirror(1.0f);
  mirror[0][0] = -1.0f;
  REQUIRE(why_not_rigid(mirror)->find("reflection") != std::string::npos);

  Model model = make_cylinder(CylinderParams{});
  Pose pose;
  evaluate_pose(model, 0, 1.0, ClipEnd::clamp, pose);
  REQUIRE_FALSE(dual_quaternion_refusal(model, pose));
  pose.skinning[2][0] *= 0.5f;  // as an imported model with scale would give
  const auto why = dual_quaternion_refusal(model, pose);
  REQUIRE(why);
  INFO(*why);
  REQUIRE(why->find("joint 'joint2' has a non-uniform scale") != std::string::npos);
  REQUIRE(why->find("--method lbs") != std::string::npos);
  std::vector<DualQuaternion> dqs;
  std::vector<glm::vec3> positions, normals;
  REQUIRE_THROWS_AS(skin_dual_quaternion(model, pose, dqs, positions, normals), Error);
  // Linear blend skinning takes the same pose.
  skin_linear_blend(model, pose, positions, normals);
  REQUIRE(positions.size() == model.mesh.vertex_count());
}

TEST_CASE("dual quaternion skinning allocates nothing per frame", "[dual_quaternion][skinning]") {
  const Model model = make_cylinder(CylinderParams{});
  Pose pose;
  evaluate_pose(model, 1, 2.5, ClipEnd::clamp, pose);
  std::vector<DualQuaternion> dqs(3);
  std::vector<glm::vec3> positions(model.mesh.vertex_count()), normals(model.mesh.vertex_count());
  DualQuaternionSkinningJob job;
  set_mesh_spans(job, model, positions, normals);
  job.dual_quaternions = dqs;
  alloc_test::allocations = 0;
  alloc_test::counting = true;
  skinning_dual_quaternions(model, pose, dqs);
  const bool ran = job.run();
  alloc_test::counting = false;
  REQUIRE(ran);
  REQUIRE(alloc_test::allocations == 0);
  // And the counter does count: the whole-model helper sizes its buffers.
  std::vector<DualQuaternion> fresh;
  std::vector<glm::vec3> p, n;
  alloc_test::counting = true;
  skin_dual_quaternion(model, pose, fresh, p, n);
  alloc_test::counting = false;
  REQUIRE(alloc_test::allocations > 0);
}

TEST_CASE("a joint's uniform scale rides in its dual quaternion and blends linearly", "[dual_quaternion][skinning]") {
  // S = 2 Rz(90) + (1, 2, 3): (1, 0, 0) -> 2 (0, 1, 0) + (1, 2, 3) = (1, 4, 3).
  glm::mat4 s = to_mat4(frame({0, 0, 1}, 90, {1, 2, 3}));
  s[0] *= 2.0f, s[1] *= 2.0f, s[2] *= 2.0f;
  REQUIRE_FALSE(why_not_similarity(s));
  REQUIRE(why_not_rigid(s));
  const DualQuaternion d = similarity_dual_quaternion(s);
  REQUIRE(scale_of(d) == Approx(2.0f));
  require_vec(translation(without_scale(d)), {1, 2, 3});
  require_vec(transform_point(without_scale(d), {1, 0, 0}), {1, 3, 3});  // the rigid part alone
  // A rigid frame far from the origin reads back scale 1 to float rounding, not
  // to |t| times it: the scale is the size of the real part, not real . dual.
  const DualQuaternion far = similarity_dual_quaternion(to_mat4(frame({1, 2, 3}, 70, {3000, -2000, 5000})));
  REQUIRE(std::fabs(scale_of(far) - 1.0f) < 1e-6f);
  REQUIRE(scale_of(-1.0f * d) == Approx(2.0f));  // the other hemisphere carries it too

  // A vertex on that joint alone: exactly S; its normal turned, still unit.
  const std::vector<glm::vec3> rest = {{1, 0, 0}}, rest_normal = {{1, 0, 0}};
  std::vector<glm::vec3> p(1), n(1);
  const std::vector<std::int32_t> joints = {1, 0, 0, 0, 0, 0};
  std::vector<float> weights = {1, 0, 0, 0, 0, 0};
  // Joint 0: a pure scale by 3 about the origin; joint 1: S above.
  glm::mat4 three(1.0f);
  three[0][0] = three[1][1] = three[2][2] = 3.0f;
  const std::vector<DualQuaternion> dqs = {similarity_dual_quaternion(three), d};
  DualQuaternionSkinningJob job;
  job.rest_positions = rest;
  job.rest_normals = rest_normal;
  job.joints = joints;
  job.weights = weights;
  job.dual_quaternions = dqs;
  job.positions = p;
  job.normals = n;
  REQUIRE(job.run());
  require_vec(p[0], {1, 4, 3});
  require_vec(n[0], {0, 1, 0});
  // Half on the pure scale by 3, half on the identity: scale 2, no motion, so
  // (1, 0, 0) -> (2, 0, 0), as linear blending gives (1/2 + 3/2).
  const std::vector<DualQuaternion> scale_and_identity = {similarity_dual_quaternion(three), DualQuaternion{}};
  const std::vector<std::int32_t> both = {0, 1, 0, 0, 0, 0};
  weights = {0.5f, 0.5f, 0, 0, 0, 0};
  job.joints = both;
  job.dual_quaternions = scale_and_identity;
  REQUIRE(job.run());
  require_vec(p[0], {2, 0, 0});
  require_vec(n[0], {1, 0, 0});
}

TEST_CASE("a model whose joints carry one uniform scale skins as the unscaled one, scaled",
          "[dual_quaternion][skinning]") {
  // Every S_j scaled by 2.5 about the origin, as an imported model's units would:
  // R (s x) + s t is s (R x + t), and dual quaternion blending commutes with it
  // (the translations scale, the rotations do not change), so each vertex lands
  // at 2.5 times where the rigid model puts it, with the same normal.
  CylinderParams params;
  params.weights = CylinderWeights::linear;
  const Model rigid = make_cylinder(params);
  Pose pose;
  evaluate_pose(rigid, rigid.find_clip("twist"), 1.5, ClipEnd::clamp, pose);  // 90 degrees
  std::vector<DualQuaternion> dqs;
  std::vector<glm::vec3> want_p, want_n, got_p, got_n;
  skin_dual_quaternion(rigid, pose, dqs, want_p, want_n);

  Model scaled = rigid;
  scaled.has_scale = true;  // its dual quaternions then come from S_j
  Pose scaled_pose = pose;
  for (glm::mat4& s : scaled_pose.skinning) s = glm::scale(glm::mat4(1.0f), glm::vec3(2.5f)) * s;
  REQUIRE_FALSE(dual_quaternion_refusal(scaled, scaled_pose));
  skin_dual_quaternion(scaled, scaled_pose, dqs, got_p, got_n);
  for (std::size_t v = 0; v < want_p.size(); v += 7) {
    require_vec(got_p[v], 2.5f * want_p[v], 1e-4f);
    require_vec(got_n[v], want_n[v], 1e-5f);
  }
  // A non-uniform scale on one joint is refused, by name, LBS still takes it.
  scaled_pose.skinning[1][2] *= 1.5f;
  const auto why = dual_quaternion_refusal(scaled, scaled_pose);
  REQUIRE(why);
  INFO(*why);
  REQUIRE(why->find("joint 'joint1' has a non-uniform scale") != std::string::npos);
  REQUIRE(why->find("at most a uniform scale") != std::string::npos);
  REQUIRE_THROWS_AS(skin_dual_quaternion(scaled, scaled_pose, dqs, got_p, got_n), Error);
  skin_linear_blend(scaled, scaled_pose, got_p, got_n);
}
