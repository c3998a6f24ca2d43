// The texture's mipmap levels made on the CPU (gpu/mipmaps.hpp), by hand, and the
// full chain uploaded down to 1 x 1.
#include <catch2/catch.hpp>

#include <vector>

#include "gpu/gl.hpp"
#include "gpu/mipmaps.hpp"
#include "gpu/texture.hpp"
#include "gpu_fixture.hpp"

using namespace skinlab;

namespace {

// An image whose pixels are (v, v, v, 255) for the values given row by row.
Image grey(int width, int height, const std::vector<int>& values) {
  Image image{width, height, {}};
  for (const int v : values)
    for (const int c : {v, v, v, 255}) image.rgba.push_back(static_cast<std::uint8_t>(c));
  return image;
}

int grey_at(const Image& image, int x, int y) {
  return image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
}

}  // namespace

TEST_CASE("half_size: each pixel the rounded mean of its 2 x 2 block", "[gpu][mipmaps]") {
  const Image four = gpu::half_size(grey(2, 2, {10, 20, 30, 41}));
  REQUIRE(four.width == 1);
  REQUIRE(four.height == 1);
  CHECK(grey_at(four, 0, 0) == 25);  // (10 + 20 + 30 + 41 + 2) / 4 = 25.75 -> 25
  CHECK(four.rgba[3] == 255);

  // 4 x 2: two blocks side by side.
  const Image wide = gpu::half_size(grey(4, 2, {0, 4, 100, 100, 8, 0, 100, 104}));
  REQUIRE(wide.width == 2);
  REQUIRE(wide.height == 1);
  CHECK(grey_at(wide, 0, 0) == 3);    // (0 + 4 + 8 + 0 + 2) / 4
  CHECK(grey_at(wide, 1, 0) == 101);  // (404 + 2) / 4

  // 3 x 2: the odd last column is left out.
  CHECK(grey_at(gpu::half_size(grey(3, 2, {0, 0, 200, 0, 0, 200})), 0, 0) == 0);

  // 1 x 4: a side of 1 averages the pairs along the other.
  const Image tall = gpu::half_size(grey(1, 4, {0, 2, 100, 201}));
  REQUIRE(tall.width == 1);
  REQUIRE(tall.height == 2);
  CHECK(grey_at(tall, 0, 0) == 1);    // (0 + 0 + 2 + 2 + 2) / 4
  CHECK(grey_at(tall, 0, 1) == 151);  // (2 * 100 + 2 * 201 + 2) / 4
}

TEST_CASE("the mipmap chain's length counts the halvings of the longer side", "[gpu][mipmaps]") {
  CHECK(gpu::mip_level_count(1, 1) == 1);
  CHECK(gpu::mip_level_count(4, 2) == 3);        // 4x2, 2x1, 1x1
  CHECK(gpu::mip_level_count(5, 3) == 3);        // 5x3, 2x1, 1x1
  CHECK(gpu::mip_level_count(1, 7) == 3);        // 1x7, 1x3, 1x1
  CHECK(gpu::mip_level_count(512, 512) == 10);   // the course's cat: 2^9
  CHECK(gpu::mip_level_count(1024, 512) == 11);  // the project's cat
}

TEST_CASE("a texture carries every mipmap level down to 1 x 1", "[gpu][mipmaps]") {
  test::headless();  // a current context
  // 4 x 2, flipped on upload (bottom row first): levels 4x2, 2x1, 1x1.
  const Image image = grey(4, 2, {0, 4, 100, 100, 8, 0, 100, 104});
  const gpu::Texture2D texture(image);
  glBindTexture(GL_TEXTURE_2D, texture.id());
  GLint width = 0, height = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &width);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_HEIGHT, &height);
  CHECK(width == 1);
  CHECK(height == 1);
  GLint max_level = -1;  // declared before the upload: the chain, not GL's default of 1000
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &max_level);
  CHECK(max_level == 2);
  std::uint8_t texel[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glBindTexture(GL_TEXTURE_2D, 0);
  // Level 1 is 3 and 101 (the flip does not change a block's mean); level 2 the
  // mean of that pair, each counted twice: (2 * (3 + 101) + 2) / 4 = 52.
  CHECK(int(texel[0]) == 52);
}
