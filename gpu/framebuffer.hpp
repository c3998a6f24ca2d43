#pragma once
// An off-screen render target: colour RGBA8 + depth 24, optionally multisampled
// (resolved on read-back), for headless renders and screenshots.
#include "gpu/gl.hpp"
#include "gpu/image.hpp"

namespace skinlab::gpu {

class Framebuffer {
 public:
  Framebuffer() = default;
  // `samples` <= 1: single-sampled; otherwise clamped to GL_MAX_SAMPLES. Throws
  // Error when the framebuffer is incomplete.
  Framebuffer(int width, int height, int samples = 4);
  ~Framebuffer();
  Framebuffer(Framebuffer&& other) noexcept;
  Framebuffer& operator=(Framebuffer&& other) noexcept;
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void bind() const;  // as GL_FRAMEBUFFER, with the viewport set to its size
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  // Resolves (when multisampled) and reads the colour back into `out`, rows top
  // to bottom; `out` is resized only when its size differs.
  void read_back(Image& out) const;

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_colour_ = 0;
};

// Reads the currently bound read framebuffer's colour (e.g. a window's back
// buffer for a screenshot) into `out`, rows top to bottom.
void read_pixels(int width, int height, Image& out);

}  // namespace skinlab::gpu
