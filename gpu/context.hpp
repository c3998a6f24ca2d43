#pragma once
// Somewhere to draw: an OpenGL 3.3 core context, made current and loaded (gl.hpp).
// Two kinds behind one interface: a GLFW window (glfw_context.hpp, for the viewer)
// and an OSMesa off-screen context (this header, for the CLI and the tests; no
// display needed). glad keeps one set of function pointers per process, so use one
// kind of context per process.
#include <memory>

#include <glm/glm.hpp>

namespace skinlab::gpu {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // Size in pixels of the default framebuffer (0 x 0 for a minimized window).
  virtual glm::ivec2 framebuffer_size() const = 0;
  // Presents the default framebuffer (a window); no-op off screen.
  virtual void swap_buffers() = 0;
  virtual const char* kind() const = 0;  // "glfw" or "osmesa"
};

// OSMesa (llvmpipe) with a 3.3 core profile through OSMesaCreateContextAttribs.
// Its own default framebuffer is `width` x `height`; renders usually go to a
// Framebuffer (framebuffer.hpp) instead. Made current and loaded on return.
// Throws Error when OSMesa cannot give a 3.3 core context.
std::unique_ptr<GlContext> create_headless_context(int width = 16, int height = 16);

}  // namespace skinlab::gpu
