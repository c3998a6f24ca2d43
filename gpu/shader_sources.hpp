#pragma once
// The GLSL sources of shaders/, embedded into the binary at build time
// (gpu/embed_shaders.cmake writes them as string literals), so an installed
// binary needs no source tree.
#include <span>
#include <string_view>

namespace skinlab::gpu {

struct ShaderSource {
  std::string_view name;  // file name in shaders/, e.g. "mesh.vert"
  std::string_view text;  // the file's contents, without a #version line
};

// Every file of shaders/, sorted by name.
std::span<const ShaderSource> embedded_shader_sources();

// The embedded file called `name`; throws Error when there is none.
const ShaderSource& shader_source(std::string_view name);

}  // namespace skinlab::gpu
