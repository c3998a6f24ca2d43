#pragma once
// A 2D RGBA8 texture (RAII) with mipmaps, linear filtering and repeat wrapping.
#include <string>

#include "gpu/gl.hpp"
#include "gpu/image.hpp"

namespace skinlab::gpu {

class Texture2D {
 public:
  Texture2D() = default;
  // `image` rows top to bottom; uploaded so that uv (0, 0) is the picture's
  // bottom-left corner, as in OBJ files.
  explicit Texture2D(const Image& image);
  ~Texture2D();
  Texture2D(Texture2D&& other) noexcept;
  Texture2D& operator=(Texture2D&& other) noexcept;
  Texture2D(const Texture2D&) = delete;
  Texture2D& operator=(const Texture2D&) = delete;

  void bind(GLuint unit) const;
  GLuint id() const { return id_; }
  bool valid() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
};

// A PNG file through stb_image; throws Error naming the file.
Texture2D load_texture_png(const std::string& path);

}  // namespace skinlab::gpu
