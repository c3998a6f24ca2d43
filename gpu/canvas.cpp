#include "gpu/canvas.hpp"

#include <algorithm>
#include <cmath>

namespace skinlab::gpu {

namespace {

std::uint8_t to_byte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Distance from p to the segment [a, b].
float distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float length2 = glm::dot(d, d);
  const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, d) / length2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * d));
}

// How much of [lo, hi] falls in the pixel [i, i + 1].
float overlap(float lo, float hi, int i) {
  return std::max(0.0f, std::min(hi, static_cast<float>(i + 1)) - std::max(lo, static_cast<float>(i)));
}

}  // namespace

Canvas::Canvas(glm::ivec2 size, const glm::vec3& paper) {
  image_.width = std::max(0, size.x);
  image_.height = std::max(0, size.y);
  image_.rgba.resize(static_cast<std::size_t>(image_.width) * static_cast<std::size_t>(image_.height) * 4);
  const std::uint8_t rgba[4] = {to_byte(paper.r), to_byte(paper.g), to_byte(paper.b), 255};
  for (std::size_t i = 0; i < image_.rgba.size(); ++i) image_.rgba[i] = rgba[i % 4];
}

void Canvas::blend(int x, int y, float coverage, const glm::vec3& colour) {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || !(coverage > 0.0f)) return;
  const float a = std::min(coverage, 1.0f);
  std::uint8_t* p =
      &image_
           .rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image_.width) + static_cast<std::size_t>(x)) *
                 4];
  for (int c = 0; c < 3; ++c) p[c] = to_byte((p[c] / 255.0f) * (1.0f - a) + colour[c] * a);
}

void Canvas::fill_rect(glm::vec2 min, glm::vec2 max, const glm::vec3& colour) {
  const int x0 = std::max(0, static_cast<int>(std::floor(min.x))),
            x1 = std::min(image_.width, static_cast<int>(std::ceil(max.x)));
  const int y0 = std::max(0, static_cast<int>(std::floor(min.y))),
            y1 = std::min(image_.height, static_cast<int>(std::ceil(max.y)));
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(x, y, overlap(min.x, max.x, x) * overlap(min.y, max.y, y), colour);
}

void Canvas::stroke(std::span<const glm::vec2> points, float width, const glm::vec3& colour, const Dashes& dashes) {
  std::vector<Piece> pieces;
  if (points.size() == 1) pieces.push_back({points[0], points[0]});
  const float period = dashes.on + dashes.off;
  const bool dashed = dashes.off > 0.0f && dashes.on > 0.0f;
  float along = dashed ? std::fmod(std::fmod(dashes.phase, period) + period, period) : 0.0f;  // into the pattern
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const glm::vec2 a = points[i], b = points[i + 1];
    const float length = glm::length(b - a);
    if (!dashed || length <= 0.0f) {
      pieces.push_back({a, b});
      continue;
    }
    // Walk the segment through the pattern: each stretch inside an "on" part is a piece.
    float s = 0.0f;
    while (s < length) {
      const bool on = along < dashes.on;
      const float step = std::min(length - s, (on ? dashes.on : period) - along);
      if (on) pieces.push_back({a + (b - a) * (s / length), a + (b - a) * ((s + step) / length)});
      s += step;
      along += step;
      if (along >= period) along -= period;
    }
  }
  stroke_pieces(pieces, width, colour);
}

void Canvas::stroke_pieces(const std::vector<Piece>& pieces, float width, const glm::vec3& colour) {
  if (pieces.empty() || !(width > 0.0f)) return;
  const float reach = 0.5f * width + 0.5f;  // beyond it a pixel centre is not covered at all
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (const Piece& p : pieces) {
    lo = glm::min(lo, glm::min(p.a, p.b));
    hi = glm::max(hi, glm::max(p.a, p.b));
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x - reach))),
            x1 = std::min(image_.width, static_cast<int>(std::ceil(hi.x + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo.y - reach))),
            y1 = std::min(image_.height, static_cast<int>(std::ceil(hi.y + reach)));
  if (x0 >= x1 || y0 >= y1) return;
  const int w = x1 - x0;
  coverage_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(y1 - y0), 0.0f);
  for (const Piece& p : pieces) {
    const int px0 = std::max(x0, static_cast<int>(std::floor(std::min(p.a.x, p.b.x) - reach)));
    const int px1 = std::min(x1, static_cast<int>(std::ceil(std::max(p.a.x, p.b.x) + reach)));
    const int py0 = std::max(y0, static_cast<int>(std::floor(std::min(p.a.y, p.b.y) - reach)));
    const int py1 = std::min(y1, static_cast<int>(std::ceil(std::max(p.a.y, p.b.y) + reach)));
    for (int y = py0; y < py1; ++y)
      for (int x = px0; x < px1; ++x) {
        const float d = distance_to_segment({x + 0.5f, y + 0.5f}, p.a, p.b);
        float& c = coverage_[static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(w) +
                             static_cast<std::size_t>(x - x0)];
        c = std::max(c, std::clamp(reach - d, 0.0f, 1.0f));
      }
  }
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      blend(
          x, y,
          coverage_[static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x - x0)],
          colour);
}

void Canvas::text(const GlyphRasterizer& font, std::string_view text, glm::vec2 origin, float pixel_height,
                  const glm::vec3& colour) {
  const int baseline = static_cast<int>(std::lround(origin.y));
  for (const PlacedGlyph& placed : font.lay_out(text, pixel_height).glyphs) {
    const float pen = origin.x + placed.x;
    const float pixel = std::floor(pen);
    const GlyphBitmap g = font.rasterize(placed.code, pixel_height, pen - pixel);
    const int left = static_cast<int>(pixel) + g.offset.x, top = baseline + g.offset.y;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        blend(
            left + x, top + y,
            g.coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(x)] /
                255.0f,
            colour);
  }
}

}  // namespace skinlab::gpu
