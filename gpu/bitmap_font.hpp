#pragma once
// A 5 x 7 pixel font for the few words a headless plot needs (axis labels, tick
// numbers, a legend): lower-case letters (upper case drawn as lower), digits and
// . - , : / | ( ) = + %, each glyph as the rectangles of its lit pixels.
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace skinlab::gpu {

struct PixelRect {
  glm::vec2 min, max;  // pixels, y down
  glm::vec3 colour;
};

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

// The rectangles of `text` with its top-left corner at `origin`, each font pixel
// `scale` pixels square, appended to `out`.
void append_text(std::vector<PixelRect>& out, std::string_view text, glm::vec2 origin, float scale,
                 const glm::vec3& colour);
// How wide `text` is at `scale`, in pixels.
float text_width(std::string_view text, float scale);

}  // namespace skinlab::gpu
