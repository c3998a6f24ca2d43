#include "core/math/easing.hpp"

#include "core/names.hpp"

namespace skinlab {

namespace {

constexpr Named<Easing> kNames[] = {
    {Easing::linear, "linear"},
    {Easing::ease_in, "ease-in"},
    {Easing::ease_out, "ease-out"},
    {Easing::ease_in_out, "ease-in-out"},
    {Easing::ease_in_cubic, "ease-in-cubic"},
    {Easing::ease_out_cubic, "ease-out-cubic"},
    {Easing::ease_in_out_cubic, "ease-in-out-cubic"},
};

}  // namespace

float ease(Easing e, float t) {
  if (!(t > 0.0f)) return 0.0f;  // also catches NaN
  if (t >= 1.0f) return 1.0f;
  const float s = 1.0f - t;
  switch (e) {
    case Easing::linear: return t;
    case Easing::ease_in: return t * t;
    case Easing::ease_out: return 1.0f - s * s;
    case Easing::ease_in_out: return t * t * (3.0f - 2.0f * t);
    case Easing::ease_in_cubic: return t * t * t;
    case Easing::ease_out_cubic: return 1.0f - s * s * s;
    case Easing::ease_in_out_cubic: {
      if (t < 0.5f) return 4.0f * t * t * t;
      const float u = 2.0f * s;
      return 1.0f - 0.5f * u * u * u;
    }
  }
  return t;
}

float max_slope(Easing e) {
  switch (e) {
    case Easing::linear: return 1.0f;
    case Easing::ease_in: return 2.0f;            // 2t at t = 1
    case Easing::ease_out: return 2.0f;           // 2(1 - t) at t = 0
    case Easing::ease_in_out: return 1.5f;        // 6t(1 - t) at t = 1/2
    case Easing::ease_in_cubic: return 3.0f;      // 3t^2 at t = 1
    case Easing::ease_out_cubic: return 3.0f;     // 3(1 - t)^2 at t = 0
    case Easing::ease_in_out_cubic: return 3.0f;  // 12t^2 at t = 1/2
  }
  return 1.0f;
}

std::optional<Easing> parse_easing(std::string_view name) { return value_named(kNames, name); }

const char* to_string(Easing e) { return name_of(kNames, e); }

const char* easing_names() {
  return "linear, ease-in, ease-out, ease-in-out, ease-in-cubic, ease-out-cubic, ease-in-out-cubic";
}

}  // namespace skinlab
