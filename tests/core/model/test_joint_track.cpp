// Tracked clips (channels with their own key times) and poses with scale.
#include <catch2/catch.hpp>

#include "core/model/cylinder.hpp"
#include "core/model/joint_track.hpp"
#include "core/anim/pose.hpp"

using namespace skinlab;

namespace {
void require_vec(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
  INFO("got (" << a.x << ", " << a.y << ", " << a.z << ") expected (" << b.x << ", " << b.y << ", " << b.z << ")");
  REQUIRE(glm::length(a - b) < eps);
}
}  // namespace

TEST_CASE("each channel interpolates between its own keys", "[track]") {
  JointTrack t;
  t.translation = {{0.0f, 2.0f}, {{0, 0, 0}, {4, 0, -2}}};
  t.rotation = {{0.0f, 1.0f, 3.0f}, {axis_angle({0, 0, 1}, 0), axis_angle({0, 0, 1}, 90), -axis_angle({0, 0, 1}, 150)}};
  t.scale = {{1.0f}, {{2, 2, 2}}};
  require_vec(sample_translation(t.translation, 0.5f), {1, 0, -0.5f});  // a quarter of the way
  require_vec(sample_translation(t.translation, 5.0f), {4, 0, -2});     // held after the last key
  require_vec(sample_translation(t.translation, -1.0f), {0, 0, 0});     // held before the first
  // Rotation keys at 0, 1, 3 s: at 2 s half way from 90 to 150 degrees (short way despite the sign).
  REQUIRE(rotation_angle_degrees(sample_rotation(t.rotation, 2.0f)) == Approx(120.0f).epsilon(1e-4));
  REQUIRE(rotation_angle_degrees(sample_rotation(t.rotation, 0.5f)) == Approx(45.0f).epsilon(1e-4));
  require_vec(sample_scale(t.scale, 7.0f), {2, 2, 2});
  require_vec(sample_scale(Keyframes<glm::vec3>{}, 1.0f), {1, 1, 1});
}

TEST_CASE("a tracked clip is sampled at frame / fps and wraps at its duration", "[track]") {
  Clip clip;
  clip.name = "move";
  clip.fps = 10.0f;
  clip.joint_count = 1;
  clip.track_duration = 2.0f;
  clip.tracks.resize(1);
  clip.tracks[0].translation = {{0.0f, 2.0f}, {{0, 0, 0}, {10, 0, 0}}};
  REQUIRE(clip.tracked());
  REQUIRE(clip.key_count() == 21);
  REQUIRE(clip.duration() == 2.0f);
  std::vector<RigidFrame> out(1);
  sample(clip, 5.0, ClipEnd::clamp, out);  // 0.5 s
  require_vec(out[0].translation, {2.5f, 0, 0});
  sample(clip, 25.0, ClipEnd::loop, out);  // 2.5 s wraps to 0.5 s
  require_vec(out[0].translation, {2.5f, 0, 0});
  sample(clip, 25.0, ClipEnd::clamp, out);  // held at 2 s
  require_vec(out[0].translation, {10, 0, 0});
}

TEST_CASE("a scaled parent scales its child's offset and the skinning matrices", "[track][pose]") {
  // Two joints: the root scaled by 2, the child 5 units up +z from it.
  Model model;
  model.skeleton.parents = {-1, 0};
  model.skeleton.names = {"root", "child"};
  model.bind_global = {RigidFrame{}, RigidFrame{{1, 0, 0, 0}, {0, 0, 5}}};
  compute_inverse_bind(model);
  model.has_scale = true;
  Clip clip;
  clip.name = "grow";
  clip.joint_count = 2;
  clip.track_duration = 1.0f;
  clip.tracks.resize(2);
  clip.tracks[0].scale = {{0.0f}, {{2, 2, 2}}};
  clip.tracks[1].translation = {{0.0f}, {{0, 0, 5}}};
  model.clips = {clip};
  Pose pose;
  evaluate_pose(model, 0, 0.0, ClipEnd::clamp, pose);
  require_vec(pose.global[1].translation, {0, 0, 10});  // 2 x 5
  // S_1 = M_1 B_1^-1 takes the child's bind point (0, 0, 6) to 2 * (0,0,5) + 2 * (0,0,1).
  require_vec(glm::vec3(pose.skinning[1] * glm::vec4(0, 0, 6, 1)), {0, 0, 12});
  require_vec(glm::vec3(pose.skinning[0] * glm::vec4(1, 0, 0, 1)), {2, 0, 0});
  // The bind pose: every skinning matrix is the identity.
  evaluate_bind_pose(model, pose);
  REQUIRE(pose.skinning[1] == glm::mat4(1.0f));
}

TEST_CASE("keyed clips report unit scales", "[track]") {
  const Clip clip = cylinder_bend_clip(50);
  std::vector<glm::vec3> s(3, glm::vec3(7.0f));
  sample_scales(clip, 1.5, ClipEnd::clamp, s);
  for (const glm::vec3& v : s) REQUIRE(v == glm::vec3(1.0f));
}
