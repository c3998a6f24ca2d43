// The fuzz targets' generated seeds, written into OUT/TARGET/: a small cylinder
// (6 around, 4 along, 3 joints) in the course's formats (.obj with sk lines,
// .skeleton, its bend clip as .animations, .names) and as the import pipe's bytes,
// the project's cat as those bytes too, and a small PNG. tests/fuzz/run.sh adds the
// files of assets/cat, of the course's cat and docs/formats.md's script beside them.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/gtc/quaternion.hpp>

#include "core/error.hpp"
#include "core/model/cylinder.hpp"
#include "core/io/image_file.hpp"
#include "core/io/model_loader.hpp"
#include "core/io/model_wire.hpp"

using namespace skinlab;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

std::string frame_line(const glm::vec3& t, const glm::quat& q) {
  std::ostringstream s;
  s << t.x << ' ' << t.y << ' ' << t.z << ' ' << q.x << ' ' << q.y << ' ' << q.z << ' ' << q.w << '\n';
  return s.str();
}

std::string course_obj(const Model& m) {
  std::ostringstream s;
  s << "# a small cylinder, the course's layout\n";
  for (const glm::vec3& p : m.mesh.positions) s << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const glm::vec2& t : m.mesh.uvs) s << "vt " << t.x << ' ' << t.y << '\n';
  for (const glm::vec3& n : m.mesh.normals) s << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
  for (std::size_t v = 0; v < m.mesh.positions.size(); ++v) {
    s << "sk";
    for (int i = 0; i < kMaxInfluences; ++i)
      s << ' ' << m.weights.joints[v * kMaxInfluences + i] << ' ' << m.weights.weights[v * kMaxInfluences + i];
    s << '\n';
  }
  for (std::size_t t = 0; t + 2 < m.mesh.indices.size(); t += 3) {
    s << 'f';
    for (int c = 0; c < 3; ++c)
      s << ' ' << m.mesh.indices[t + c] + 1 << '/' << m.mesh.indices[t + c] + 1 << '/' << m.mesh.indices[t + c] + 1;
    s << '\n';
  }
  return s.str();
}

// Each line "parent x y z q": B_j = (q, q t), so t = q* B_j.translation.
std::string course_skeleton(const Model& m) {
  std::ostringstream s;
  s << "# the cylinder's bind pose\n";
  for (int j = 0; j < m.joint_count(); ++j) {
    const RigidFrame& b = m.bind_global[static_cast<std::size_t>(j)];
    s << m.skeleton.parents[static_cast<std::size_t>(j)] << ' '
      << frame_line(glm::inverse(b.rotation) * b.translation, b.rotation);
  }
  return s.str();
}

std::string course_animation(const Clip& clip) {
  std::ostringstream s;
  s << "# fps " << clip.fps << '\n';
  for (int k = 0; k < clip.key_count(); ++k) {
    s << "# frame " << k << '\n';
    for (const RigidFrame& f : clip.key(k)) s << frame_line(f.translation, f.rotation);
  }
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: skinlab_fuzz_seeds OUT SOURCE_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  try {
    CylinderParams p;
    p.samples_around = 6;
    p.samples_along = 4;
    const Model cylinder = make_cylinder(p);
    write(out / "course_obj", "cylinder.obj", course_obj(cylinder));
    write(out / "skeleton", "cylinder.skeleton", course_skeleton(cylinder));
    write(out / "animations", "cylinder_bend.animations", course_animation(cylinder.clips.front()));
    std::string names;
    for (const std::string& n : cylinder.skeleton.names) names += n + "\n";
    write(out / "names", "cylinder.names", names);
    write(out / "model_wire", "cylinder.wire", serialize_model(cylinder));
    ModelRequest own_cat;
    own_cat.model = (fs::path(argv[2]) / "assets" / "cat").string();
    write(out / "model_wire", "cat.wire", serialize_model(load_model(own_cat)));
    Image image;
    image.width = 4;
    image.height = 3;
    for (int i = 0; i < 12; ++i) image.rgba.insert(image.rgba.end(), {std::uint8_t(20 * i), 80, 160, 255});
    fs::create_directories(out / "texture");
    write_png((out / "texture" / "small.png").string(), image);
  } catch (const Error& e) {
    std::fprintf(stderr, "skinlab_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
