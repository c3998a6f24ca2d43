// The headless plot (gpu/line_plot.hpp) in pixels: every method's curve is as wide
// as every other's, measured across it at many places, and anti-aliased.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/io/font_file.hpp"
#include "core/skin/skinning_method.hpp"
#include "gpu/line_plot.hpp"

using namespace skinlab;

namespace {

struct Rgb {
  int r, g, b;
};
Rgb pixel(const Image& im, int x, int y) {
  const std::uint8_t* p =
      &im.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) + static_cast<std::size_t>(x)) * 4];
  return {p[0], p[1], p[2]};
}

// How much of pixel (x, y) colour c covers, over any grey (the paper, the grid):
// a blend a c + (1 - a) v with v the same in every channel leaves the difference
// of two channels a times c's, whatever v.
float coverage(const Image& im, int x, int y, const glm::vec3& c) {
  const Rgb p = pixel(im, x, y);
  const float channels[3] = {float(p.r), float(p.g), float(p.b)};
  int hi = 0, lo = 0;
  for (int k = 1; k < 3; ++k) {
    if (c[k] > c[hi]) hi = k;
    if (c[k] < c[lo]) lo = k;
  }
  return (channels[hi] - channels[lo]) / (255.0f * (c[hi] - c[lo]));
}

}  // namespace

TEST_CASE("line plot: every curve as wide as the others across it, anti-aliased", "[gpu][plot]") {
  // Three methods' curves, parallel and apart: y = k + x / 2 over x in [0, 4].
  gpu::LinePlot plot{"widths", "x", {}, {}};
  for (int i = 0; i <= 40; ++i) plot.x.push_back(0.1 * i);
  gpu::PlotPanel panel{"y", {}};
  for (int k = 0; k < 3; ++k) {
    gpu::PlotCurve curve{std::string("m") + char('0' + k), skinning_method_info(kSkinningMethods[k]).colour, {}};
    for (const double x : plot.x) curve.y.push_back(3.0 * k + 0.5 * x);
    panel.curves.push_back(curve);
  }
  plot.panels.push_back(panel);
  const gpu::GlyphRasterizer font(read_font_file(), font_file_path());
  Image im;
  gpu::render_line_plot(plot, {900, 400}, font, im);  // the width measure --plot draws at
  REQUIRE(im.width == 900);
  REQUIRE(im.height == 400);

  std::vector<float> widths;
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 colour = skinning_method_info(kSkinningMethods[k]).colour;
    // Per column: the curve's coverage summed down it (within 6 rows of where it
    // covers most: another curve's colour reads as some coverage of this one, less
    // than a whole), and where its middle is.
    std::vector<float> sums, middles;
    std::vector<int> xs, partials;
    for (int x = 0; x < im.width; ++x) {
      int peak = 60;
      for (int y = 60; y < im.height; ++y)
        if (coverage(im, x, y, colour) > coverage(im, x, peak, colour)) peak = y;
      float sum = 0.0f, moment = 0.0f;
      int partial = 0;
      for (int y = std::max(60, peak - 6); y <= std::min(im.height - 1, peak + 6); ++y) {
        const float a = coverage(im, x, y, colour);
        if (a < 0.02f) continue;
        sum += a;
        moment += a * (y + 0.5f);
        partial += a > 0.1f && a < 0.9f;
      }
      // Only where the stroke's core is (fully covered): elsewhere the peak is another curve's.
      if (coverage(im, x, peak, colour) < 0.95f) continue;
      sums.push_back(sum);
      middles.push_back(moment / sum);
      xs.push_back(x);
      partials.push_back(partial);
    }
    INFO("curve " << k << ": " << sums.size() << " columns");
    REQUIRE(sums.size() > 100);
    // The curve's slope in pixels, fitted to its middles: a vertical cut of a stroke of
    // width w and slope s is w sqrt(1 + s^2) long.
    const float slope = (middles.back() - middles.front()) / float(xs.back() - xs.front());
    std::vector<float> inside;  // columns within a dash's core, 2 from its ends
    for (std::size_t i = 2; i + 2 < sums.size(); ++i)
      if (xs[i - 2] == xs[i] - 2 && xs[i + 2] == xs[i] + 2) {
        inside.push_back(sums[i]);
        CHECK(partials[i] >= 1);  // anti-aliased: an edge of the stroke blended
      }
    std::sort(inside.begin(), inside.end());
    REQUIRE(inside.size() > 60);
    const float median = inside[inside.size() / 2];
    widths.push_back(median / std::sqrt(1.0f + slope * slope));
    // Most columns measure the same: the middle 80 % within 12 % of the median.
    CHECK(inside[inside.size() / 10] > 0.88f * median);
    CHECK(inside[inside.size() * 9 / 10] < 1.12f * median);
  }
  for (const float w : widths) CHECK(w == Approx(gpu::kPlotCurveWidth).epsilon(0.06));
}

TEST_CASE("line plot: refuses what it cannot draw", "[gpu][plot]") {
  const gpu::GlyphRasterizer font(read_font_file(), font_file_path());
  Image im;
  gpu::LinePlot empty;
  CHECK_THROWS_AS(gpu::render_line_plot(empty, {600, 400}, font, im), Error);
  gpu::LinePlot uneven;
  uneven.x = {0.0, 1.0};
  uneven.panels.push_back({"y", {{"a", glm::vec3(0.0f), {1.0}}}});
  CHECK_THROWS_WITH(gpu::render_line_plot(uneven, {600, 400}, font, im), "plot: curve 'a' has 1 values for 2 x");
}
