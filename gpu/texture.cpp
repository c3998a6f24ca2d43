#include "gpu/texture.hpp"

#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "gpu/mipmaps.hpp"

namespace skinlab::gpu {

Texture2D::Texture2D(const Image& image) : id_(generate<Texture>(glGenTextures)) {
  // The core's pixel budget (image_file.hpp) is below any GL 3.3 driver's usual limit;
  // a driver with a smaller one gets a refusal rather than a GL error.
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (max_size > 0 && (image.width > max_size || image.height > max_size))
    throw Error("a texture of " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                " pixels is over this GPU's limit of " + std::to_string(max_size) + " x " + std::to_string(max_size));
  // GL's first row is the bottom one: flip, so uv (0, 0) is the picture's bottom-left.
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  std::vector<std::uint8_t> flipped(image.rgba.size());
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&flipped[static_cast<std::size_t>(image.height - 1 - y) * row],
                &image.rgba[static_cast<std::size_t>(y) * row], row);
  glBindTexture(GL_TEXTURE_2D, id_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // The whole chain declared before level 0: without it Mesa stores level 0 alone,
  // then reallocates (and copies) the texture for level 1 (3 to 8 ms more for the
  // course's cat on llvmpipe, before the first frame).
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, mip_level_count(image.width, image.height) - 1);
  // The levels from the CPU (mipmaps.hpp: glGenerateMipmap is slow to start on llvmpipe).
  Image level{image.width, image.height, std::move(flipped)};
  for (GLint i = 0;; ++i) {
    glTexImage2D(GL_TEXTURE_2D, i, GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 level.rgba.data());
    if (level.width == 1 && level.height == 1) break;
    level = half_size(level);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl("texture upload");
}

void Texture2D::bind(GLuint unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, id_.get());
}

}  // namespace skinlab::gpu
