// The known mistakes of time and interpolation (Q15, Q21, Q22, Q23).
#include <cmath>

#include "lab/grader/mistakes.hpp"
#include "lab/reference/lab_reference.hpp"

namespace skinlab::grader {

namespace {

using ::lab::skeleton_animation;
using ::lab::skeleton_geometry;
using ::lab::skeleton_parent_id;

// Q15 ----------------------------------------------------------------------------

int key_not_wrapping(int elapsed, int duration, int) { return elapsed / duration; }
int key_wraps_early(int elapsed, int duration, int count) { return count > 1 ? (elapsed / duration) % (count - 1) : 0; }
int key_wraps_late(int elapsed, int duration, int count) { return (elapsed / duration) % (count + 1); }
int key_rounded(int elapsed, int duration, int count) { return ((elapsed + duration / 2) / duration) % count; }

// Q21 ----------------------------------------------------------------------------

glm::vec3 lerp_reversed(const glm::vec3& p1, const glm::vec3& p2, float alpha) {
  return alpha * p1 + (1.0f - alpha) * p2;
}

glm::quat slerp_reversed(const glm::quat& q1, const glm::quat& q2, float alpha) {
  return lab_reference::slerp(q1, q2, 1.0f - alpha);
}
glm::quat quaternions_lerped(const glm::quat& q1, const glm::quat& q2, float alpha) {
  return (1.0f - alpha) * q1 + alpha * q2;
}
glm::quat quaternions_nlerped(const glm::quat& q1, const glm::quat& q2_in, float alpha) {
  const glm::quat q2 = glm::dot(q1, q2_in) < 0.0f ? -q2_in : q2_in;
  return glm::normalize((1.0f - alpha) * q1 + alpha * q2);
}
glm::quat slerp_long_way(const glm::quat& q1, const glm::quat& q2, float alpha) {
  const float theta = std::acos(glm::clamp(glm::dot(q1, q2), -1.0f, 1.0f));
  if (std::sin(theta) < 1e-4f) return glm::normalize((1.0f - alpha) * q1 + alpha * q2);
  return (std::sin((1.0f - alpha) * theta) * q1 + std::sin(alpha * theta) * q2) / std::sin(theta);
}

// Q22 ----------------------------------------------------------------------------

skeleton_geometry interpolated_reversed(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {
  return lab_reference::interpolated(a, b, 1.0f - alpha);
}
skeleton_geometry interpolated_translations_kept(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {
  skeleton_geometry out = lab_reference::interpolated(a, b, alpha);
  for (std::size_t j = 0; j < out.size(); ++j) out[j].translation = a[j].translation;
  return out;
}
skeleton_geometry interpolated_rotations_kept(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {
  skeleton_geometry out = lab_reference::interpolated(a, b, alpha);
  for (std::size_t j = 0; j < out.size(); ++j) out[j].rotation = a[j].rotation;
  return out;
}

// Q23 ----------------------------------------------------------------------------

namespace ref = lab_reference;  // qualified: ADL would find lab::interpolated as well

// The right steps, local frames interpolated then made global, between keys `from`
// and `to` at `alpha`.
skeleton_geometry pose_between(const skeleton_animation& keys, const skeleton_parent_id& parents, std::size_t from,
                               std::size_t to, float alpha) {
  return ref::local_to_global(ref::interpolated(keys[from], keys[to], alpha), parents);
}
skeleton_geometry pose_next_not_wrapping(const skeleton_animation& keys, const skeleton_parent_id& parents, int key,
                                         float alpha) {
  const std::size_t k = static_cast<std::size_t>(key);
  return pose_between(keys, parents, k, std::min(k + 1, keys.size() - 1), alpha);
}
skeleton_geometry pose_previous_pair(const skeleton_animation& keys, const skeleton_parent_id& parents, int key,
                                     float alpha) {
  const std::size_t k = static_cast<std::size_t>(key);
  return pose_between(keys, parents, (k + keys.size() - 1) % keys.size(), k, alpha);
}
skeleton_geometry pose_alpha_reversed(const skeleton_animation& keys, const skeleton_parent_id& parents, int key,
                                      float alpha) {
  const std::size_t k = static_cast<std::size_t>(key);
  return pose_between(keys, parents, k, (k + 1) % keys.size(), 1.0f - alpha);
}
skeleton_geometry pose_global_interpolated(const skeleton_animation& keys, const skeleton_parent_id& parents, int key,
                                           float alpha) {
  const std::size_t k = static_cast<std::size_t>(key), next = (k + 1) % keys.size();
  return ref::interpolated(ref::local_to_global(keys[k], parents), ref::local_to_global(keys[next], parents), alpha);
}

}  // namespace

std::vector<Mistake> current_key_mistakes() {
  return {
      {"counter_not_wrapping", "the key keeps growing past the last: % key_count brings it back to 0 (Q15)",
       swap_in<&LabFunctions::current_key, &key_not_wrapping>},
      {"wraps_one_key_early", "% (key_count - 1): the last key is never shown; the keys are 0 to key_count - 1",
       swap_in<&LabFunctions::current_key, &key_wraps_early>},
      {"wraps_one_key_late", "% (key_count + 1): a key past the last; the keys are 0 to key_count - 1",
       swap_in<&LabFunctions::current_key, &key_wraps_late>},
      {"rounded_not_floored",
       "the key rounded to the nearest: key k is shown from k key_duration_ms to (k + 1) "
       "key_duration_ms, integer division",
       swap_in<&LabFunctions::current_key, &key_rounded>},
  };
}

std::vector<Mistake> lerp_slerp_mistakes() {
  return {
      {"lerp_alpha_reversed", "alpha p1 + (1 - alpha) p2: alpha = 0 gives p1, so p = (1 - alpha) p1 + alpha p2",
       swap_in<&LabFunctions::lerp, &lerp_reversed>},
      {"slerp_alpha_reversed", "slerp's alpha the other way: alpha = 0 gives q1, alpha = 1 gives q2",
       swap_in<&LabFunctions::slerp, &slerp_reversed>},
      {"quaternions_lerped",
       "(1 - alpha) q1 + alpha q2 is not a unit quaternion: a rotation is interpolated by slerp "
       "(Q21), which stays on the unit sphere",
       swap_in<&LabFunctions::slerp, &quaternions_lerped>},
      {"nlerp_instead_of_slerp",
       "normalized lerp: a unit quaternion, but not at the constant angular speed of slerp: "
       "theta = acos(q1.q2), weights sin((1 - alpha) theta) and sin(alpha theta) over sin(theta)",
       swap_in<&LabFunctions::slerp, &quaternions_nlerped>},
      {"no_shortest_path",
       "when q1.q2 < 0, q2 and -q2 are the same rotation: flip q2 first, or slerp turns the long "
       "way round",
       swap_in<&LabFunctions::slerp, &slerp_long_way>},
  };
}

std::vector<Mistake> interpolated_mistakes() {
  return {
      {"alpha_reversed", "alpha = 0 gives pose a, alpha = 1 pose b: lerp(a, b, alpha), slerp(a, b, alpha)",
       swap_in<&LabFunctions::interpolated, &interpolated_reversed>},
      {"translations_not_interpolated", "the translations are a's: each joint's translation is lerped too",
       swap_in<&LabFunctions::interpolated, &interpolated_translations_kept>},
      {"rotations_not_interpolated", "the rotations are a's: each joint's rotation is slerped too",
       swap_in<&LabFunctions::interpolated, &interpolated_rotations_kept>},
  };
}

std::vector<Mistake> pose_at_mistakes() {
  return {
      {"next_key_not_wrapping",
       "at the last key, the next one is key 0 (the animation loops): (k + 1) % number of keys",
       swap_in<&LabFunctions::pose_at, &pose_next_not_wrapping>},
      {"previous_key_pair", "keys k - 1 and k: the pose between key k and key k + 1 starts at key k (alpha = 0)",
       swap_in<&LabFunctions::pose_at, &pose_previous_pair>},
      {"global_frames_interpolated",
       "the global frames interpolated: interpolate the local frames, then "
       "local_to_global, so each joint turns about its parent",
       swap_in<&LabFunctions::pose_at, &pose_global_interpolated>},
      {"alpha_reversed", "alpha = 0 is key k and alpha = 1 the next key: interpolated(key k, key k + 1, alpha)",
       swap_in<&LabFunctions::pose_at, &pose_alpha_reversed>},
  };
}

}  // namespace skinlab::grader
