#pragma once
// 8-bit RGBA images in memory, rows top to bottom: textures on their way to the
// GPU and frames read back from it. Files (PNG, JPEG, ...) are core/io/image_file.hpp's.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace skinlab {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, first row = top of the picture
};

// Pixels whose largest channel difference (R, G, B, A) exceeds `threshold`
// (0-255); the images must have the same size (else throws Error).
std::size_t count_differing_pixels(const Image& a, const Image& b, int threshold);

}  // namespace skinlab
