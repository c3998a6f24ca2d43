#pragma once
// A 2D RGBA8 texture (RAII, move-only) with mipmaps, linear filtering and repeat wrapping.
#include "core/model/image.hpp"
#include "gpu/gl.hpp"
#include "gpu/gl_handle.hpp"

namespace skinlab::gpu {

class Texture2D {
 public:
  Texture2D() = default;
  // `image` rows top to bottom; uploaded so that uv (0, 0) is the picture's
  // bottom-left corner, as in OBJ files.
  explicit Texture2D(const Image& image);
  Texture2D(Texture2D&&) noexcept = default;
  Texture2D& operator=(Texture2D&&) noexcept = default;

  void bind(GLuint unit) const;
  GLuint id() const { return id_.get(); }
  bool valid() const { return static_cast<bool>(id_); }

 private:
  Texture id_;
};

}  // namespace skinlab::gpu
