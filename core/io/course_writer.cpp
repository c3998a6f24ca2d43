#include "core/io/course_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/io/atomic_write.hpp"
#include "core/io/read_file.hpp"

namespace skinlab {

std::string course_number(double x, int decimals) {
  char buf[64];
  if (decimals < 0) {
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(x)));
    const std::string s = buf;
    return s == "-0" ? "0" : s;
  }
  const double scale = std::pow(10.0, decimals);
  double r = std::round(x * scale) / scale;
  if (r == 0.0) r = 0.0;
  std::snprintf(buf, sizeof buf, "%.*f", decimals, r);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

namespace {

void append_numbers(std::string& out, std::initializer_list<double> xs, int decimals) {
  for (const double x : xs) {
    out += ' ';
    out += course_number(x, decimals);
  }
}

}  // namespace

std::string course_obj_text(const CourseObjContent& c) {
  std::string o;
  o.reserve(c.positions.size() * 160 + c.triangles.size() * 40);
  if (!c.comment.empty()) o += "# " + c.comment + '\n';
  for (const glm::dvec3& p : c.positions) {
    o += 'v';
    append_numbers(o, {p.x, p.y, p.z}, c.decimals.position);
    o += '\n';
  }
  for (const glm::dvec3& n : c.normals) {
    o += "vn";
    append_numbers(o, {n.x, n.y, n.z}, c.decimals.normal);
    o += '\n';
  }
  for (const glm::dvec2& t : c.uvs) {
    o += "vt";
    append_numbers(o, {t.x, t.y}, c.decimals.uv);
    o += '\n';
  }
  for (const auto& row : c.weights) {
    o += "sk";
    for (const auto& [joint, weight] : row) {
      o += ' ' + std::to_string(joint);
      append_numbers(o, {weight}, c.decimals.weight);
    }
    o += '\n';
  }
  const bool with_uv = !c.uvs.empty();
  for (const auto& t : c.triangles) {
    o += 'f';
    for (const std::uint32_t v : t) {
      const std::string i = std::to_string(v + 1);
      o += ' ' + i + (with_uv ? '/' + i + '/' : std::string("//")) + i;
    }
    o += '\n';
  }
  return o;
}

std::string course_skeleton_text(std::span<const CourseJointLine> lines, const std::string& comment, int decimals,
                                 int rotation_decimals) {
  std::string o = comment.empty() ? std::string() : comment + '\n';
  for (const CourseJointLine& l : lines) {
    o += std::to_string(l.parent);
    append_numbers(o, {l.xyz.x, l.xyz.y, l.xyz.z}, decimals);
    append_numbers(o, {l.rotation.x, l.rotation.y, l.rotation.z, l.rotation.w}, rotation_decimals);
    o += '\n';
  }
  return o;
}

std::string course_names_text(std::span<const std::string> names) {
  std::string o;
  for (const std::string& n : names) o += n + '\n';
  return o;
}

std::string course_animation_text(const std::vector<std::vector<CourseLocalFrame>>& frames, double fps,
                                  const std::string& comment, int decimals, int rotation_decimals) {
  std::string o = comment.empty() ? std::string() : comment + '\n';
  if (fps > 0.0) o += "# fps " + course_number(fps, kExactFloat) + '\n';
  for (std::size_t k = 0; k < frames.size(); ++k) {
    o += "# frame " + std::to_string(k) + '\n';
    for (const CourseLocalFrame& f : frames[k]) {
      o += course_number(f.translation.x, decimals);
      append_numbers(o, {f.translation.y, f.translation.z}, decimals);
      append_numbers(o, {f.rotation.x, f.rotation.y, f.rotation.z, f.rotation.w}, rotation_decimals);
      o += '\n';
    }
  }
  return o;
}

std::vector<std::string> write_course_model(const std::string& directory, const std::string& stem, const Model& m) {
  namespace fs = std::filesystem;
  const fs::path dir(directory);
  std::vector<std::string> written;
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    write_file_atomically(path, text);
    written.push_back(path);
  };
  const std::string comment = "skinlab " + m.name;

  CourseObjContent obj;
  obj.comment = comment;
  const std::size_t n = m.mesh.vertex_count();
  for (std::size_t v = 0; v < n; ++v) {
    obj.positions.push_back(glm::dvec3(m.mesh.positions[v]));
    obj.normals.push_back(glm::dvec3(m.mesh.normals[v]));
    if (!m.mesh.uvs.empty()) obj.uvs.push_back(glm::dvec2(m.mesh.uvs[v]));
    auto& row = obj.weights.emplace_back();
    for (int i = 0; i < kMaxInfluences; ++i) {
      const std::size_t k = v * kMaxInfluences + static_cast<std::size_t>(i);
      row[static_cast<std::size_t>(i)] = {m.weights.joints[k], m.weights.weights[k]};
    }
  }
  for (std::size_t t = 0; t + 2 < m.mesh.indices.size(); t += 3)
    obj.triangles.push_back({m.mesh.indices[t], m.mesh.indices[t + 1], m.mesh.indices[t + 2]});
  write(stem + ".obj", course_obj_text(obj));

  // B_j = (q, q t): the line holds q and t = q* B_j.translation.
  std::vector<CourseJointLine> lines;
  for (int j = 0; j < m.joint_count(); ++j) {
    const RigidFrame& b = m.bind_global[static_cast<std::size_t>(j)];
    const glm::dquat q(b.rotation);
    lines.push_back(
        {m.skeleton.parents[static_cast<std::size_t>(j)], glm::conjugate(q) * glm::dvec3(b.translation), q});
  }
  write(stem + ".skeleton", course_skeleton_text(lines, "# " + comment + " (bind pose)", kExactFloat, kExactFloat));
  write(stem + ".names", course_names_text(m.skeleton.names));

  for (const Clip& clip : m.clips) {
    std::vector<std::vector<CourseLocalFrame>> frames(static_cast<std::size_t>(clip.key_count()));
    std::vector<RigidFrame> local(static_cast<std::size_t>(clip.joint_count));
    for (int k = 0; k < clip.key_count(); ++k) {
      sample(clip, static_cast<double>(k), ClipEnd::clamp, local);
      for (const RigidFrame& f : local)
        frames[static_cast<std::size_t>(k)].push_back({glm::dvec3(f.translation), glm::dquat(f.rotation)});
    }
    write(clip.name + ".animations",
          course_animation_text(frames, clip.fps, "# " + comment + " (clip " + clip.name + ")", kExactFloat,
                                kExactFloat));
  }
  if (!m.texture_path.empty() && fs::path(m.texture_path).extension() == ".png")
    write(stem + ".png", read_file(m.texture_path, "texture"));
  return written;
}

}  // namespace skinlab
