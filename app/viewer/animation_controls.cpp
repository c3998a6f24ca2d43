#include "app/viewer/animation_controls.hpp"

#include <algorithm>

namespace skinlab::viewer {

void change_clip(Player& player, int clip, const ClipTransition& transition) {
  // Paused, a fade would never run: the new clip shows at once.
  if (transition.seconds > 0.0f && player.playing()) player.crossfade(clip, transition.seconds, transition.easing);
  else player.play(clip);
}

void advance_with_auto_blink(Player& player, AutoBlink& blink, const BlinkRig& rig, double seconds) {
  if (!blink.enabled || rig.empty()) {
    blink.next = -1.0;
    player.advance(seconds);
    return;
  }
  const double interval = std::max(blink.interval, kMinAutoBlinkInterval);
  if (blink.next < 0.0) blink.next = player.clock() + interval;
  const double target = player.clock() + std::max(seconds, 0.0);
  // Each blink starts at its scheduled time, not at the frame that passes it.
  while (blink.next <= target) {
    player.advance_to(std::max(blink.next, player.clock()));
    player.blink(rig);
    blink.next += interval;
  }
  player.advance_to(target);
}

}  // namespace skinlab::viewer
