#include "gpu/shader_sources.hpp"

#include <string>

#include "core/error.hpp"

namespace skinlab::gpu {

const ShaderSource& shader_source(std::string_view name) {
  for (const ShaderSource& s : embedded_shader_sources())
    if (s.name == name) return s;
  throw Error("no embedded shader '" + std::string(name) + "'");
}

}  // namespace skinlab::gpu
