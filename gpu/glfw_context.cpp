#include "gpu/glfw_context.hpp"

#include "gpu/gl.hpp"  // glad before GLFW, which then includes no GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {
std::string g_glfw_error;
void on_glfw_error(int /*code*/, const char* description) { g_glfw_error = description ? description : "?"; }
}  // namespace

GlfwContext::~GlfwContext() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::make_current() { glfwMakeContextCurrent(window_); }

glm::ivec2 GlfwContext::framebuffer_size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

void GlfwContext::swap_buffers() { glfwSwapBuffers(window_); }

std::unique_ptr<GlfwContext> create_window_context(const std::string& title, int width, int height, bool vsync) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    throw Error("no display: GLFW could not start (" + g_glfw_error + "); `skinlab-cli render` draws without one");
  std::unique_ptr<GlfwContext> context(new GlfwContext());  // terminates GLFW if anything below throws
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // No multisampled window: on llvmpipe 4x MSAA at 1280 x 800 costs about 48 MB
  // and 0.25 s before the first frame (bench startup), a third of the start-up.
  glfwWindowHint(GLFW_SAMPLES, 0);
  context->window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (context->window_ == nullptr)
    throw Error("no OpenGL 3.3 core window (" + g_glfw_error + "); `skinlab-cli render` draws without a display");
  context->make_current();
  load_gl(reinterpret_cast<GlProcLoader>(glfwGetProcAddress));
  glfwSwapInterval(vsync ? 1 : 0);
  return context;
}

}  // namespace skinlab::gpu
