#include "gpu/shader_sources.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace skinlab::gpu {

namespace {

constexpr std::string_view kInclude = "#include";

std::string_view trimmed_left(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  return first == std::string_view::npos ? std::string_view() : s.substr(first);
}

// The file an #include line names (what follows "#include"): "name", then nothing
// but blanks or a // comment.
std::string_view included_name(std::string_view rest, const std::string& where) {
  rest = trimmed_left(rest);
  const std::size_t close = rest.size() > 1 && rest[0] == '"' ? rest.find('"', 1) : std::string_view::npos;
  if (close == std::string_view::npos || close == 1)
    throw Error(where + ": #include expects a file of shaders/ in double quotes, #include \"name.glsl\"");
  const std::string_view after = trimmed_left(rest.substr(close + 1));
  if (!after.empty() && !after.starts_with("//"))
    throw Error(where + ": #include \"" + std::string(rest.substr(1, close - 1)) + "\" is followed by '" +
                std::string(after) + "'");
  return rest.substr(1, close - 1);
}

// `source` (source string `number`) into out.text; `root` is the file the expansion began with.
void expand(const ShaderSource& source, int number, std::string_view root, std::span<const ShaderSource> library,
            ExpandedSource& out) {
  const std::string_view text = source.text;
  std::size_t line_number = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::string_view directive = trimmed_left(line);
    if (!directive.starts_with(kInclude)) {
      out.text.append(line);
      out.text += '\n';
      continue;
    }
    const std::string where = "shaders/" + std::string(source.name) + ":" + std::to_string(line_number);
    const std::string_view name = included_name(directive.substr(kInclude.size()), where);
    const auto chunk =
        std::find_if(library.begin(), library.end(), [&](const ShaderSource& s) { return s.name == name; });
    if (chunk == library.end())
      throw Error(where + ": #include \"" + std::string(name) + "\": no such file in shaders/");
    const bool seen = std::find(out.included.begin(), out.included.end(), name) != out.included.end();
    if (seen || name == root) {
      out.text += '\n';  // pulled in already: the line stays, empty
      continue;
    }
    out.included.push_back(chunk->name);
    out.text += "#line 1 " + std::to_string(out.included.size()) + "\n";
    expand(*chunk, static_cast<int>(out.included.size()), root, library, out);
    out.text += "#line " + std::to_string(line_number + 1) + " " + std::to_string(number) + "\n";
  }
}

}  // namespace

const ShaderSource& shader_source(std::string_view name) {
  for (const ShaderSource& s : embedded_shader_sources())
    if (s.name == name) return s;
  throw Error("no embedded shader '" + std::string(name) + "'");
}

ExpandedSource expand_includes(const ShaderSource& source, std::span<const ShaderSource> library) {
  ExpandedSource out;
  if (source.text.find(kInclude) == std::string_view::npos) {
    out.text = source.text;  // nothing to expand: the text as it is
    return out;
  }
  out.text.reserve(source.text.size());
  expand(source, 0, source.name, library, out);
  return out;
}

}  // namespace skinlab::gpu
