#pragma once
// The one way into OpenGL: glad's generated 3.3 core loader (with KHR_debug).
// Every GL call in Skinlab goes through glad's function pointers: libOSMesa also
// exports plain gl* symbols, and a direct call would bypass the current context.
#include <string>
#include <vector>

#include <glad/gl.h>

namespace skinlab::gpu {

// Loads glad's pointers for the context just made current, through `get_proc`
// (glfwGetProcAddress, OSMesaGetProcAddress). Throws Error when the context is
// not OpenGL 3.3 core or better. Then turns on KHR_debug output where offered.
using GlProcLoader = GLADloadfunc;
void load_gl(GlProcLoader get_proc);

// Throws Error "GL error after <stage>: GL_INVALID_OPERATION (…)" when glGetError
// reports anything, or when KHR_debug reported an error message since the last
// check. Call it after each stage (upload, draw, read-back).
void check_gl(const char* stage);

// Messages of type error (or high severity) that KHR_debug delivered since the
// last check_gl; empty when the context has no KHR_debug.
const std::vector<std::string>& gl_debug_errors();
// Forgets pending glGetError codes and debug messages (after an error already
// reported another way, such as a shader that failed to compile).
void discard_gl_errors();
bool gl_debug_output_active();

// "GL_VERSION / GL_RENDERER" of the current context, for logs and reports.
std::string gl_description();

}  // namespace skinlab::gpu
