#include "gpu/shader_program.hpp"

#include <optional>

#include "core/error.hpp"
#include "gpu/shader_interface.hpp"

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

// A shader's or a program's info log (glGetShaderiv + glGetShaderInfoLog, or the program pair).
template <class GetIv, class GetLog>
std::string info_log(GLuint object, GetIv get_iv, GetLog get_log) {
  GLint length = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  get_log(object, length, nullptr, log.data());
  return trimmed(log);
}

std::string shader_log(GLuint shader) { return info_log(shader, glGetShaderiv, glGetShaderInfoLog); }
std::string program_log(GLuint program) { return info_log(program, glGetProgramiv, glGetProgramInfoLog); }

// Compiles `prefix` then the file, its #includes expanded, into `shader`: the
// driver's log when it fails (with the files the log's source string numbers name), else nothing.
std::optional<std::string> compile(GLuint shader, const std::string& prefix, const ShaderSource& source) {
  const ExpandedSource expanded = expand_includes(source);
  const GLchar* texts[2] = {prefix.c_str(), expanded.text.c_str()};
  const GLint lengths[2] = {static_cast<GLint>(prefix.size()), static_cast<GLint>(expanded.text.size())};
  glShaderSource(shader, 2, texts, lengths);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return std::nullopt;
  std::string log = shader_log(shader);
  for (std::size_t k = 0; k < expanded.included.size(); ++k)
    log += " [source string " + std::to_string(k + 1) + ": shaders/" + std::string(expanded.included[k]) + "]";
  return log;
}

std::size_t g_linked_programs = 0;  // the render thread's, as GL is

}  // namespace

std::size_t linked_program_count() { return g_linked_programs; }

ShaderProgram::ShaderProgram(const ProgramDesc& desc) {
  std::string prefix = "#version 330 core\n";
  std::string defines;
  for (const std::string& d : desc.defines) {
    prefix += "#define " + d + "\n";
    if (!defines.empty()) defines += ' ';
    defines += d;
  }
  prefix += shader_interface_defines();
  prefix += desc.declarations;
  prefix += "#line 1\n";
  for (const ShaderStage& s : desc.stages) {
    if (!label_.empty()) label_ += '+';
    label_ += s.source->name;
  }
  if (!defines.empty()) label_ += " [" + defines + "]";

  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
    id_.reset();
    discard_gl_errors();
  };
  for (const ShaderStage& s : desc.stages) {
    shaders.push_back(glCreateShader(s.type));
    if (const std::optional<std::string> log = compile(shaders.back(), prefix, *s.source)) {
      cleanup();
      throw Error("shaders/" + std::string(s.source->name) + ": " + stage_name(s.type) + " shader does not compile" +
                  (defines.empty() ? "" : " (with " + defines + ")") + ": " + *log);
    }
  }
  id_.reset(glCreateProgram());
  const GLuint id = id_.get();
  for (GLuint s : shaders) glAttachShader(id, s);
  if (!desc.feedback_varyings.empty()) {
    std::vector<const GLchar*> names;
    for (const std::string& v : desc.feedback_varyings) names.push_back(v.c_str());
    glTransformFeedbackVaryings(id, static_cast<GLsizei>(names.size()), names.data(), GL_SEPARATE_ATTRIBS);
  }
  glLinkProgram(id);
  GLint ok = GL_FALSE;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = program_log(id);
    const std::string label = label_;
    cleanup();
    throw Error("shaders/" + label + ": program does not link: " + log);
  }
  for (GLuint s : shaders) {
    glDetachShader(id, s);
    glDeleteShader(s);
  }
  check_gl(("building " + label_).c_str());
  ++g_linked_programs;
}

void ShaderProgram::use() const { glUseProgram(id_.get()); }

GLint ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(id_.get(), name); }

}  // namespace skinlab::gpu
