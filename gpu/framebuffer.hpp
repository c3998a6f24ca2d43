#pragma once
// An off-screen render target (RAII, move-only): colour RGBA8 + depth 24,
// optionally multisampled (resolved on read-back), for headless renders and screenshots.
#include "gpu/gl.hpp"
#include "gpu/gl_handle.hpp"
#include "gpu/image.hpp"

namespace skinlab::gpu {

class Framebuffer {
 public:
  Framebuffer() = default;
  // `samples` <= 1: single-sampled; otherwise clamped to GL_MAX_SAMPLES. Throws
  // Error when the framebuffer is incomplete.
  Framebuffer(int width, int height, int samples = 4);
  Framebuffer(Framebuffer&&) noexcept = default;
  Framebuffer& operator=(Framebuffer&&) noexcept = default;

  void bind() const;  // as GL_FRAMEBUFFER, with the viewport set to its size
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  // Resolves (when multisampled) and reads the colour back into `out`, rows top
  // to bottom; `out` is resized only when its size differs.
  void read_back(Image& out) const;

 private:
  int width_ = 0, height_ = 0, samples_ = 0;
  Renderbuffer colour_, depth_, resolve_colour_;
  FramebufferObject fbo_, resolve_fbo_;
};

// Reads the currently bound read framebuffer's colour (e.g. a window's back
// buffer for a screenshot) into `out`, rows top to bottom.
void read_pixels(int width, int height, Image& out);

}  // namespace skinlab::gpu
