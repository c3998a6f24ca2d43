#pragma once
// Writes a mesh as Wavefront OBJ: v lines in the mesh's vertex order, vt (when
// there are uvs), vn, then f lines, through write_file_atomically (atomic_write.hpp):
// the file appears whole or not at all.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace skinlab {

struct ObjContent {
  const std::vector<glm::vec3>* positions = nullptr;
  const std::vector<glm::vec3>* normals = nullptr;
  const std::vector<glm::vec2>* uvs = nullptr;  // may be null or empty
  const std::vector<std::uint32_t>* indices = nullptr;
  std::string comment;  // first line, after "# "
};

// Throws Error naming the path when it cannot be written; leaves no partial file.
void write_obj(const std::string& path, const ObjContent& content);

}  // namespace skinlab
