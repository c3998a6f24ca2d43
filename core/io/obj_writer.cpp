#include "core/io/obj_writer.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "core/io/atomic_write.hpp"

namespace skinlab {

void write_obj(const std::string& path, const ObjContent& c) {
  std::string out;
  out.reserve(c.positions->size() * 80 + c.indices->size() * 12);
  char line[160];
  if (!c.comment.empty()) out += "# " + c.comment + "\n";
  // %.9g (FLT_DECIMAL_DIG): every float reads back exactly, so what a reader
  // recomputes from the file (edge lengths, volumes) is what was measured.
  for (const glm::vec3& p : *c.positions) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    out += line;
  }
  const bool with_uv = c.uvs && !c.uvs->empty();
  if (with_uv)
    for (const glm::vec2& t : *c.uvs) {
      std::snprintf(line, sizeof line, "vt %.9g %.9g\n", t.x, t.y);
      out += line;
    }
  for (const glm::vec3& n : *c.normals) {
    std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z);
    out += line;
  }
  const std::vector<std::uint32_t>& idx = *c.indices;
  for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
    const unsigned a = idx[i] + 1, b = idx[i + 1] + 1, d = idx[i + 2] + 1;
    if (with_uv) std::snprintf(line, sizeof line, "f %u/%u/%u %u/%u/%u %u/%u/%u\n", a, a, a, b, b, b, d, d, d);
    else std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, d, d);
    out += line;
  }
  write_file_atomically(path, out);
}

}  // namespace skinlab
