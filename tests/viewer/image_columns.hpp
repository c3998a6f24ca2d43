#pragma once
// The columns [x0, x0 + width) of an image read back: a half of a split frame, to
// compare with what a half-wide window draws.
#include "gpu/image.hpp"

namespace skinlab::test {

inline gpu::Image columns(const gpu::Image& a, int x0, int width) {
  gpu::Image out;
  out.width = width;
  out.height = a.height;
  for (int y = 0; y < a.height; ++y)
    for (int x = x0; x < x0 + width; ++x)
      for (int c = 0; c < 4; ++c) out.rgba.push_back(a.rgba[4 * (std::size_t(y) * a.width + x) + c]);
  return out;
}

}  // namespace skinlab::test
