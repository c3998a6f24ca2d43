#pragma once
// Easing curves for crossfades: how a transition's weight goes from 0 to 1 as
// its time goes from 0 to 1. Each maps 0 to 0 and 1 to 1 and is monotone.
#include <optional>
#include <string_view>

namespace skinlab {

enum class Easing {
  linear,            // t
  ease_in,           // t^2: starts slowly
  ease_out,          // 1 - (1 - t)^2: ends slowly
  ease_in_out,       // 3t^2 - 2t^3 (smoothstep): slow at both ends
  ease_in_cubic,     // t^3
  ease_out_cubic,    // 1 - (1 - t)^3
  ease_in_out_cubic  // 4t^3 below 1/2, 1 - (2 - 2t)^3 / 2 above
};

// The eased weight at t; t is clamped to [0, 1] first.
float ease(Easing e, float t);

// The largest slope d ease / dt over [0, 1]: how fast the weight can change,
// which bounds how much a crossfade can move a pose in one frame.
float max_slope(Easing e);

// "linear", "ease-in", "ease-out", "ease-in-out", "ease-in-cubic", ...; nothing
// for any other name.
std::optional<Easing> parse_easing(std::string_view name);
const char* to_string(Easing e);
// The accepted names, comma separated, for error messages.
const char* easing_names();

}  // namespace skinlab
