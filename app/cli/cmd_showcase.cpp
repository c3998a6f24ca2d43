// skinlab-cli showcase: what `make run` does until the viewer exists — export
// the cylinder bent by 60 degrees and say where it went.
#include <cstdio>
#include <filesystem>

#include "app/cli/command.hpp"
#include "core/cylinder.hpp"
#include "core/obj_writer.hpp"
#include "core/pose.hpp"

namespace skinlab::cli {

namespace {

int run(const Options& o) {
  const std::string dir = o.get("--out", "build/showcase");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const Model model = make_cylinder(CylinderParams{});
  Pose pose;
  evaluate_pose(model, 0, 2.0, ClipEnd::clamp, pose);  // key 2 of "bend": 60 degrees
  std::vector<glm::vec3> positions, normals;
  skin_linear_blend(model, pose, positions, normals);
  const std::string path = dir + "/cylinder_bent_60.obj";
  write_obj(path, {&positions, &normals, &model.mesh.uvs, &model.mesh.indices,
                   "skinlab cylinder, linear weights, bent by 60 degrees"});
  std::printf("wrote %s (the two-bone cylinder bent by 60 degrees at joint 1, linear weights)\n", path.c_str());
  return 0;
}

}  // namespace

const Command& showcase_command() {
  static const Command c{"showcase", "showcase [--out DIR]", {"--out"}, 0, run};
  return c;
}

}  // namespace skinlab::cli
