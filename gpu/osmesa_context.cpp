// The off-screen GlContext: OSMesa (llvmpipe) with a 3.3 core profile.
#include "gpu/context.hpp"
#include "gpu/gl.hpp"  // glad first: it stands in for GL/gl.h

#include <GL/osmesa.h>

#include <vector>

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width),
        height_(height),
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) throw Error("OSMesa: no OpenGL 3.3 core context (OSMesaCreateContextAttribs failed)");
    make_current();
    try {
      load_gl(reinterpret_cast<GlProcLoader>(OSMesaGetProcAddress));
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw Error("OSMesa: could not make the context current");
  }
  glm::ivec2 framebuffer_size() const override { return {width_, height_}; }
  void swap_buffers() override {}
  const char* kind() const override { return "osmesa"; }

 private:
  int width_, height_;
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context(int width, int height) {
  if (width < 1 || height < 1) throw Error("OSMesa: the context needs a size of at least 1 x 1");
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace skinlab::gpu
