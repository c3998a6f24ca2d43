#pragma once
// A GLFW window with an OpenGL 3.3 core context: the viewer's GlContext.
#include <memory>
#include <string>

#include "gpu/context.hpp"

struct GLFWwindow;

namespace skinlab::gpu {

class GlfwContext : public GlContext {
 public:
  ~GlfwContext() override;  // destroys the window and terminates GLFW
  void make_current() override;
  glm::ivec2 framebuffer_size() const override;  // glfwGetFramebufferSize (HiDPI aware)
  void swap_buffers() override;
  const char* kind() const override { return "glfw"; }

  GLFWwindow* window() const { return window_; }

 private:
  friend std::unique_ptr<GlfwContext> create_window_context(const std::string&, int, int, bool);
  GlfwContext() = default;
  GLFWwindow* window_ = nullptr;
};

// Initializes GLFW, opens a window of `width` x `height` screen units with a 3.3
// core (forward-compatible) context, makes it current, loads GL and sets the swap
// interval (1 with vsync, else 0). Throws Error when there is no display or no
// 3.3 core context (the message says which); the viewer then points at
// `skinlab-cli render`.
std::unique_ptr<GlfwContext> create_window_context(const std::string& title, int width, int height, bool vsync = true);

}  // namespace skinlab::gpu
