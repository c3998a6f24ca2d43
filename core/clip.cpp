#include "core/clip.hpp"

#include <cassert>
#include <cmath>

#include "core/interpolation.hpp"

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

void sample(const Clip& clip, double frame, ClipEnd end, std::span<RigidFrame> out) {
  assert(out.size() == static_cast<std::size_t>(clip.joint_count));
  const KeyPosition at = locate(clip.key_count(), frame, end);
  interpolate(clip.key(at.key), clip.key(at.next), at.alpha, out);
}

}  // namespace skinlab
