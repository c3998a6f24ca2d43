#include "app/viewer/screen_footprint.hpp"

#include <algorithm>
#include <cmath>

namespace skinlab::viewer {

ScreenFootprint::ScreenFootprint(glm::vec2 window, float cell) : cell_(cell) {
  columns_ = std::max(0, static_cast<int>(std::ceil(window.x / cell)));
  rows_ = std::max(0, static_cast<int>(std::ceil(window.y / cell)));
  cells_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0);
}

void ScreenFootprint::add_triangles(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                                    const glm::mat4& view_projection, glm::vec2 view_origin, glm::vec2 view_size) {
  std::vector<glm::vec2> screen(positions.size());
  std::vector<std::uint8_t> in_front(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::vec4 c = view_projection * glm::vec4(positions[i], 1.0f);
    in_front[i] = c.w > 1e-6f;
    if (!in_front[i]) continue;
    screen[i] =
        view_origin + glm::vec2((c.x / c.w * 0.5f + 0.5f) * view_size.x, (0.5f - c.y / c.w * 0.5f) * view_size.y);
  }
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    if (in_front[a] && in_front[b] && in_front[c]) cover_triangle(screen[a], screen[b], screen[c]);
  }
}

void ScreenFootprint::cover_triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  // Cells (i, j) have centres ((i + 0.5) cell, (j + 0.5) cell): those inside the
  // triangle (either winding; on an edge counts) are covered.
  const auto edge = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const float area = edge(a, b, c);
  if (area == 0.0f || !std::isfinite(area)) return;
  const float lo_x = std::min({a.x, b.x, c.x}), hi_x = std::max({a.x, b.x, c.x});
  const float lo_y = std::min({a.y, b.y, c.y}), hi_y = std::max({a.y, b.y, c.y});
  const int i0 = std::max(0, static_cast<int>(std::ceil(lo_x / cell_ - 0.5f)));
  const int i1 = std::min(columns_ - 1, static_cast<int>(std::floor(hi_x / cell_ - 0.5f)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(lo_y / cell_ - 0.5f)));
  const int j1 = std::min(rows_ - 1, static_cast<int>(std::floor(hi_y / cell_ - 0.5f)));
  const float sign = area > 0.0f ? 1.0f : -1.0f;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const glm::vec2 p((static_cast<float>(i) + 0.5f) * cell_, (static_cast<float>(j) + 0.5f) * cell_);
      if (sign * edge(a, b, p) < 0.0f || sign * edge(b, c, p) < 0.0f || sign * edge(c, a, p) < 0.0f) continue;
      std::uint8_t& covered =
          cells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(i)];
      total_ += covered == 0;
      covered = 1;
    }
}

int ScreenFootprint::covered(const Rect& r) const {
  // The cells whose centre lies in [min, max].
  const int i0 = std::max(0, static_cast<int>(std::ceil(r.min.x / cell_ - 0.5f)));
  const int i1 = std::min(columns_ - 1, static_cast<int>(std::floor(r.max().x / cell_ - 0.5f)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(r.min.y / cell_ - 0.5f)));
  const int j1 = std::min(rows_ - 1, static_cast<int>(std::floor(r.max().y / cell_ - 0.5f)));
  int n = 0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      n += cells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(i)];
  return n;
}

}  // namespace skinlab::viewer
