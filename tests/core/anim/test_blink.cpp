// The blink (question 27): its weight curve, a rig from a clip, and on the
// course's cat a synthesized closure that covers the eyes and moves nothing else.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/anim/additive.hpp"
#include "core/anim/blink.hpp"
#include "core/model/cylinder.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "tests/core/test_course_data.hpp"

using namespace skinlab;
using course_test::cat;

namespace {

// The model's surface at `frame` of its first clip (-1: the bind pose) with the
// blink at `amount`. Always through finish_pose, so runs compare bit for bit.
std::vector<glm::vec3> skinned(const Model& m, int frame, const BlinkRig& rig, float amount, Pose& pose) {
  if (frame < 0) evaluate_bind_pose(m, pose);
  else evaluate_pose(m, 0, frame, ClipEnd::clamp, pose);
  apply_blink(rig, amount, pose.local);
  finish_pose(m, pose);
  std::vector<glm::vec3> positions, normals;
  skin_linear_blend(m, pose, positions, normals);
  return positions;
}

int dominant_joint(const Model& m, std::size_t v) {
  int top = -1;
  float top_w = 0.0f;
  for (int i = 0; i < kMaxInfluences; ++i)
    if (m.weights.weights[v * kMaxInfluences + i] > top_w) {
      top_w = m.weights.weights[v * kMaxInfluences + i];
      top = m.weights.joints[v * kMaxInfluences + i];
    }
  return top;
}

float weight_of(const Model& m, std::size_t v, int joint) {
  float w = 0.0f;
  for (int i = 0; i < kMaxInfluences; ++i)
    if (m.weights.joints[v * kMaxInfluences + i] == joint) w += m.weights.weights[v * kMaxInfluences + i];
  return w;
}

// Pixels of the eyes seen from the front of the head: an orthographic z-buffer
// render, looking down the head's -z, of a 9 x 9 unit window around the eyes.
// `head_view` takes posed positions into the head's bind-pose frame.
int visible_eye_pixels(const Model& m, const std::vector<glm::vec3>& posed, const RigidFrame& head_view) {
  const int eye_r = m.skeleton.find("eye_R"), eye_l = m.skeleton.find("eye_L");
  REQUIRE(eye_r >= 0);
  REQUIRE(eye_l >= 0);
  const glm::vec3 centre = 0.5f * (m.bind_global[static_cast<std::size_t>(eye_r)].translation +
                                   m.bind_global[static_cast<std::size_t>(eye_l)].translation);
  constexpr int kSize = 180;
  constexpr float kHalf = 4.5f;
  std::vector<float> depth(kSize * kSize, -1e30f);
  std::vector<char> eye(kSize * kSize, 0);
  std::vector<glm::vec3> p(posed.size());
  for (std::size_t v = 0; v < posed.size(); ++v) {
    const glm::vec3 q = transform_point(head_view, posed[v]) - centre;
    p[v] = {(q.x + kHalf) * kSize / (2 * kHalf), (kHalf - q.y) * kSize / (2 * kHalf), q.z};
  }
  const std::vector<std::uint32_t>& ix = m.mesh.indices;
  for (std::size_t t = 0; t < ix.size(); t += 3) {
    const glm::vec3 a = p[ix[t]], b = p[ix[t + 1]], c = p[ix[t + 2]];
    bool is_eye = true;
    for (int k = 0; k < 3; ++k) {
      const int d = dominant_joint(m, ix[t + static_cast<std::size_t>(k)]);
      is_eye = is_eye && (d == eye_r || d == eye_l);
    }
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(area) < 1e-12f) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(kSize - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(kSize - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float px = x + 0.5f, py = y + 0.5f;
        const float wa = ((b.x - px) * (c.y - py) - (c.x - px) * (b.y - py)) / area;
        const float wb = ((c.x - px) * (a.y - py) - (a.x - px) * (c.y - py)) / area;
        const float wc = 1.0f - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const float z = wa * a.z + wb * b.z + wc * c.z;
        const std::size_t i = static_cast<std::size_t>(y * kSize + x);
        if (z > depth[i]) {
          depth[i] = z;
          eye[i] = is_eye;
        }
      }
  }
  int count = 0;
  for (const char e : eye) count += e;
  return count;
}

}  // namespace

TEST_CASE("a blink closes in 80 ms and opens again by 200 ms", "[blink]") {
  CHECK(blink_weight(-0.01) == 0.0f);
  CHECK(blink_weight(0.0) == 0.0f);
  // Closing: smoothstep over [0, 0.08]; s(1/4) = 1/16 * (3 - 1/2) = 0.15625.
  CHECK(blink_weight(0.02) == Approx(0.15625f).margin(1e-6));
  CHECK(blink_weight(0.04) == Approx(0.5f).margin(1e-6));
  CHECK(blink_weight(0.08) == Approx(1.0f).margin(1e-6));
  // Opening: 1 - smoothstep over [0.08, 0.2].
  CHECK(blink_weight(0.14) == Approx(0.5f).margin(1e-6));
  CHECK(blink_weight(0.17) == Approx(0.15625f).margin(1e-6));
  CHECK(blink_weight(0.2) == 0.0f);
  CHECK(blink_weight(1.0) == 0.0f);
  float last = 0.0f;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 0.001;
    const float w = blink_weight(t);
    if (t <= 0.08) CHECK(w >= last);
    else CHECK(w <= last);
    CHECK(blink_layer_curve(nullptr, t) == w);
    last = w;
  }
}

namespace {

// A blink clip on the cylinder: four keys turning joint 2 about its own x by these
// angles, the most closed key 2 at 40 degrees; joint 1 turned 10 degrees about y in
// every key (the first key need not be the bind pose).
constexpr float kBlinkDegrees[] = {0.0f, 20.0f, 40.0f, 15.0f};

std::vector<RigidFrame> blink_first_key() {
  std::vector<RigidFrame> key0 = cylinder_bind_pose(50.0f);
  key0[1].rotation = axis_angle({0, 1, 0}, 10.0f);
  return key0;
}

// Joint 2's rotation in key k.
glm::quat blink_rotation(const std::vector<RigidFrame>& key0, int k) {
  return key0[2].rotation * axis_angle({1, 0, 0}, kBlinkDegrees[k]);
}

// The rig of that clip, however it is stored: joint 2 alone, closed by 40 degrees about x.
void check_closes_joint_2(const BlinkRig& rig) {
  REQUIRE(rig.joints == std::vector<int>{2});
  CHECK(rig.source.find("key 2") != std::string::npos);
  CHECK(rotation_angle_degrees(rig.closed[2].rotation) == Approx(40.0f).margin(1e-3));
  CHECK(glm::length(glm::cross(glm::axis(rig.closed[2].rotation), glm::vec3(1, 0, 0))) < 1e-4f);
}

}  // namespace

TEST_CASE("a model's blink clip gives the closure of its most-closed key", "[blink]") {
  Model m = make_cylinder(CylinderParams{});
  Clip blink;
  blink.name = "blink";
  blink.joint_count = 3;
  const std::vector<RigidFrame> key0 = blink_first_key();
  for (int k = 0; k < 4; ++k) {
    std::vector<RigidFrame> key = key0;
    key[2].rotation = blink_rotation(key0, k);
    blink.keys.insert(blink.keys.end(), key.begin(), key.end());
  }
  m.clips.push_back(blink);
  const BlinkRig rig = make_blink_rig(m);
  check_closes_joint_2(rig);
  CHECK(rig.closed[0].rotation == glm::quat(1, 0, 0, 0));
  // Half a blink on top of another pose turns joint 2 by 20 degrees about its own x.
  std::vector<RigidFrame> pose = key0;
  pose[2].rotation = axis_angle({0, 0, 1}, 30.0f);
  apply_blink(rig, 0.5f, pose);
  const glm::quat expected = axis_angle({0, 0, 1}, 30.0f) * axis_angle({1, 0, 0}, 20.0f);
  CHECK(std::abs(glm::dot(pose[2].rotation, expected)) == Approx(1.0f).margin(1e-6));
  CHECK(pose[1].rotation == key0[1].rotation);
}

TEST_CASE("a blink clip of an imported file (tracked: keys of its own times) gives the same closure", "[blink]") {
  // The previous test's clip as an importer gives it: one track per joint, keys at
  // k / 30 s (a glTF of it: skinlab-cli convert). It read the keyed clip's empty key
  // array before, past its end.
  Model m = make_cylinder(CylinderParams{});
  Clip blink;
  blink.name = "blink";
  blink.fps = 30.0f;
  blink.joint_count = 3;
  blink.tracks.resize(3);
  const std::vector<RigidFrame> key0 = blink_first_key();
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 3; ++j) {
      JointTrack& t = blink.tracks[static_cast<std::size_t>(j)];
      const float at = static_cast<float>(k) / 30.0f;
      t.rotation.times.push_back(at);
      t.rotation.values.push_back(j == 2 ? blink_rotation(key0, k) : key0[static_cast<std::size_t>(j)].rotation);
      t.translation.times.push_back(at);
      t.translation.values.push_back(key0[static_cast<std::size_t>(j)].translation);
    }
  blink.track_duration = 3.0f / 30.0f;
  REQUIRE(blink.key_count() == 4);
  m.clips.push_back(blink);
  check_closes_joint_2(make_blink_rig(m));
}

TEST_CASE("a model without eyelids or a blink clip cannot blink, and says why", "[blink]") {
  const Model m = make_cylinder(CylinderParams{});
  const BlinkRig rig = make_blink_rig(m);
  CHECK(rig.empty());
  CHECK(rig.why_empty.find("no eyelid joints") != std::string::npos);
  std::vector<RigidFrame> pose = cylinder_bind_pose(50.0f), before = pose;
  apply_blink(rig, 1.0f, pose);
  CHECK(pose[2].rotation == before[2].rotation);
}

TEST_CASE("the course's cat blinks with its four eyelid joints", "[blink][course][course_cat]") {
  const Model& m = cat();
  const BlinkRig rig = make_blink_rig(m);
  REQUIRE(rig.joints.size() == 4);
  for (const int j : rig.joints) {
    INFO(m.skeleton.names[static_cast<std::size_t>(j)]);
    CHECK(m.skeleton.names[static_cast<std::size_t>(j)].rfind("eyelid_", 0) == 0);
    const float degrees = rotation_angle_degrees(rig.closed[static_cast<std::size_t>(j)].rotation);
    // About 53 degrees on the right, 57 on the left (the left lids drive a few more vertices).
    CHECK(degrees > 50.0f);
    CHECK(degrees < 60.0f);
    CHECK(glm::length(rig.closed[static_cast<std::size_t>(j)].translation) == 0.0f);
  }
  CHECK(rig.source == "synthesized from the eyelid geometry");
  // The same for the joints chosen by hand.
  const BlinkRig chosen = make_blink_rig(m, rig.joints);
  for (std::size_t j = 0; j < rig.closed.size(); ++j) CHECK(chosen.closed[j].rotation == rig.closed[j].rotation);
}

TEST_CASE("a blink moves the cat's eyelids and nothing a few units from its eyes", "[blink][course][course_cat]") {
  const Model& m = cat();
  const BlinkRig rig = make_blink_rig(m);
  const glm::vec3 eye_r = m.bind_global[static_cast<std::size_t>(m.skeleton.find("eye_R"))].translation;
  const glm::vec3 eye_l = m.bind_global[static_cast<std::size_t>(m.skeleton.find("eye_L"))].translation;
  // The eyes are 4.2 apart and the head 11 wide. The lower lids' weights fade out
  // on the muzzle (below 3% there) as far as 4.9 units from an eye: beyond 5 units
  // nothing moves at all.
  const float kFar = 5.0f;
  Pose pose;
  for (const int frame : {-1, 0, 150, 298}) {
    INFO("frame " << frame);
    const std::vector<glm::vec3> open = skinned(m, frame, rig, 0.0f, pose);
    const std::vector<RigidFrame> open_local = pose.local;
    const std::vector<glm::vec3> shut = skinned(m, frame, rig, 1.0f, pose);
    // Amount 0 is the pose itself, bit for bit; amount 1 adds the delta to the lids only.
    Pose plain;
    if (frame < 0) evaluate_bind_pose(m, plain);
    else evaluate_pose(m, 0, frame, ClipEnd::clamp, plain);
    for (std::size_t j = 0; j < open_local.size(); ++j) {
      CHECK(open_local[j].rotation == plain.local[j].rotation);
      if (std::find(rig.joints.begin(), rig.joints.end(), static_cast<int>(j)) == rig.joints.end())
        CHECK(pose.local[j].rotation == plain.local[j].rotation);
    }
    int lid_vertices = 0, far_vertices = 0;
    for (std::size_t v = 0; v < m.mesh.vertex_count(); ++v) {
      const glm::vec3 rest = m.mesh.positions[v];
      float lid = 0.0f;
      for (const int j : rig.joints) lid += weight_of(m, v, j);
      if (lid >= 0.5f) {
        ++lid_vertices;
        CHECK(glm::length(shut[v] - open[v]) > 0.3f);
      }
      const float from_eyes = std::min(glm::length(rest - eye_r), glm::length(rest - eye_l));
      if (from_eyes > kFar) {
        ++far_vertices;
        if (shut[v] != open[v]) FAIL_CHECK("vertex " << v << " moved, " << from_eyes << " from an eye");
      }
    }
    CHECK(lid_vertices > 20);
    CHECK(far_vertices > 2500);  // of 5489: the body and the back of the head
  }
}

TEST_CASE("shut, the cat's lids cover its eyes seen from the front", "[blink][course][course_cat]") {
  const Model& m = cat();
  const BlinkRig rig = make_blink_rig(m);
  const auto head = static_cast<std::size_t>(m.skeleton.find("head"));
  Pose pose;
  for (const int frame : {-1, 0, 150}) {
    INFO("frame " << frame);
    const std::vector<glm::vec3> open = skinned(m, frame, rig, 0.0f, pose);
    // Back into the head's bind frame: B_head G_head^-1.
    const RigidFrame view = m.bind_global[head] * inverse(pose.global[head]);
    const int open_pixels = visible_eye_pixels(m, open, view);
    const std::vector<glm::vec3> half = skinned(m, frame, rig, 0.5f, pose);
    const int half_pixels = visible_eye_pixels(m, half, view);
    const std::vector<glm::vec3> shut = skinned(m, frame, rig, 1.0f, pose);
    const int shut_pixels = visible_eye_pixels(m, shut, view);
    INFO("eye pixels open " << open_pixels << ", half " << half_pixels << ", shut " << shut_pixels);
    // Open, both eyes show (about 0.7 units in radius, 20 pixels a unit); the
    // course's animation narrows them at times (and shuts them itself near frame 100).
    CHECK(open_pixels > (frame < 0 ? 800 : 300));
    CHECK(half_pixels < open_pixels);
    if (frame < 0) CHECK(half_pixels > 0);
    CHECK(shut_pixels == 0);
  }
}
