#include "gpu/gl.hpp"

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

std::vector<std::string> g_debug_errors;
bool g_debug_active = false;

const char* error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

void GLAD_API_PTR on_debug_message(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum severity, GLsizei length,
                                   const GLchar* message, const void* /*user*/) {
  // Errors and undefined behaviour count; performance notes and the like do not.
  const bool bad =
      type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR || severity == GL_DEBUG_SEVERITY_HIGH;
  if (!bad || g_debug_errors.size() >= 16) return;
  g_debug_errors.emplace_back(
      message, length >= 0 ? static_cast<std::size_t>(length) : std::string::traits_type::length(message));
}

}  // namespace

void load_gl(GlProcLoader get_proc) {
  const int version = gladLoadGL(get_proc);
  if (version == 0) throw Error("OpenGL: could not load the GL functions of the current context");
  const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
  if (major < 3 || (major == 3 && minor < 3))
    throw Error("OpenGL: the context is " + std::to_string(major) + "." + std::to_string(minor) +
                ", Skinlab needs 3.3 core");
  g_debug_errors.clear();
  g_debug_active = false;
  if (GLAD_GL_KHR_debug && glDebugMessageCallback != nullptr) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // messages arrive inside the call at fault
    glDebugMessageCallback(on_debug_message, nullptr);
    g_debug_active = true;
  }
  while (glGetError() != GL_NO_ERROR) {
  }
}

void check_gl(const char* stage) {
  std::string problems;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    problems += problems.empty() ? "" : ", ";
    problems += error_name(e);
  }
  for (const std::string& m : g_debug_errors) {
    problems += problems.empty() ? "" : "; ";
    problems += m;
  }
  g_debug_errors.clear();
  if (!problems.empty()) throw Error(std::string("OpenGL error after ") + stage + ": " + problems);
}

const std::vector<std::string>& gl_debug_errors() { return g_debug_errors; }

void discard_gl_errors() {
  while (glGetError() != GL_NO_ERROR) {
  }
  g_debug_errors.clear();
}
bool gl_debug_output_active() { return g_debug_active; }

std::string gl_description() {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
}

}  // namespace skinlab::gpu
