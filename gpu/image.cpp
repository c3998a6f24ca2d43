#include "gpu/image.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

// stb's decoded pixels (or null, for its failure reason) into an Image.
Image take_stb_pixels(unsigned char* data, int w, int h, const std::string& label) {
  if (data == nullptr) {
    const char* why = stbi_failure_reason();
    throw Error(label + ": cannot read the image (" + (why ? why : "unknown reason") + ")");
  }
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace

Image read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &channels, 4);  // before w and h are read
  return take_stb_pixels(pixels, w, h, path);
}

Image decode_image(const unsigned char* data, std::size_t size, const std::string& label) {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw Error(label + ": image too large");
  int w = 0, h = 0, channels = 0;
  unsigned char* pixels = stbi_load_from_memory(data, static_cast<int>(size), &w, &h, &channels, 4);
  return take_stb_pixels(pixels, w, h, label);
}

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw Error(path + ": no image to write");
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
    std::remove(path.c_str());
    throw Error(path + ": cannot write the PNG file");
  }
}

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

}  // namespace skinlab::gpu
