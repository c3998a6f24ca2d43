#pragma once
// The viewer's playback controls on top of core's Player: stepping a whole key
// back or forward (<- / ->), play/pause (Space) and the frame slider's range.
// Pure logic over Player, unit-tested without a window.
#include <cstddef>

#include "core/anim/player.hpp"

namespace skinlab::viewer {

// Keys of the player's current clip (0 when it shows the bind pose).
int key_count(const Player& player);

// The largest frame the slider offers: key_count - 1 (in loop mode the frames
// past it interpolate back towards key 0).
double last_frame(const Player& player);

// Pauses and moves to the previous / next whole key (from 1.4 forward to 2, back
// to 1). Loop and ping-pong wrap around the ends, clamp stays on them.
void step_key(Player& player, int direction);

// Space. Playing again from the end of a clamped clip starts it over.
void toggle_play(Player& player);

}  // namespace skinlab::viewer

namespace skinlab::viewer {

// The timeline's readout into `out` (no allocation): "CLIP   T.TT s   frame n / N",
// T the clip time shown (frame / fps: in ping-pong it runs back with the frame), n
// the frame shown (one decimal between keys) and N the last key (key_count - 1);
// in a loop's wrap, where the last key eases back into the first (frames past N:
// clip.hpp's loop_period), "frame N → 0 (wrap P %)". "bind pose" without a clip.
void format_timeline(const Player& player, char* out, std::size_t size);

}  // namespace skinlab::viewer
