#include "gpu/glyph_rasterizer.hpp"

#include <cmath>

#include "core/error.hpp"

// The implementation in this file only (static), so that no stbtt_* symbol clashes
// with the copies that libstb.so (through Dear ImGui) and libimgui.a carry.
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

namespace skinlab::gpu {

struct GlyphRasterizer::Face {
  std::string bytes;  // stbtt_fontinfo points into them
  stbtt_fontinfo info{};
  int ascent = 0, descent = 0, line_gap = 0, cap_height = 0;  // font units
};

namespace {

// The next code point of `s` from `i` (moved past it); U+FFFD for a malformed byte.
char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = byte(i++);
  if (b < 0x80) return b;
  const int extra = (b & 0xE0) == 0xC0 ? 1 : (b & 0xF0) == 0xE0 ? 2 : (b & 0xF8) == 0xF0 ? 3 : -1;
  if (extra < 0 || i + static_cast<std::size_t>(extra) > s.size()) return 0xFFFD;
  char32_t c = b & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if ((byte(i) & 0xC0) != 0x80) return 0xFFFD;
    c = (c << 6) | (byte(i++) & 0x3F);
  }
  return c;
}

// Whether `b` starts with a TrueType table directory whose tables all lie inside it:
// stb_truetype trusts the offsets it reads, so a file that is no font is refused here.
bool plausible_font(const std::string& b) {
  const auto u16 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(b[at])) << 8) | static_cast<unsigned char>(b[at + 1]);
  };
  const auto u32 = [&](std::size_t at) { return (static_cast<std::uint64_t>(u16(at)) << 16) | u16(at + 2); };
  if (b.size() < 12) return false;
  const std::uint64_t tag = u32(0);
  if (tag != 0x00010000 && tag != 0x74727565 /* true */) return false;
  const std::size_t tables = u16(4);
  if (tables == 0 || 12 + 16 * tables > b.size()) return false;
  for (std::size_t t = 0; t < tables; ++t) {
    const std::uint64_t offset = u32(12 + 16 * t + 8), length = u32(12 + 16 * t + 12);
    if (offset + length > b.size()) return false;
  }
  return true;
}

}  // namespace

GlyphRasterizer::GlyphRasterizer(std::string ttf, std::string name)
    : name_(std::move(name)), face_(std::make_unique<Face>()) {
  face_->bytes = std::move(ttf);
  const auto* data = reinterpret_cast<const unsigned char*>(face_->bytes.data());
  if (!plausible_font(face_->bytes) || !stbtt_InitFont(&face_->info, data, 0))
    throw Error("font " + name_ + ": not a TrueType font (.ttf)");
  stbtt_GetFontVMetrics(&face_->info, &face_->ascent, &face_->descent, &face_->line_gap);
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  face_->cap_height = stbtt_GetCodepointBox(&face_->info, 'H', &x0, &y0, &x1, &y1) ? y1 : face_->ascent;
  if (face_->ascent - face_->descent <= 0) throw Error("font " + name_ + ": its ascent and descent span nothing");
}

GlyphRasterizer::~GlyphRasterizer() = default;
GlyphRasterizer::GlyphRasterizer(GlyphRasterizer&&) noexcept = default;
GlyphRasterizer& GlyphRasterizer::operator=(GlyphRasterizer&&) noexcept = default;

float GlyphRasterizer::ascent(float px) const { return stbtt_ScaleForPixelHeight(&face_->info, px) * face_->ascent; }
float GlyphRasterizer::descent(float px) const { return -stbtt_ScaleForPixelHeight(&face_->info, px) * face_->descent; }
float GlyphRasterizer::cap_height(float px) const {
  return stbtt_ScaleForPixelHeight(&face_->info, px) * face_->cap_height;
}

TextLine GlyphRasterizer::lay_out(std::string_view utf8, float px) const {
  const float scale = stbtt_ScaleForPixelHeight(&face_->info, px);
  TextLine line;
  float pen = 0.0f;
  char32_t previous = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    const char32_t c = next_code_point(utf8, i);
    if (previous)
      pen += scale * stbtt_GetCodepointKernAdvance(&face_->info, static_cast<int>(previous), static_cast<int>(c));
    line.glyphs.push_back({c, pen});
    int advance = 0, left_bearing = 0;
    stbtt_GetCodepointHMetrics(&face_->info, static_cast<int>(c), &advance, &left_bearing);
    pen += scale * advance;
    previous = c;
  }
  line.width = pen;
  return line;
}

float GlyphRasterizer::width(std::string_view utf8, float px) const { return lay_out(utf8, px).width; }

GlyphBitmap GlyphRasterizer::rasterize(char32_t code, float px, float subpixel_x) const {
  const float scale = stbtt_ScaleForPixelHeight(&face_->info, px);
  GlyphBitmap g;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  stbtt_GetCodepointBitmapBoxSubpixel(&face_->info, static_cast<int>(code), scale, scale, subpixel_x, 0.0f, &x0, &y0,
                                      &x1, &y1);
  g.width = std::max(0, x1 - x0);
  g.height = std::max(0, y1 - y0);
  g.offset = {x0, y0};
  g.coverage.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  if (!g.coverage.empty())
    stbtt_MakeCodepointBitmapSubpixel(&face_->info, g.coverage.data(), g.width, g.height, g.width, scale, scale,
                                      subpixel_x, 0.0f, static_cast<int>(code));
  return g;
}

}  // namespace skinlab::gpu
