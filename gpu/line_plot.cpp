#include "gpu/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

const glm::vec3 kPaper(1.0f), kInk(0.12f), kGrid(0.88f);
constexpr float kTextPx = 16.0f, kTitlePx = 18.0f;

// Round tick values covering [lo, hi]: steps of 1, 2 or 5 times a power of ten.
std::vector<double> ticks(double lo, double hi) {
  const double raw = (hi - lo) / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / power < 1.5   ? power
                      : raw / power < 3.5 ? 2 * power
                      : raw / power < 7.5 ? 5 * power
                                          : 10 * power;
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The middle of the pixel row or column that `v` falls in: a 1-pixel line there is crisp.
float pixel_centre(float v) { return std::floor(v) + 0.5f; }

struct Painter {
  Canvas& canvas;
  const GlyphRasterizer& font;

  void text(const std::string& s, glm::vec2 baseline, float px = kTextPx) { canvas.text(font, s, baseline, px, kInk); }
  float width(const std::string& s, float px = kTextPx) const { return font.width(s, px); }
  void line(glm::vec2 a, glm::vec2 b, float w, const glm::vec3& c) {
    const glm::vec2 points[] = {a, b};
    canvas.stroke(points, w, c);
  }
};

// One panel in the box [min, max] of pixels (the axes' box).
void draw_panel(Painter& p, const LinePlot& plot, const PlotPanel& panel, glm::vec2 min, glm::vec2 max) {
  double lo = 1e300, hi = -1e300;
  for (const PlotCurve& curve : panel.curves)
    for (const double y : curve.y) lo = std::min(lo, y), hi = std::max(hi, y);
  if (hi - lo < 1e-6 * std::max(1.0, std::fabs(hi)))
    lo -= 0.05 * std::max(1e-3, std::fabs(lo)), hi += 0.05 * std::max(1e-3, std::fabs(hi));
  const double pad = 0.06 * (hi - lo);
  lo -= pad, hi += pad;
  const double x0 = plot.x.front(), x1 = plot.x.back() > plot.x.front() ? plot.x.back() : plot.x.front() + 1.0;
  const auto px = [&](double x, double y) {
    return glm::vec2(min.x + static_cast<float>((x - x0) / (x1 - x0)) * (max.x - min.x),
                     max.y - static_cast<float>((y - lo) / (hi - lo)) * (max.y - min.y));
  };
  const float centre_on_mark = 0.5f * p.font.cap_height(kTextPx);
  for (const double t : ticks(lo, hi)) {
    const float y = pixel_centre(px(x0, t).y);
    p.line({min.x, y}, {max.x, y}, 1.0f, kGrid);
    p.line({min.x - 5.0f, y}, {min.x, y}, 1.0f, kInk);
    const std::string label = number(t);
    p.text(label, {min.x - 9.0f - p.width(label), y + centre_on_mark});
  }
  for (const double t : ticks(x0, x1)) {
    const float x = pixel_centre(px(t, lo).x);
    p.line({x, max.y}, {x, max.y + 5.0f}, 1.0f, kInk);
    const std::string label = number(t);
    p.text(label, {x - 0.5f * p.width(label), max.y + 9.0f + p.font.ascent(kTextPx)});
  }
  p.canvas.fill_rect({min.x - 1.0f, max.y - 1.0f}, {max.x, max.y + 1.0f}, kInk);
  p.canvas.fill_rect({min.x - 1.0f, min.y}, {min.x + 1.0f, max.y + 1.0f}, kInk);
  p.text(panel.y_label, {min.x, min.y - 9.0f});
  std::vector<glm::vec2> points;
  for (std::size_t k = 0; k < panel.curves.size(); ++k) {
    const PlotCurve& curve = panel.curves[k];
    points.clear();
    for (std::size_t i = 0; i < curve.y.size(); ++i) points.push_back(px(plot.x[i], curve.y[i]));
    p.canvas.stroke(points, kPlotCurveWidth, curve.colour, curve_dashes(k));
  }
}

// The legend at the top right: a swatch and the label of each curve of the first panel.
void draw_legend(Painter& p, const PlotPanel& panel, float right, float baseline) {
  float x = right;
  for (auto it = panel.curves.rbegin(); it != panel.curves.rend(); ++it) {
    x -= p.width(it->label) + 40.0f;
    p.canvas.fill_rect({x, baseline - 13.0f}, {x + 18.0f, baseline + 1.0f}, it->colour);
    p.text(it->label, {x + 24.0f, baseline});
  }
}

void check_plot(const LinePlot& plot, glm::ivec2 size) {
  if (plot.x.empty() || plot.panels.empty()) throw Error("plot: nothing to draw");
  for (const PlotPanel& p : plot.panels)
    for (const PlotCurve& c : p.curves)
      if (c.y.size() != plot.x.size())
        throw Error("plot: curve '" + c.label + "' has " + std::to_string(c.y.size()) + " values for " +
                    std::to_string(plot.x.size()) + " x");
  if (size.x < 200 || size.y < 100 * static_cast<int>(plot.panels.size())) throw Error("plot: the image is too small");
}

}  // namespace

Dashes curve_dashes(std::size_t index) {
  // Whole, then shorter dashes each: over a whole curve a dashed one leaves gaps,
  // and over two, one of 6 in 12 pixels leaves the one of 12 in 18 showing in its own.
  constexpr Dashes kStyles[] = {{}, {12.0f, 6.0f, 0.0f}, {6.0f, 6.0f, 3.0f}, {3.0f, 5.0f, 0.0f}};
  return kStyles[index % std::size(kStyles)];
}

void render_line_plot(const LinePlot& plot, glm::ivec2 size, const GlyphRasterizer& font, Image& out) {
  check_plot(plot, size);
  Canvas canvas(size, kPaper);
  Painter p{canvas, font};
  const float left = 100.0f, right = static_cast<float>(size.x) - 30.0f, top = 76.0f;
  const float bottom = static_cast<float>(size.y) - 60.0f;
  const float gap = 62.0f;
  const auto n = static_cast<float>(plot.panels.size());
  const float height = std::floor((bottom - top - gap * (n - 1.0f)) / n);
  p.text(plot.title, {left, 28.0f}, kTitlePx);
  draw_legend(p, plot.panels.front(), right, 28.0f);
  for (std::size_t i = 0; i < plot.panels.size(); ++i) {
    const float y = top + static_cast<float>(i) * (height + gap);
    draw_panel(p, plot, plot.panels[i], {left, y}, {right, y + height});
  }
  p.text(plot.x_label, {0.5f * (left + right) - 0.5f * p.width(plot.x_label), bottom + 46.0f});
  out = canvas.image();
}

}  // namespace skinlab::gpu
