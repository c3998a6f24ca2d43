#pragma once
// One RAII type for every OpenGL object: a move-only name with its deleter, so
// the classes that own GL objects (MeshBuffers, Framebuffer, Texture2D,
// ShaderProgram, RenderModel) default their moves. Destroy while the object's
// context is current.
#include <utility>

#include "gpu/gl.hpp"

namespace skinlab::gpu {

template <void (*Delete)(GLuint)>
class GlHandle {
 public:
  GlHandle() = default;
  explicit GlHandle(GLuint id) : id_(id) {}
  ~GlHandle() { reset(); }
  GlHandle(GlHandle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlHandle& operator=(GlHandle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;

  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset(GLuint id = 0) {
    if (id_ != 0) Delete(id_);
    id_ = id;
  }

 private:
  GLuint id_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void texture(GLuint id) { glDeleteTextures(1, &id); }
inline void framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void query(GLuint id) { glDeleteQueries(1, &id); }
inline void program(GLuint id) { glDeleteProgram(id); }
}  // namespace gl_delete

using Buffer = GlHandle<gl_delete::buffer>;
using VertexArray = GlHandle<gl_delete::vertex_array>;
using Texture = GlHandle<gl_delete::texture>;
using FramebufferObject = GlHandle<gl_delete::framebuffer>;
using Renderbuffer = GlHandle<gl_delete::renderbuffer>;
using Query = GlHandle<gl_delete::query>;
using Program = GlHandle<gl_delete::program>;

// A newly generated name: generate<Buffer>(glGenBuffers), generate<VertexArray>(glGenVertexArrays), ...
template <class Handle, class Generator>
Handle generate(Generator gen) {
  GLuint id = 0;
  gen(1, &id);
  return Handle(id);
}

}  // namespace skinlab::gpu
