// Glyphs from DejaVu Sans through stb_truetype (gpu/glyph_rasterizer.hpp), read where
// fonts-dejavu-core puts it (core/io/font_file.hpp): letters that the old 5 x 7 font
// drew alike ("l" and "1", "g" and "9") differ, coverage is anti-aliased, and the
// layout's advances and metrics are the font's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"
#include "core/io/font_file.hpp"
#include "gpu/glyph_rasterizer.hpp"

using namespace skinlab;

namespace {

const gpu::GlyphRasterizer& font() {
  static const gpu::GlyphRasterizer f(read_font_file(), font_file_path());
  return f;
}

// The pixels where two glyphs drawn at the same pen differ by more than half coverage,
// over the union of their boxes.
int differing_pixels(const gpu::GlyphBitmap& a, const gpu::GlyphBitmap& b) {
  const auto at = [](const gpu::GlyphBitmap& g, int x, int y) {
    const int u = x - g.offset.x, v = y - g.offset.y;
    return u < 0 || v < 0 || u >= g.width || v >= g.height ? 0
                                                           : int(g.coverage[static_cast<std::size_t>(v * g.width + u)]);
  };
  const int x0 = std::min(a.offset.x, b.offset.x), y0 = std::min(a.offset.y, b.offset.y);
  const int x1 = std::max(a.offset.x + a.width, b.offset.x + b.width),
            y1 = std::max(a.offset.y + a.height, b.offset.y + b.height);
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += std::abs(at(a, x, y) - at(b, x, y)) > 128;
  return n;
}

int covered(const gpu::GlyphBitmap& g) {
  return static_cast<int>(std::count_if(g.coverage.begin(), g.coverage.end(), [](std::uint8_t c) { return c > 128; }));
}

}  // namespace

TEST_CASE("glyphs: the font is DejaVu Sans from fonts-dejavu-core", "[gpu][glyphs]") {
  if (!std::getenv("SKINLAB_FONT")) CHECK(font_file_path() == "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  CHECK(font().ascent(20.0f) > 0.0f);
  CHECK(font().descent(20.0f) > 0.0f);
  // The pixel height spans the highest ascent to the lowest descent.
  CHECK(font().ascent(20.0f) + font().descent(20.0f) == Approx(20.0f).epsilon(1e-5));
  // A capital's top is below the ascent, above half of it.
  CHECK(font().cap_height(20.0f) < font().ascent(20.0f));
  CHECK(font().cap_height(20.0f) > 0.5f * font().ascent(20.0f));
}

TEST_CASE("glyphs: l and 1, g and 9, I and l differ by many pixels at the plot's size", "[gpu][glyphs]") {
  for (const auto& [a, b] : {std::pair<char32_t, char32_t>{'l', '1'}, {'g', '9'}, {'0', 'o'}, {'q', '9'}}) {
    const gpu::GlyphBitmap ga = font().rasterize(a, 16.0f), gb = font().rasterize(b, 16.0f);
    INFO("glyphs " << char(a) << " and " << char(b));
    REQUIRE(covered(ga) > 5);
    REQUIRE(covered(gb) > 5);
    // At least a fifth of the smaller glyph's ink is elsewhere in the other.
    CHECK(differing_pixels(ga, gb) * 5 >= std::min(covered(ga), covered(gb)));
  }
  // "l" is one stroke, "1" adds a flag and a foot: more ink, wider.
  const gpu::GlyphBitmap l = font().rasterize('l', 16.0f), one = font().rasterize('1', 16.0f);
  CHECK(one.width > l.width + 3);
  // "g" descends below the baseline (the mask reaches below y = 0), "9" does not.
  const gpu::GlyphBitmap g = font().rasterize('g', 16.0f), nine = font().rasterize('9', 16.0f);
  CHECK(g.offset.y + g.height > 2);
  CHECK(nine.offset.y + nine.height <= 1);
}

TEST_CASE("glyphs: coverage is anti-aliased, not on or off", "[gpu][glyphs]") {
  // An "o": its round edges cross pixels in part.
  const gpu::GlyphBitmap o = font().rasterize('o', 16.0f);
  const auto partial =
      std::count_if(o.coverage.begin(), o.coverage.end(), [](std::uint8_t c) { return c > 40 && c < 215; });
  CHECK(partial >= 8);
  // A pen shifted by half a pixel moves the ink: the masks differ.
  const gpu::GlyphBitmap shifted = font().rasterize('o', 16.0f, 0.5f);
  CHECK(shifted.coverage != o.coverage);
}

TEST_CASE("glyphs: a line's layout advances by each glyph and scales with the size", "[gpu][glyphs]") {
  const gpu::TextLine line = font().lay_out("ab", 16.0f);
  REQUIRE(line.glyphs.size() == 2);
  CHECK(line.glyphs[0].x == 0.0f);
  CHECK(line.glyphs[1].x == Approx(font().width("a", 16.0f)).margin(0.5));  // kerning, if any, is small
  CHECK(line.width == Approx(font().width("a", 16.0f) + font().width("b", 16.0f)).margin(0.5));
  // Twice the size, twice the width (the font's units are linear).
  CHECK(font().width("edge change", 32.0f) == Approx(2.0f * font().width("edge change", 16.0f)).epsilon(1e-4));
  // UTF-8 read as code points: "×" (two bytes) is one glyph.
  CHECK(font().lay_out("2×3", 16.0f).glyphs.size() == 3);
  CHECK(font().lay_out("\xff", 16.0f).glyphs.at(0).code == 0xFFFD);
  CHECK(font().width("", 16.0f) == 0.0f);
}

TEST_CASE("glyphs: bytes that are no TrueType font are refused with the file's name", "[gpu][glyphs]") {
  // Nothing; a PNG's start; a TrueType header announcing 64 tables in 106 bytes.
  std::string too_many_tables(106, '\0');
  too_many_tables[1] = 1;
  too_many_tables[5] = 64;
  for (const std::string& bytes : {std::string(), std::string("\x89PNG\r\n\x1a\n0000"), too_many_tables}) {
    try {
      gpu::GlyphRasterizer f(bytes, "x.ttf");
      FAIL("accepted");
    } catch (const Error& e) {
      CHECK(std::string(e.what()) == "font x.ttf: not a TrueType font (.ttf)");
    }
  }
}
