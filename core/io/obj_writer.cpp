#include "core/io/obj_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"

namespace skinlab {

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error(path + ": cannot write: " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw Error(path + ": cannot write: " + std::strerror(err));
  }
}

void write_obj(const std::string& path, const ObjContent& c) {
  std::string out;
  out.reserve(c.positions->size() * 80 + c.indices->size() * 12);
  char line[160];
  if (!c.comment.empty()) out += "# " + c.comment + "\n";
  for (const glm::vec3& p : *c.positions) {
    std::snprintf(line, sizeof line, "v %.7g %.7g %.7g\n", p.x, p.y, p.z);
    out += line;
  }
  const bool with_uv = c.uvs && !c.uvs->empty();
  if (with_uv)
    for (const glm::vec2& t : *c.uvs) {
      std::snprintf(line, sizeof line, "vt %.7g %.7g\n", t.x, t.y);
      out += line;
    }
  for (const glm::vec3& n : *c.normals) {
    std::snprintf(line, sizeof line, "vn %.7g %.7g %.7g\n", n.x, n.y, n.z);
    out += line;
  }
  const std::vector<std::uint32_t>& idx = *c.indices;
  for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
    const unsigned a = idx[i] + 1, b = idx[i + 1] + 1, d = idx[i + 2] + 1;
    if (with_uv)
      std::snprintf(line, sizeof line, "f %u/%u/%u %u/%u/%u %u/%u/%u\n", a, a, a, b, b, b, d, d, d);
    else
      std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, d, d);
    out += line;
  }
  write_file_atomically(path, out);
}

}  // namespace skinlab
