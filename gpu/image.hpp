#pragma once
// 8-bit RGBA images in memory, rows top to bottom, and their PNG files (stb).
#include <cstdint>
#include <string>
#include <vector>

namespace skinlab::gpu {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, first row = top of the picture
};

// Throws Error naming the file when it cannot be read or decoded (any format
// stb_image reads: PNG, JPEG, TGA, BMP, ...).
Image read_png(const std::string& path);
// An image file's bytes held in memory (an embedded texture); throws Error
// naming `label` when they cannot be decoded.
Image decode_image(const unsigned char* data, std::size_t size, const std::string& label);
// Writes atomically enough for the CLI: on failure throws Error and removes the file.
void write_png(const std::string& path, const Image& image);

// Pixels whose largest channel difference (R, G, B, A) exceeds `threshold`
// (0-255); the images must have the same size.
std::size_t count_differing_pixels(const Image& a, const Image& b, int threshold);

}  // namespace skinlab::gpu
