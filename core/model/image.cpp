#include "core/model/image.hpp"

#include <cstdlib>

#include "core/error.hpp"

namespace skinlab {

std::size_t count_differing_pixels(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
    throw Error("images of different sizes cannot be compared");
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      const int d = std::abs(static_cast<int>(a.rgba[i + c]) - static_cast<int>(b.rgba[i + c]));
      worst = d > worst ? d : worst;
    }
    if (worst > threshold) ++count;
  }
  return count;
}

}  // namespace skinlab
