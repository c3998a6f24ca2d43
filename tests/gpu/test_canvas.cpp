// Drawing on the CPU (gpu/canvas.hpp), against coverage worked out by hand: a stroke's
// width summed across it, its ends and joins, dashes, partial rectangles, text.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/font_file.hpp"
#include "gpu/canvas.hpp"

using namespace skinlab;

namespace {

const glm::vec3 kWhite(1.0f), kBlack(0.0f);

// How much black covers pixel (x, y) of a picture drawn in black on white.
float ink(const gpu::Canvas& c, int x, int y) {
  return 1.0f - c.image().rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(c.size().x) +
                                static_cast<std::size_t>(x)) *
                               4] /
                    255.0f;
}

float column_ink(const gpu::Canvas& c, int x) {
  float sum = 0.0f;
  for (int y = 0; y < c.size().y; ++y) sum += ink(c, x, y);
  return sum;
}

}  // namespace

TEST_CASE("canvas: a horizontal stroke covers its width in every column, whatever its offset", "[gpu][canvas]") {
  for (const float y : {20.0f, 20.5f, 20.25f})
    for (const float width : {1.0f, 2.5f, 4.0f}) {
      gpu::Canvas c({60, 40}, kWhite);
      const glm::vec2 line[] = {{5.0f, y}, {55.0f, y}};
      c.stroke(line, width, kBlack);
      INFO("y " << y << ", width " << width);
      for (const int x : {10, 23, 37, 50}) CHECK(column_ink(c, x) == Approx(width).margin(0.02));
      // Nothing beyond half the width and a pixel.
      CHECK(ink(c, 30, static_cast<int>(std::floor(y - 0.5f * width - 1.5f))) == 0.0f);
      CHECK(ink(c, 30, static_cast<int>(std::ceil(y + 0.5f * width + 1.0f))) == 0.0f);
    }
}

TEST_CASE("canvas: a diagonal stroke is anti-aliased and width / cos across a column", "[gpu][canvas]") {
  gpu::Canvas c({80, 80}, kWhite);
  const glm::vec2 line[] = {{10.0f, 10.0f}, {70.0f, 40.0f}};  // slope 1/2
  c.stroke(line, 2.5f, kBlack);
  int partial = 0;
  for (int x = 20; x <= 60; x += 5) {
    // A vertical cut through a line of slope s is width * sqrt(1 + s^2) long.
    CHECK(column_ink(c, x) == Approx(2.5f * std::sqrt(1.25f)).margin(0.05));
    for (int y = 0; y < 80; ++y) partial += ink(c, x, y) > 0.1f && ink(c, x, y) < 0.9f;
  }
  CHECK(partial >= 2 * 9);  // both edges of every column cut, at least
}

TEST_CASE("canvas: joins and ends are round, and a polyline is drawn once where its pieces overlap", "[gpu][canvas]") {
  gpu::Canvas c({60, 60}, kWhite);
  const glm::vec2 corner[] = {{10.0f, 30.0f}, {30.0f, 30.0f}, {30.0f, 10.0f}};
  c.stroke(corner, 4.0f, kBlack);
  // Inside the corner black; outside it rounded: pixel (32, 32)'s centre is
  // 2.5 sqrt(2) > 2 + 0.5 from the corner point, blank (a mitre would cover it).
  CHECK(ink(c, 29, 30) == Approx(1.0f));
  CHECK(ink(c, 32, 32) == 0.0f);
  gpu::Canvas grey({60, 60}, kWhite);
  grey.stroke(corner, 4.0f, glm::vec3(0.5f));
  // One blend of 50 % grey at full coverage: 128, not 64 (two blends).
  CHECK(int(grey.image().rgba[(30 * 60 + 30) * 4]) == 128);
  // A round end: pixel (8, 28)'s centre is 1.5 before the end and 1.5 off the axis,
  // sqrt(4.5) from the end point: covered 2.5 - sqrt(4.5) (a square end would cover it whole).
  CHECK(ink(c, 8, 28) == Approx(2.5f - std::sqrt(4.5f)).margin(0.005));
}

TEST_CASE("canvas: dashes cover `on` of every `on + off` pixels along the line", "[gpu][canvas]") {
  gpu::Canvas c({130, 20}, kWhite);
  const glm::vec2 line[] = {{5.0f, 10.0f}, {125.0f, 10.0f}};
  c.stroke(line, 2.0f, kBlack, {12.0f, 6.0f, 0.0f});
  // Dashes [5, 17], [23, 35], ... with round ends 1 pixel long each side: a column
  // in the middle of a dash is covered 2 pixels, one in the middle of a gap not at all.
  CHECK(column_ink(c, 10) == Approx(2.0f).margin(0.02));
  CHECK(column_ink(c, 20) == 0.0f);
  CHECK(column_ink(c, 29) == Approx(2.0f).margin(0.02));
  CHECK(column_ink(c, 38) == 0.0f);
  // The pattern runs on across a polyline's corners: the same stroke in two pieces.
  gpu::Canvas two({130, 20}, kWhite);
  const glm::vec2 bent[] = {{5.0f, 10.0f}, {50.0f, 10.0f}, {125.0f, 10.0f}};
  two.stroke(bent, 2.0f, kBlack, {12.0f, 6.0f, 0.0f});
  CHECK(two.image().rgba == c.image().rgba);
}

TEST_CASE("canvas: a rectangle's edge pixels are covered by the share inside", "[gpu][canvas]") {
  gpu::Canvas c({10, 10}, kWhite);
  c.fill_rect({2.0f, 2.5f}, {5.25f, 4.0f}, kBlack);
  CHECK(ink(c, 3, 3) == Approx(1.0f));
  CHECK(ink(c, 3, 2) == Approx(0.5f).margin(0.005));
  CHECK(ink(c, 5, 3) == Approx(0.25f).margin(0.005));
  CHECK(ink(c, 5, 2) == Approx(0.125f).margin(0.005));
  CHECK(ink(c, 1, 3) == 0.0f);
  CHECK(ink(c, 3, 4) == 0.0f);
}

TEST_CASE("canvas: text sits on its baseline, from its pen position", "[gpu][canvas]") {
  const gpu::GlyphRasterizer font(read_font_file(), font_file_path());
  gpu::Canvas c({120, 40}, kWhite);
  c.text(font, "Hl", {10.0f, 30.0f}, 20.0f, kBlack);
  int top = 40, bottom = -1, left = 120;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 120; ++x)
      if (ink(c, x, y) > 0.5f) top = std::min(top, y), bottom = std::max(bottom, y), left = std::min(left, x);
  CHECK(bottom == 29);                                               // the last row above the baseline
  CHECK(top == Approx(30.0f - font.cap_height(20.0f)).margin(1.5));  // "l" a little above H's top
  CHECK(left >= 10);
  CHECK(left <= 13);  // H's left bearing
}
