#pragma once
// Numbers as the viewer prints them: a value that rounds to zero at the printed
// precision is shown as 0, never "-0.0000"; what is shown as an axis has length 1.
#include <cmath>

#include <glm/glm.hpp>

namespace skinlab::viewer {

// `value`, or exactly 0 when it prints as zero with `decimals` decimals.
inline double shown(double value, int decimals) {
  return std::abs(value) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : value;
}

// `axis` scaled to length 1 (+x for a zero vector: a rotation by 0 about any axis).
inline glm::vec3 shown_axis(const glm::vec3& axis) {
  const float length = glm::length(axis);
  return length > 0.0f ? axis / length : glm::vec3(1.0f, 0.0f, 0.0f);
}

}  // namespace skinlab::viewer
