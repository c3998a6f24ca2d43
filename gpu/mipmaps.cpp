#include "gpu/mipmaps.hpp"

#include <algorithm>

namespace skinlab::gpu {

Image half_size(const Image& level) {
  Image out;
  out.width = std::max(1, level.width / 2);
  out.height = std::max(1, level.height / 2);
  out.rgba.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4);
  // Columns and rows of the block: two, or one where that side is already 1.
  const int dx = level.width > 1 ? 1 : 0, dy = level.height > 1 ? 1 : 0;
  auto at = [&](int x, int y, int c) {
    return static_cast<unsigned>(
        level.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x)) *
                       4 +
                   static_cast<std::size_t>(c)]);
  };
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        const int x0 = 2 * x * dx, y0 = 2 * y * dy;  // a side of 1 stays at 0
        const unsigned sum = at(x0, y0, c) + at(x0 + dx, y0, c) + at(x0, y0 + dy, c) + at(x0 + dx, y0 + dy, c);
        out.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)) * 4 +
                 static_cast<std::size_t>(c)] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
  return out;
}

int mip_level_count(int width, int height) {
  int count = 1;
  for (int side = std::max(width, height); side > 1; side /= 2) ++count;
  return count;
}

}  // namespace skinlab::gpu
