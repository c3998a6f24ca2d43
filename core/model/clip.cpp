#include "core/model/clip.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/math/interpolation.hpp"

namespace skinlab {

KeyPosition locate(int key_count, double frame, ClipEnd end) {
  assert(key_count > 0);
  if (key_count == 1 || !std::isfinite(frame)) return {0, 0, 0.0f};
  if (end == ClipEnd::loop) {
    double f = std::fmod(frame, static_cast<double>(key_count));
    if (f < 0) f += key_count;
    int k = static_cast<int>(std::floor(f));
    if (k >= key_count) k = key_count - 1;  // fmod rounding at the top end
    return {k, (k + 1) % key_count, static_cast<float>(f - k)};
  }
  const double last = key_count - 1;
  const double f = frame < 0 ? 0 : (frame > last ? last : frame);
  int k = static_cast<int>(std::floor(f));
  if (k >= key_count - 1) return {key_count - 1, key_count - 1, 0.0f};
  return {k, k + 1, static_cast<float>(f - k)};
}

float track_time(const Clip& clip, double frame, ClipEnd end) {
  const double d = clip.track_duration;
  double t = std::isfinite(frame) ? frame / clip.fps : 0.0;
  if (end == ClipEnd::loop && d > 0.0) {
    t = std::fmod(t, d);
    if (t < 0.0) t += d;
  } else {
    t = t < 0.0 ? 0.0 : (t > d ? d : t);
  }
  return static_cast<float>(t);
}

void sample(const Clip& clip, double frame, ClipEnd end, std::span<RigidFrame> out) {
  assert(out.size() == static_cast<std::size_t>(clip.joint_count));
  if (clip.tracked()) {
    sample_tracks(clip.tracks, track_time(clip, frame, end), out, {});
    return;
  }
  const KeyPosition at = locate(clip.key_count(), frame, end);
  interpolate(clip.key(at.key), clip.key(at.next), at.alpha, out);
}

}  // namespace skinlab

namespace skinlab {

void sample_scales(const Clip& clip, double frame, ClipEnd end, std::span<glm::vec3> out) {
  assert(out.size() == static_cast<std::size_t>(clip.joint_count));
  if (!clip.tracked()) {
    std::fill(out.begin(), out.end(), glm::vec3(1.0f));
    return;
  }
  const float t = track_time(clip, frame, end);
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = sample_scale(clip.tracks[j].scale, t);
}

}  // namespace skinlab
