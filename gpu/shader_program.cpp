#include "gpu/shader_program.hpp"

#include <utility>

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

const char* stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_FRAGMENT_SHADER: return "fragment";
    default: return "unknown";
  }
}

std::string trimmed(std::string log) {
  while (!log.empty() && (log.back() == '\n' || log.back() == ' ' || log.back() == '\0')) log.pop_back();
  // One line for the user: the driver's lines joined.
  for (char& c : log)
    if (c == '\n') c = ' ';
  return log;
}

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return trimmed(log);
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return trimmed(log);
}

}  // namespace

ShaderProgram::ShaderProgram(const ProgramDesc& desc) {
  std::string prefix = "#version 330 core\n";
  std::string defines;
  for (const std::string& d : desc.defines) {
    prefix += "#define " + d + "\n";
    if (!defines.empty()) defines += ' ';
    defines += d;
  }
  prefix += "#line 1\n";
  for (const ShaderStage& s : desc.stages) {
    if (!label_.empty()) label_ += '+';
    label_ += s.source->name;
  }
  if (!defines.empty()) label_ += " [" + defines + "]";

  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
    if (id_ != 0) glDeleteProgram(id_);
    id_ = 0;
    discard_gl_errors();
  };
  for (const ShaderStage& s : desc.stages) {
    const GLuint shader = glCreateShader(s.type);
    shaders.push_back(shader);
    const GLchar* texts[2] = {prefix.c_str(), s.source->text.data()};
    const GLint lengths[2] = {static_cast<GLint>(prefix.size()), static_cast<GLint>(s.source->text.size())};
    glShaderSource(shader, 2, texts, lengths);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      const std::string log = shader_log(shader);
      cleanup();
      throw Error("shaders/" + std::string(s.source->name) + ": " + stage_name(s.type) +
                  " shader does not compile" + (defines.empty() ? "" : " (with " + defines + ")") + ": " + log);
    }
  }
  id_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(id_, s);
  if (!desc.feedback_varyings.empty()) {
    std::vector<const GLchar*> names;
    for (const std::string& v : desc.feedback_varyings) names.push_back(v.c_str());
    glTransformFeedbackVaryings(id_, static_cast<GLsizei>(names.size()), names.data(), GL_SEPARATE_ATTRIBS);
  }
  glLinkProgram(id_);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = program_log(id_);
    const std::string label = label_;
    cleanup();
    throw Error("shaders/" + label + ": program does not link: " + log);
  }
  for (GLuint s : shaders) {
    glDetachShader(id_, s);
    glDeleteShader(s);
  }
  check_gl(("building " + label_).c_str());
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : id_(std::exchange(other.id_, 0)), label_(std::move(other.label_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
    label_ = std::move(other.label_);
  }
  return *this;
}

void ShaderProgram::use() const { glUseProgram(id_); }

GLint ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

}  // namespace skinlab::gpu
