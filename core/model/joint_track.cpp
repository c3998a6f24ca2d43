#include "core/model/joint_track.hpp"

#include <algorithm>
#include <cassert>

#include "core/math/interpolation.hpp"

namespace skinlab {

namespace {

// The key before `seconds` and the fraction towards the next one.
struct Bracket {
  std::size_t key;
  std::size_t next;
  float alpha;
};

Bracket bracket(const std::vector<float>& times, float seconds) {
  const std::size_t n = times.size();
  if (n == 1 || seconds <= times.front()) return {0, 0, 0.0f};
  if (seconds >= times.back()) return {n - 1, n - 1, 0.0f};
  const auto it = std::upper_bound(times.begin(), times.end(), seconds);
  const auto next = static_cast<std::size_t>(it - times.begin());
  const std::size_t key = next - 1;
  const float span = times[next] - times[key];
  return {key, next, span > 0.0f ? (seconds - times[key]) / span : 0.0f};
}

glm::vec3 sample_vec3(const Keyframes<glm::vec3>& k, float seconds, glm::vec3 empty) {
  if (k.times.empty()) return empty;
  const Bracket b = bracket(k.times, seconds);
  return glm::mix(k.values[b.key], k.values[b.next], b.alpha);
}

}  // namespace

glm::vec3 sample_translation(const Keyframes<glm::vec3>& k, float seconds) {
  return sample_vec3(k, seconds, glm::vec3(0.0f));
}

glm::vec3 sample_scale(const Keyframes<glm::vec3>& k, float seconds) {
  return sample_vec3(k, seconds, glm::vec3(1.0f));
}

glm::quat sample_rotation(const Keyframes<glm::quat>& k, float seconds) {
  if (k.times.empty()) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const Bracket b = bracket(k.times, seconds);
  if (b.key == b.next) return k.values[b.key];
  return slerp_shortest(k.values[b.key], k.values[b.next], b.alpha);
}

void sample_tracks(std::span<const JointTrack> tracks, float seconds, std::span<RigidFrame> frames,
                   std::span<glm::vec3> scale) {
  assert(frames.size() == tracks.size() && (scale.empty() || scale.size() == tracks.size()));
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    frames[j] = {sample_rotation(tracks[j].rotation, seconds), sample_translation(tracks[j].translation, seconds)};
    if (!scale.empty()) scale[j] = sample_scale(tracks[j].scale, seconds);
  }
}

}  // namespace skinlab
