// What the viewer's lab mode asks of a loaded model (lab_model_request,
// app/viewer/lab_session.hpp): its own mesh, weights, parents and clip keys, its bind
// pose as frames local to the parents (which local_to_global gives back), each key
// round(1000 / fps) ms; and a clear refusal for a model the lab's frames cannot carry.
#include <catch2/catch.hpp>

#include <glm/gtc/quaternion.hpp>

#include "app/viewer/lab_session.hpp"
#include "core/model/cylinder.hpp"
#include "core/model/skeleton.hpp"
#include "gpu/palette.hpp"
#include "lab/reference/lab_types.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("the lab's request for a loaded model is the model's own, its bind pose made local") {
  Model m = make_cylinder(CylinderParams{});
  // A bind pose with a turn, so that local and global frames differ: the whole
  // skeleton turned 30 degrees about +y and moved.
  const RigidFrame turn{glm::angleAxis(glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f)), glm::vec3(1.0f, 2.0f, 3.0f)};
  for (RigidFrame& b : m.bind_global) b = turn * b;
  m.clips[0].fps = 24.0f;
  const LabModelRequest r = lab_model_request(m, 0);
  REQUIRE(r.refusal.empty());
  REQUIRE(r.request);
  const lab_host::ModelSceneRequest& q = *r.request;
  CHECK(q.parents == m.skeleton.parents);
  CHECK(q.mesh.positions == m.mesh.positions);
  REQUIRE(q.mesh.triangles.size() * 3 == m.mesh.indices.size());
  CHECK(q.mesh.triangles[1].y == m.mesh.indices[4]);
  REQUIRE(q.mesh.weights.size() == m.mesh.vertex_count());
  for (std::size_t v = 0; v < q.mesh.weights.size(); v += 97)
    for (int i = 0; i < kMaxInfluences; ++i) {
      const std::size_t at = v * kMaxInfluences + static_cast<std::size_t>(i);
      CHECK(q.mesh.weights[v].influences[static_cast<std::size_t>(i)].joint == m.weights.joints[at]);
      CHECK(q.mesh.weights[v].influences[static_cast<std::size_t>(i)].weight == m.weights.weights[at]);
    }
  // Joint 1's local frame is the joint's own offset from joint 0 (the turn cancels out).
  REQUIRE(q.bind_local.size() == 3);
  const std::vector<RigidFrame> global = local_to_global(q.parents, lab_reference::to_core(q.bind_local));
  for (std::size_t j = 0; j < 3; ++j) {
    CHECK(glm::length(global[j].translation - m.bind_global[j].translation) < 1e-4f);
    CHECK(std::abs(glm::dot(global[j].rotation, m.bind_global[j].rotation)) > 1.0f - 1e-6f);
  }
  CHECK(glm::length(q.bind_local[1].translation - glm::vec3(0.0f, 0.0f, 25.0f)) < 1e-4f);
  REQUIRE(q.animation.size() == static_cast<std::size_t>(m.clips[0].key_count()));
  for (int k = 0; k < m.clips[0].key_count(); ++k)
    for (int j = 0; j < 3; ++j) {
      const RigidFrame& f = m.clips[0].key(k)[static_cast<std::size_t>(j)];
      CHECK(q.animation[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)].rotation == f.rotation);
      CHECK(q.animation[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)].translation == f.translation);
    }
  CHECK(q.key_ms == 42);  // 1000 / 24 = 41.67
  REQUIRE(q.joint_colours.size() == 3);
  CHECK(q.joint_colours[2] == gpu::joint_colour(2));
}

TEST_CASE("the lab's keys of an imported file's clip (tracked) are the clip sampled at each frame") {
  // The cylinder's keyed clip as an importer gives it: one track per joint, a key at
  // k / fps s for each of its keys, the rotations of the keyed clip's.
  Model m = make_cylinder(CylinderParams{});
  const Clip keyed = m.clips[0];
  Clip tracked;
  tracked.name = keyed.name;
  tracked.fps = 30.0f;
  tracked.joint_count = keyed.joint_count;
  tracked.tracks.resize(static_cast<std::size_t>(keyed.joint_count));
  for (int k = 0; k < keyed.key_count(); ++k)
    for (int j = 0; j < keyed.joint_count; ++j) {
      JointTrack& t = tracked.tracks[static_cast<std::size_t>(j)];
      const RigidFrame& f = keyed.key(k)[static_cast<std::size_t>(j)];
      t.rotation.times.push_back(static_cast<float>(k) / 30.0f);
      t.rotation.values.push_back(f.rotation);
      t.translation.times.push_back(static_cast<float>(k) / 30.0f);
      t.translation.values.push_back(f.translation);
    }
  tracked.track_duration = static_cast<float>(keyed.key_count() - 1) / 30.0f;
  m.clips = {tracked};
  const LabModelRequest r = lab_model_request(m, 0);
  REQUIRE(r.request);
  // A key at each frame 0 .. duration * fps, the last at the clip's end.
  REQUIRE(r.request->animation.size() == static_cast<std::size_t>(keyed.key_count()));
  for (int k = 0; k < keyed.key_count(); ++k)
    for (int j = 0; j < keyed.joint_count; ++j) {
      const RigidFrame& f = keyed.key(k)[static_cast<std::size_t>(j)];
      const ::lab::joint_frame& got = r.request->animation[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
      CHECK(std::abs(glm::dot(got.rotation, f.rotation)) > 1.0f - 1e-6f);
      CHECK(glm::length(got.translation - f.translation) < 1e-5f);
    }
  CHECK(r.request->key_ms == 33);
}

TEST_CASE("the lab refuses a model without a skeleton, without a clip, or with scaled joints, saying why") {
  Model m = make_cylinder(CylinderParams{});
  m.name = "tube";
  Model no_clip = m;
  no_clip.clips.clear();
  CHECK(lab_model_request(no_clip, 0).refusal == "the lab cannot run on tube: it has no animation");
  CHECK_FALSE(lab_model_request(no_clip, 0).request);
  CHECK(lab_model_request(m, 5).refusal == "the lab cannot run on tube: it has no animation");
  Model scaled = m;
  scaled.has_scale = true;
  CHECK(lab_model_request(scaled, 0).refusal ==
        "the lab cannot run on tube: its joints carry scale, which the lab's frames (a rotation and a translation) "
        "do not");
  Model bare = m;
  bare.skeleton = {};
  CHECK(lab_model_request(bare, 0).refusal == "the lab cannot run on tube: it has no skeleton");
}
