#pragma once
// Where a model lies on screen: which cells of a grid over the window its projected
// triangles cover (a cell counts when its centre is inside one), so that a window
// opened over the view can go where it hides least of the model (the inspector,
// inspector_placement.hpp). Window units, y down, as layout.hpp's rectangles.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "app/viewer/layout.hpp"

namespace skinlab::viewer {

class ScreenFootprint {
 public:
  // A grid of `cell`-unit squares over a window of `window` units, nothing covered.
  explicit ScreenFootprint(glm::vec2 window, float cell = 4.0f);

  // The triangles of `positions` / `indices` projected by `view_projection` into a
  // view of `view_size` units whose top-left corner is `view_origin` in the window
  // (a split view's half); what lies behind the eye is left out.
  void add_triangles(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                     const glm::mat4& view_projection, glm::vec2 view_origin, glm::vec2 view_size);

  // Covered cells in all, and those whose centre lies in `r`.
  int total() const { return total_; }
  int covered(const Rect& r) const;
  float cell() const { return cell_; }

 private:
  void cover_triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c);
  float cell_;
  int columns_ = 0, rows_ = 0, total_ = 0;
  std::vector<std::uint8_t> cells_;  // rows_ x columns_, 1 where covered
};

}  // namespace skinlab::viewer
