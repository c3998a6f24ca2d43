#include "app/viewer/playback.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace skinlab::viewer {

int key_count(const Player& player) {
  const int clip = player.clip();
  const Model& m = player.model();
  return clip >= 0 && clip < static_cast<int>(m.clips.size()) ? m.clips[clip].key_count() : 0;
}

double last_frame(const Player& player) {
  const int n = key_count(player);
  return n > 1 ? n - 1 : 0.0;
}

void step_key(Player& player, int direction) {
  player.set_playing(false);
  const int n = key_count(player);
  if (n < 2 || direction == 0) return;
  // A frame a hair below a key counts as that key, so one press always moves.
  const double current = std::round(player.frame() * 1e6) / 1e6;
  double target = direction > 0 ? std::floor(current) + 1.0 : std::ceil(current) - 1.0;
  if (player.loop_mode() == LoopMode::clamp) {
    target = std::clamp(target, 0.0, last_frame(player));
  } else {
    target = std::fmod(target, static_cast<double>(n));
    if (target < 0.0) target += n;
    if (player.loop_mode() == LoopMode::ping_pong && target > last_frame(player)) target = 0.0;
  }
  player.seek_frame(target);
}

void toggle_play(Player& player) {
  const bool play = !player.playing();
  if (play && player.loop_mode() == LoopMode::clamp && key_count(player) > 1) {
    const double f = player.frame();
    if (player.speed() > 0.0 && f >= last_frame(player)) player.seek(0.0);
    if (player.speed() < 0.0 && f <= 0.0) player.seek_frame(last_frame(player));
  }
  player.set_playing(play);
}

}  // namespace skinlab::viewer

namespace skinlab::viewer {

void format_timeline(const Player& player, char* out, std::size_t size) {
  const Model& m = player.model();
  const int clip = player.clip();
  if (clip < 0 || clip >= static_cast<int>(m.clips.size())) {
    std::snprintf(out, size, "bind pose");
    return;
  }
  const Clip& c = m.clips[static_cast<std::size_t>(clip)];
  const double frame = player.frame(), last = last_frame(player);
  const char* name = c.name.c_str();
  const double seconds = frame / static_cast<double>(c.fps);
  if (frame > last && last > 0.0) {  // a loop's wrap: from the last key back to the first
    std::snprintf(out, size, "%s   %.2f s   frame %.0f → 0 (wrap %.0f %%) / %.0f", name, seconds, last,
                  std::min(99.0, std::round(100.0 * (frame - last))), last);
    return;
  }
  const bool on_key = std::abs(frame - std::round(frame)) < 0.05;
  std::snprintf(out, size, on_key ? "%s   %.2f s   frame %.0f / %.0f" : "%s   %.2f s   frame %.1f / %.0f", name,
                seconds, frame, last);
}

}  // namespace skinlab::viewer
