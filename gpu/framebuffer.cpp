#include "gpu/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <cstdio>

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

Renderbuffer make_renderbuffer(GLenum format, int width, int height, int samples) {
  Renderbuffer rb = generate<Renderbuffer>(glGenRenderbuffers);
  glBindRenderbuffer(GL_RENDERBUFFER, rb.get());
  if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  return rb;
}

void require_complete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error(std::string("OpenGL: the ") + what + " framebuffer is incomplete (status 0x" + [&] {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%x", status);
      return std::string(hex);
    }() + ")");
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, int samples) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw Error("framebuffer size must be at least 1 x 1");
  GLint max_size = 0, max_samples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (width > max_size || height > max_size)
    throw Error("framebuffer " + std::to_string(width) + " x " + std::to_string(height) + " exceeds the GL limit " +
                std::to_string(max_size));
  samples_ = samples <= 1 ? 0 : std::min(samples, static_cast<int>(max_samples));
  if (samples_ == 1) samples_ = 0;

  colour_ = make_renderbuffer(GL_RGBA8, width, height, samples_);
  depth_ = make_renderbuffer(GL_DEPTH_COMPONENT24, width, height, samples_);
  fbo_ = generate<FramebufferObject>(glGenFramebuffers);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
  require_complete("render");
  if (samples_ > 0) {
    resolve_colour_ = make_renderbuffer(GL_RGBA8, width, height, 0);
    resolve_fbo_ = generate<FramebufferObject>(glGenFramebuffers);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_.get());
    require_complete("resolve");
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("framebuffer creation");
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::read_back(Image& out) const {
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.get());
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
  }
  read_pixels(width_, height_, out);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("framebuffer read-back");
}

void read_pixels(int width, int height, Image& out) {
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  const std::size_t size = row * static_cast<std::size_t>(height);
  out.width = width;
  out.height = height;
  if (out.rgba.size() != size) out.rgba.resize(size);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  // GL's first row is the bottom one; images here go top to bottom.
  std::vector<std::uint8_t> swap(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = &out.rgba[static_cast<std::size_t>(y) * row];
    std::uint8_t* b = &out.rgba[static_cast<std::size_t>(height - 1 - y) * row];
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
}

}  // namespace skinlab::gpu
