#include "gpu/plot_colour.hpp"

#include <cstddef>

namespace skinlab::gpu {

glm::vec3 plot_colour(int index) {
  static const glm::vec3 colours[] = {{0.86f, 0.18f, 0.16f}, {0.16f, 0.38f, 0.86f}, {0.1f, 0.62f, 0.24f}};
  return colours[static_cast<std::size_t>(index) % 3];
}

}  // namespace skinlab::gpu
