// The course's OBJ: the standard part through tinyobjloader, the sk lines here.
// tinyobjloader reads a bad number as 0, a bad face index only as a warning and a
// file cut short without complaint, so one pass here first checks every line the
// loader will read (numbers, corner syntax) and records where each face is, and the
// counts are compared afterwards.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <climits>

#include "core/io/course_obj.hpp"
#include "core/io/line_reader.hpp"

namespace skinlab {

namespace {

constexpr int kMaxCorners = 255;  // tinyobjloader counts a face's corners in a byte

// A corner's index past the lines of its kind read so far: OBJ allows it, but the
// file's end must bring that many (checked before anything is indexed).
struct ForwardIndex {
  long line;
  int corner;  // from 0
  int kind;    // 0 v, 1 vt, 2 vn
  long index;  // from 1
};

struct ObjScan {
  std::size_t v = 0, vt = 0, vn = 0;
  std::vector<long> face_lines;       // line of each f, in file order
  std::vector<ForwardIndex> forward;  // usually none
  long last_line = 0;
  std::vector<long> sk_lines;   // line of each sk, in file order
  std::vector<float> raw_sums;  // per sk line, before normalization
};

void expect_numbers(const LineReader& r, std::string_view rest, int at_least, int at_most, const char* what) {
  Fields fields(r, rest);
  int n = 0;
  while (!fields.at_end()) {
    if (n == at_most) fields.expect_end(what);
    fields.check_real(n == 0 ? "x" : n == 1 ? "y" : n == 2 ? "z" : "coordinate");
    ++n;
  }
  if (n < at_least) throw r.error(std::string("too few numbers: the line should hold ") + what);
}

const char* const kIndexKinds[3] = {"v", "vt", "vn"};

// One index of a corner, non-zero and within int (tinyobjloader keeps 32 bits:
// 4294967298 would become 2); a negative (relative) one may reach back at most to
// the first line of its kind read so far, a positive one past them is recorded.
void expect_index(const LineReader& r, std::string_view corner, int corner_number, int kind, long index,
                  const std::size_t (&seen)[3], std::vector<ForwardIndex>& forward) {
  if (index > INT_MAX || index < -INT_MAX)
    throw r.error("face corner '" + std::string(corner) + "': " + kIndexKinds[kind] + " index " +
                  std::to_string(index) + " is beyond the largest index an OBJ reader keeps (" +
                  std::to_string(INT_MAX) + ")");
  if (index < 0 && static_cast<std::size_t>(-index) > seen[kind])
    throw r.error("face corner '" + std::string(corner) + "': relative index " + std::to_string(index) +
                  " reaches before the first " + kIndexKinds[kind] + " (" + std::to_string(seen[kind]) + " so far)");
  if (index > 0 && static_cast<std::size_t>(index) > seen[kind])
    forward.push_back({r.number(), corner_number, kind, index});
}

// "i", "i/j", "i//k" or "i/j/k", each a non-zero integer index (expect_index).
void expect_corner(const LineReader& r, std::string_view corner, int corner_number, const std::size_t (&seen)[3],
                   std::vector<ForwardIndex>& forward) {
  int parts = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = corner.find('/', start);
    const std::string_view part = corner.substr(start, slash == std::string_view::npos ? slash : slash - start);
    ++parts;
    long index = 0;
    const bool may_be_empty = parts == 2;  // "i//k"
    if (!(part.empty() && may_be_empty && slash != std::string_view::npos)) {
      if (!parse_long(part, index) || index == 0)
        throw r.error("face corner '" + std::string(corner) + "' is not of the form v, v/vt, v//vn or v/vt/vn " +
                      "with non-zero integer indices");
      expect_index(r, corner, corner_number, parts - 1, index, seen, forward);
    }
    if (slash == std::string_view::npos) break;
    if (parts == 3) throw r.error("face corner '" + std::string(corner) + "' has more than three indices");
    start = slash + 1;
  }
}

void read_sk(const LineReader& r, std::string_view rest, int joint_count, SkinWeights& weights,
             std::vector<float>& sums) {
  static_assert(kMaxInfluences == 6, "an sk line of the course's format holds six joint/weight pairs");
  Fields fields(r, rest);
  int joints[kMaxInfluences];
  float w[kMaxInfluences];
  double sum = 0.0;
  for (int i = 0; i < kMaxInfluences; ++i) {
    const long j = fields.integer("sk joint");
    if (j < 0 || j >= joint_count)
      throw r.error("sk joint " + std::to_string(j) + " is beyond the skeleton's " + std::to_string(joint_count) +
                    " joints (0 to " + std::to_string(joint_count - 1) + ")");
    w[i] = fields.real("sk weight");
    if (w[i] < 0.0f) throw r.error("sk weight " + std::to_string(w[i]) + " is negative");
    joints[i] = static_cast<int>(j);
    sum += w[i];
  }
  fields.expect_end("six joint/weight pairs");
  if (!(sum > 0.0)) throw r.error("the sk weights sum to 0: the vertex follows no joint");
  for (int i = 0; i < kMaxInfluences; ++i) {
    weights.joints.push_back(joints[i]);
    weights.weights.push_back(static_cast<float>(w[i] / sum));
  }
  sums.push_back(static_cast<float>(sum));
}

ObjScan scan(const std::string& path, const std::string& text, int joint_count, SkinWeights& weights) {
  ObjScan s;
  LineReader r(path, text);
  while (r.next()) {
    std::string_view rest;
    const std::string_view word = first_word(r.line(), rest);
    if (word == "v") {
      ++s.v;
      expect_numbers(r, rest, 3, 7, "x y z (and optionally w or r g b)");
    } else if (word == "vt") {
      ++s.vt;
      expect_numbers(r, rest, 2, 3, "u v (and optionally w)");
    } else if (word == "vn") {
      ++s.vn;
      expect_numbers(r, rest, 3, 3, "x y z");
    } else if (word == "sk") {
      s.sk_lines.push_back(r.number());
      read_sk(r, rest, joint_count, weights, s.raw_sums);
    } else if (word == "f") {
      Fields fields(r, rest);
      int corners = 0;
      for (std::string_view c = fields.token(); !c.empty(); c = fields.token()) {
        if (corners == kMaxCorners) throw r.error("a face may have at most 255 corners");
        expect_corner(r, c, corners, {s.v, s.vt, s.vn}, s.forward);
        ++corners;
      }
      if (corners < 3) throw r.error("a face needs at least 3 corners, this one has " + std::to_string(corners));
      s.face_lines.push_back(r.number());
    }
  }
  s.last_line = r.number();
  return s;
}

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == '.')) line.pop_back();
  return line;
}

// tinyobjloader's warnings, one a line, less those about materials; the first, or "".
std::string first_serious_warning(const std::string& warnings) {
  std::size_t start = 0;
  while (start < warnings.size()) {
    const std::size_t end = std::min(warnings.find('\n', start), warnings.size());
    const std::string line = first_line(warnings.substr(start, end - start));
    if (!line.empty() && line.find("material") == std::string::npos && line.find(".mtl") == std::string::npos)
      return line;
    start = end + 1;
  }
  return "";
}

// The scan's counts: v lines, one sk line a v, f lines, and each index a corner gave
// past the lines read so far within the whole file's.
void check_line_counts(const std::string& path, const ObjScan& s, bool sk_optional) {
  if (s.v == 0) throw file_error(path, s.last_line, "no v lines: not a mesh");
  const std::size_t sk = s.sk_lines.size();
  if (sk == 0 && !sk_optional) throw file_error(path, s.last_line, "no sk lines: the course's OBJ gives one per v");
  if (sk != 0 && sk != s.v) {
    // At the first sk too many, or at the last one when they fall short.
    const long line = sk > s.v ? s.sk_lines[s.v] : s.sk_lines.back();
    throw file_error(path, line,
                     std::to_string(sk) + " sk lines for " + std::to_string(s.v) +
                         " v lines: the course's OBJ gives one per v, in v order");
  }
  if (s.face_lines.empty()) throw file_error(path, s.last_line, "no f lines (truncated?)");
  const std::size_t totals[3] = {s.v, s.vt, s.vn};
  for (const ForwardIndex& f : s.forward)
    if (static_cast<std::size_t>(f.index) > totals[f.kind])
      throw file_error(path, f.line,
                       "corner " + std::to_string(f.corner + 1) + " refers to " + kIndexKinds[f.kind] + " " +
                           std::to_string(f.index) + " but the file has " + std::to_string(totals[f.kind]) + " " +
                           kIndexKinds[f.kind] + " lines");
}

// tinyobjloader's reading of `text`, which must find the v, vt and vn the scan counted.
void parse_checked(const std::string& path, const std::string& text, const ObjScan& s, tinyobj::ObjReader& reader) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // one face per f line, so faces map back to their lines
  config.vertex_color = false;
  if (!reader.ParseFromString(text, "", config)) throw Error(path + ": " + first_line(reader.Error()));
  const tinyobj::attrib_t& a = reader.GetAttrib();
  if (a.vertices.size() != 3 * s.v || a.texcoords.size() != 2 * s.vt || a.normals.size() != 3 * s.vn)
    throw Error(path + ": tinyobjloader read " + std::to_string(a.vertices.size() / 3) + " v, " +
                std::to_string(a.texcoords.size() / 2) + " vt, " + std::to_string(a.normals.size() / 3) +
                " vn where the file has " + std::to_string(s.v) + ", " + std::to_string(s.vt) + ", " +
                std::to_string(s.vn));
}

// One corner of a face, for its errors: "FILE:LINE: corner C ...". Spelled out only
// on an error: this runs for every corner of the mesh.
struct CornerAt {
  const std::string& path;
  long line;
  unsigned corner;  // from 0
  Error error(const std::string& what) const {
    return file_error(path, line, "corner " + std::to_string(corner + 1) + " " + what);
  }
};

// The corner's v, its vt and vn within the file's counts.
std::size_t checked_vertex(const CornerAt& at, const tinyobj::index_t& i, const ObjScan& s) {
  if (i.vertex_index < 0 || static_cast<std::size_t>(i.vertex_index) >= s.v)
    throw at.error("refers to v " + std::to_string(i.vertex_index + 1) + " but the file has " + std::to_string(s.v) +
                   " v lines");
  if (i.texcoord_index >= 0 && static_cast<std::size_t>(i.texcoord_index) >= s.vt)
    throw at.error("refers to vt " + std::to_string(i.texcoord_index + 1) + " but the file has " +
                   std::to_string(s.vt) + " vt lines");
  if (i.normal_index >= 0 && static_cast<std::size_t>(i.normal_index) >= s.vn)
    throw at.error("refers to vn " + std::to_string(i.normal_index + 1) + " but the file has " + std::to_string(s.vn) +
                   " vn lines");
  if (i.texcoord_index < -1 || i.normal_index < -1)
    throw at.error("has a relative vt or vn index before the start of the file");
  return static_cast<std::size_t>(i.vertex_index);
}

// A per-v attribute (vt or vn, `dim` floats each in `values`): v keeps the index
// its first corner gave it (`index_of`, -1 before any); a second, different value
// for the same v cannot be kept.
void claim_attribute(std::vector<int>& index_of, std::size_t v, int index, const std::vector<float>& values, int dim,
                     const char* kind, const char* noun, const CornerAt& at) {
  if (index < 0) return;
  if (index_of[v] < 0) {
    index_of[v] = index;
    return;
  }
  const auto same = [&](int x, int y) {
    for (int k = 0; k < dim; ++k)
      if (values[static_cast<std::size_t>(dim * x + k)] != values[static_cast<std::size_t>(dim * y + k)]) return false;
    return true;
  };
  if (index_of[v] != index && !same(index_of[v], index))
    throw at.error("gives v " + std::to_string(v + 1) + " " + kind + " " + std::to_string(index + 1) +
                   " where another face gave it " + kind + " " + std::to_string(index_of[v] + 1) +
                   ": the course's format has one " + noun + " per v");
}

// The faces tinyobjloader read, each checked at its f line and fanned into the
// mesh's triangles from its first corner; uv_of / normal_of (one a v, -1) get the
// vt / vn index each v has from its first corner.
void read_faces(const std::string& path, const ObjScan& s, const tinyobj::ObjReader& reader, Mesh& mesh,
                std::vector<int>& uv_of, std::vector<int>& normal_of) {
  const tinyobj::attrib_t& a = reader.GetAttrib();
  std::size_t face = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t corner = 0;
    for (const unsigned char count : shape.mesh.num_face_vertices) {
      if (face >= s.face_lines.size()) throw Error(path + ": tinyobjloader read more faces than the file has");
      const long line = s.face_lines[face++];
      for (unsigned c = 0; c < count; ++c) {
        const CornerAt at{path, line, c};
        const tinyobj::index_t& i = shape.mesh.indices[corner + c];
        const std::size_t v = checked_vertex(at, i, s);
        claim_attribute(uv_of, v, i.texcoord_index, a.texcoords, 2, "vt", "uv", at);
        claim_attribute(normal_of, v, i.normal_index, a.normals, 3, "vn", "normal", at);
        if (c >= 2) {  // a fan from the first corner (corners before this one are checked)
          mesh.indices.push_back(static_cast<std::uint32_t>(shape.mesh.indices[corner].vertex_index));
          mesh.indices.push_back(static_cast<std::uint32_t>(shape.mesh.indices[corner + c - 1].vertex_index));
          mesh.indices.push_back(static_cast<std::uint32_t>(v));
        }
      }
      corner += count;
    }
  }
  if (face != s.face_lines.size())
    throw file_error(path, s.face_lines[face < s.face_lines.size() ? face : 0],
                     "tinyobjloader dropped this face (" + std::to_string(face) + " of " +
                         std::to_string(s.face_lines.size()) + " read)");
}

// Each v's uv (where the file has vt lines; (0, 0) for a v no face gives one) and
// normal (computed from the faces for a v no face gives one).
void set_uvs_and_normals(const tinyobj::attrib_t& a, std::size_t vt, const std::vector<int>& uv_of,
                         const std::vector<int>& normal_of, Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (vt > 0) {
    mesh.uvs.resize(n, glm::vec2(0.0f));
    for (std::size_t v = 0; v < n; ++v)
      if (uv_of[v] >= 0) {
        const auto k = static_cast<std::size_t>(uv_of[v]);
        mesh.uvs[v] = {a.texcoords[2 * k], a.texcoords[2 * k + 1]};
      }
  }
  mesh.normals.resize(n);
  bool missing_normal = false;
  for (std::size_t v = 0; v < n; ++v) {
    if (normal_of[v] < 0) {
      missing_normal = true;
      continue;
    }
    const auto k = static_cast<std::size_t>(normal_of[v]);
    mesh.normals[v] = {a.normals[3 * k], a.normals[3 * k + 1], a.normals[3 * k + 2]};
  }
  if (missing_normal) {
    const std::vector<glm::vec3> computed = compute_vertex_normals(mesh.positions, mesh.indices);
    for (std::size_t v = 0; v < n; ++v)
      if (normal_of[v] < 0) mesh.normals[v] = computed[v];
  }
}

}  // namespace

CourseMesh read_course_obj(const std::string& path, int joint_count, bool sk_optional) {
  const std::string text = read_text_file(path);
  CourseMesh out;
  const ObjScan s = scan(path, text, joint_count, out.weights);
  check_line_counts(path, s, sk_optional);
  tinyobj::ObjReader reader;
  parse_checked(path, text, s, reader);

  const tinyobj::attrib_t& a = reader.GetAttrib();
  const std::size_t n = s.v;
  Mesh& mesh = out.mesh;
  mesh.positions.resize(n);
  for (std::size_t v = 0; v < n; ++v)
    mesh.positions[v] = {a.vertices[3 * v], a.vertices[3 * v + 1], a.vertices[3 * v + 2]};
  std::vector<int> uv_of(n, -1), normal_of(n, -1);
  read_faces(path, s, reader, mesh, uv_of, normal_of);
  // Anything else it noticed is an error too (the course's files give it nothing to
  // say), except materials: the course has none, and a mesh naming some loads without.
  if (const std::string warning = first_serious_warning(reader.Warning()); !warning.empty())
    throw Error(path + ": " + warning);
  set_uvs_and_normals(a, s.vt, uv_of, normal_of, mesh);

  if (s.raw_sums.empty()) return out;
  out.weight_sum_min = out.weight_sum_max = s.raw_sums.front();
  for (const float x : s.raw_sums) {
    out.weight_sum_min = std::min(out.weight_sum_min, x);
    out.weight_sum_max = std::max(out.weight_sum_max, x);
  }
  return out;
}

}  // namespace skinlab
