#pragma once
// A linked GLSL program (RAII). Sources get "#version 330 core", the given
// #defines and "#line 1" prepended, so the driver's line numbers are the file's.
// Compile and link failures throw Error naming the shader file(s) and carrying
// the driver's info log.
#include <span>
#include <string>
#include <vector>

#include "gpu/gl.hpp"
#include "gpu/shader_sources.hpp"

namespace skinlab::gpu {

struct ShaderStage {
  GLenum type;                 // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
  const ShaderSource* source;  // usually &shader_source("mesh.vert")
};

struct ProgramDesc {
  std::vector<ShaderStage> stages;
  // Lines inserted after #version, e.g. "#define SKINNING_LBS", "#define MAX_JOINTS 39".
  std::vector<std::string> defines;
  // Outputs captured by transform feedback, one buffer each (GL_SEPARATE_ATTRIBS),
  // set before linking so the program that draws is the one that is captured.
  std::vector<std::string> feedback_varyings;
};

class ShaderProgram {
 public:
  ShaderProgram() = default;
  explicit ShaderProgram(const ProgramDesc& desc);  // compiles and links; throws Error
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return id_; }
  bool valid() const { return id_ != 0; }
  void use() const;
  // -1 when the program has no active uniform of that name (look up once, keep it).
  GLint uniform(const char* name) const;
  // "mesh.vert+mesh.frag [SKINNING_LBS]", used in error messages.
  const std::string& label() const { return label_; }

 private:
  GLuint id_ = 0;
  std::string label_;
};

}  // namespace skinlab::gpu
