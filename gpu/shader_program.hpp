#pragma once
// A linked GLSL program (RAII, move-only). Sources get "#version 330 core", the
// given #defines, shader_interface_defines() and "#line 1" prepended, so the
// driver's line numbers are the file's, and their #include lines expanded
// (expand_includes, shader_sources.hpp). A stage may have several shaders,
// linked together (mesh.vert and a skinning method's skin_*.glsl).
// Compile and link failures throw Error naming the shader file(s) and carrying
// the driver's info log.
#include <span>
#include <string>
#include <vector>

#include "gpu/gl.hpp"
#include "gpu/gl_handle.hpp"
#include "gpu/shader_sources.hpp"

namespace skinlab::gpu {

struct ShaderStage {
  GLenum type;                 // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
  const ShaderSource* source;  // usually &shader_source("mesh.vert")
};

struct ProgramDesc {
  std::vector<ShaderStage> stages;
  // Lines inserted after #version, e.g. "#define SKINNING", "#define MAX_JOINTS 39".
  std::vector<std::string> defines;
  // GLSL inserted after the defines and the interface's, before the file's first
  // line (the declarations a lab shader is given: lab/host/lab_shader.hpp).
  std::string declarations;
  // Outputs captured by transform feedback, one buffer each (GL_SEPARATE_ATTRIBS),
  // set before linking so the program that draws is the one that is captured.
  std::vector<std::string> feedback_varyings;
};

// How many programs this process has linked so far (for the tests of what a
// first frame builds: gpu/skinning_programs.hpp, renderer.cpp).
std::size_t linked_program_count();

class ShaderProgram {
 public:
  ShaderProgram() = default;
  explicit ShaderProgram(const ProgramDesc& desc);  // compiles and links; throws Error
  ShaderProgram(ShaderProgram&&) noexcept = default;
  ShaderProgram& operator=(ShaderProgram&&) noexcept = default;

  GLuint id() const { return id_.get(); }
  bool valid() const { return static_cast<bool>(id_); }
  void use() const;
  // -1 when the program has no active uniform of that name (look up once, keep it).
  GLint uniform(const char* name) const;
  // "mesh.vert+skin_lbs.glsl+mesh.frag [SKINNING MAX_JOINTS 39]", used in error messages.
  const std::string& label() const { return label_; }

 private:
  Program id_;
  std::string label_;
};

}  // namespace skinlab::gpu
