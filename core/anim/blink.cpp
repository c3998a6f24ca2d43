#include "core/anim/blink.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/additive.hpp"
#include "core/model/clip.hpp"

namespace skinlab {

namespace {

constexpr float kMovedDegrees = 0.01f;  // below this a clip's joint counts as still
constexpr float kMovedUnits = 1e-5f;

// Key k's local frames: a keyed clip's own, a tracked clip's (an imported file's)
// sampled at frame k, where its keys are none of `keys`.
void key_frames(const Clip& clip, int k, std::vector<RigidFrame>& out) {
  out.resize(static_cast<std::size_t>(clip.joint_count));
  if (clip.tracked()) {
    sample(clip, k, ClipEnd::clamp, out);
  } else {
    const std::span<const RigidFrame> key = clip.key(k);
    std::copy(key.begin(), key.end(), out.begin());
  }
}

BlinkRig from_clip(const Model& model, const Clip& clip) {
  BlinkRig rig;
  rig.closed.assign(static_cast<std::size_t>(model.joint_count()), RigidFrame{});
  std::vector<RigidFrame> first, key;
  key_frames(clip, 0, first);
  // The most-closed key: the one whose joints have turned (and moved) furthest
  // from the first key, summed over the joints.
  int best = 0;
  float best_score = 0.0f;
  for (int k = 1; k < clip.key_count(); ++k) {
    key_frames(clip, k, key);
    float score = 0.0f;
    for (std::size_t j = 0; j < key.size(); ++j) {
      const RigidFrame d = additive_delta(first[j], key[j]);
      score += rotation_angle_degrees(d.rotation) + glm::length(d.translation);
    }
    if (score > best_score) {
      best_score = score;
      best = k;
    }
  }
  if (best == 0) {
    rig.why_empty = "clip '" + clip.name + "' does not move any joint";
    return rig;
  }
  key_frames(clip, best, key);
  for (std::size_t j = 0; j < key.size() && j < rig.closed.size(); ++j) {
    const RigidFrame d = additive_delta(first[j], key[j]);
    if (rotation_angle_degrees(d.rotation) < kMovedDegrees && glm::length(d.translation) < kMovedUnits) continue;
    rig.joints.push_back(static_cast<int>(j));
    rig.closed[j] = d;
  }
  rig.source = "clip '" + clip.name + "', key " + std::to_string(best) + " against key 0";
  return rig;
}

// Where a lid is, seen from its joint: the direction to the centroid of the
// vertices it drives most (or, failing those, of all it drives at all).
bool lid_direction(const Model& model, int joint, glm::vec3& direction) {
  const SkinWeights& w = model.weights;
  glm::dvec3 sum_dominant(0.0), sum_any(0.0);
  std::size_t dominant = 0, any = 0;
  for (std::size_t v = 0; v < w.vertex_count(); ++v) {
    const std::size_t row = v * kMaxInfluences;
    float mine = 0.0f, top = 0.0f;
    int top_joint = -1;
    for (int i = 0; i < kMaxInfluences; ++i) {
      const float x = w.weights[row + static_cast<std::size_t>(i)];
      const int j = w.joints[row + static_cast<std::size_t>(i)];
      if (j == joint) mine += x;
      if (x > top) {
        top = x;
        top_joint = j;
      }
    }
    if (mine <= 0.0f) continue;
    sum_any += glm::dvec3(model.mesh.positions[v]);
    ++any;
    if (top_joint == joint) {
      sum_dominant += glm::dvec3(model.mesh.positions[v]);
      ++dominant;
    }
  }
  if (any == 0) return false;
  const glm::dvec3 centroid = dominant ? sum_dominant / double(dominant) : sum_any / double(any);
  const glm::dvec3 d = centroid - glm::dvec3(model.bind_global[static_cast<std::size_t>(joint)].translation);
  if (glm::length(d) < 1e-6) return false;
  direction = glm::vec3(glm::normalize(d));
  return true;
}

// The other lid of the same eye: "upper" <-> "lower" in the name, or else the
// nearest of the others that lies in a clearly different direction.
int partner(const Model& model, std::span<const int> joints, std::size_t i, const std::vector<glm::vec3>& dirs,
            const std::vector<bool>& ok) {
  const std::string& name = model.skeleton.names[static_cast<std::size_t>(joints[i])];
  for (const auto& [from, to] : {std::pair<const char*, const char*>{"upper", "lower"}, {"lower", "upper"}}) {
    const std::size_t at = name.find(from);
    if (at == std::string::npos) continue;
    std::string other = name;
    other.replace(at, std::string(from).size(), to);
    for (std::size_t k = 0; k < joints.size(); ++k)
      if (ok[k] && model.skeleton.names[static_cast<std::size_t>(joints[k])] == other) return static_cast<int>(k);
  }
  const glm::vec3 p = model.bind_global[static_cast<std::size_t>(joints[i])].translation;
  int best = -1;
  float best_distance = 0.0f;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (k == i || !ok[k] || glm::dot(dirs[i], dirs[k]) > std::cos(glm::radians(10.0f))) continue;
    const float d = glm::length(model.bind_global[static_cast<std::size_t>(joints[k])].translation - p);
    if (best < 0 || d < best_distance) {
      best = static_cast<int>(k);
      best_distance = d;
    }
  }
  return best;
}

// Synthesized closure. Each lid turns about its joint, in the plane of its own
// direction and its partner's, until it points where the partner lid pointed:
// the upper lid comes down to the lower lid's place and the lower lid up to the
// upper's. Turning only to the midline would not do: the lids' rims are blended
// with the head (on the course's cat a rim vertex follows its lid at weight ~1/2),
// so a rim turns about half its joint's angle, and the full turn brings both rims
// together in the middle, over the eye. On the course's cat that is 53 and 57
// degrees about axes close to x; test_blink.cpp checks from the front that no
// pixel of either eye shows at full closure (and that the open eyes do show).
BlinkRig synthesize(const Model& model, std::span<const int> joints) {
  BlinkRig rig;
  rig.closed.assign(static_cast<std::size_t>(model.joint_count()), RigidFrame{});
  if (joints.empty()) {
    rig.why_empty = "the model has no eyelid joints (names starting with 'eyelid') and no clip 'blink'";
    return rig;
  }
  for (const int j : joints)
    if (j < 0 || j >= model.joint_count()) {
      rig.why_empty = "joint " + std::to_string(j) + " is not in the skeleton";
      return rig;
    }
  std::vector<glm::vec3> dirs(joints.size());
  std::vector<bool> ok(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) ok[i] = lid_direction(model, joints[i], dirs[i]);
  std::string skipped;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const int j = joints[i];
    const std::string& name = model.skeleton.names[static_cast<std::size_t>(j)];
    const int k = ok[i] ? partner(model, joints, i, dirs, ok) : -1;
    const glm::vec3 axis = k >= 0 ? glm::cross(dirs[i], dirs[static_cast<std::size_t>(k)]) : glm::vec3(0.0f);
    if (glm::length(axis) < 1e-4f) {
      skipped += (skipped.empty() ? "" : ", ") + name;
      continue;
    }
    const float angle = std::acos(std::clamp(glm::dot(dirs[i], dirs[static_cast<std::size_t>(k)]), -1.0f, 1.0f));
    const RigidFrame& bind = model.bind_global[static_cast<std::size_t>(j)];
    // The turn about the joint's own position, in global space, brought into the
    // joint's frame: delta = B^-1 R_p B, a pure rotation.
    const glm::quat r = glm::angleAxis(angle, glm::normalize(axis));
    const RigidFrame about_pivot{r, bind.translation - r * bind.translation};
    RigidFrame delta = inverse(bind) * about_pivot * bind;
    delta.rotation = glm::normalize(delta.rotation);
    delta.translation = glm::vec3(0.0f);  // zero up to rounding, by construction
    rig.closed[static_cast<std::size_t>(j)] = delta;
    rig.joints.push_back(j);
  }
  if (rig.joints.empty()) {
    rig.why_empty = "cannot tell how to close " + skipped + " (each lid needs an upper/lower partner and vertices)";
    return rig;
  }
  rig.source = "synthesized from the eyelid geometry";
  if (!skipped.empty()) rig.source += " (left out: " + skipped + ")";
  return rig;
}

float smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return static_cast<float>(x * x * (3.0 - 2.0 * x));
}

}  // namespace

std::vector<int> find_eyelid_joints(const Skeleton& skeleton) {
  std::vector<int> joints;
  for (std::size_t j = 0; j < skeleton.names.size(); ++j)
    if (skeleton.names[j].rfind("eyelid", 0) == 0) joints.push_back(static_cast<int>(j));
  return joints;
}

BlinkRig make_blink_rig(const Model& model) {
  const int clip = model.find_clip("blink");
  if (clip >= 0 && model.clips[static_cast<std::size_t>(clip)].key_count() > 1)
    return from_clip(model, model.clips[static_cast<std::size_t>(clip)]);
  return synthesize(model, find_eyelid_joints(model.skeleton));
}

BlinkRig make_blink_rig(const Model& model, std::span<const int> joints) { return synthesize(model, joints); }

void apply_blink(const BlinkRig& rig, float amount, std::span<RigidFrame> local_pose) {
  if (rig.empty()) return;
  apply_additive(rig.closed, amount, local_pose);
}

float blink_weight(double seconds) {
  const double closed = kBlinkClosedAt * kBlinkSeconds;
  if (seconds <= 0.0 || seconds >= kBlinkSeconds) return 0.0f;
  if (seconds <= closed) return smoothstep(seconds / closed);
  return 1.0f - smoothstep((seconds - closed) / (kBlinkSeconds - closed));
}

float blink_layer_curve(const void* /*context*/, double seconds) { return blink_weight(seconds); }

}  // namespace skinlab
