// skinlab-cli export MODEL --frame F [--clip C] [--weights W] [--bind] --out FILE.obj:
// the skinned mesh as OBJ, vertices in the mesh's own order.
#include <cstdio>

#include "app/cli/command.hpp"
#include "app/cli/deform.hpp"
#include "app/cli/pose_options.hpp"
#include "core/model_loader.hpp"
#include "core/obj_writer.hpp"

namespace skinlab::cli {

namespace {

int run(const Options& o) {
  const std::string out = o.required("--out");
  const DeformChoice deform_choice = choose_deform(o, "cpu");
  const Model model = load_model(o.model_request());
  const PoseChoice choice = choose_pose(model, o);
  Pose pose;
  evaluate(model, choice, pose);
  std::vector<glm::vec3> positions, normals;
  if (choice.bind) {
    positions = model.mesh.positions;
    normals = model.mesh.normals;
  } else {
    deform(model, pose, deform_choice, positions, normals);
  }
  ObjContent content;
  content.positions = &positions;
  content.normals = &normals;
  content.uvs = &model.mesh.uvs;
  content.indices = &model.mesh.indices;
  content.comment = "skinlab " + model.name +
                    (choice.bind ? std::string(" bind pose")
                                 : " clip " + model.clips[static_cast<std::size_t>(choice.clip)].name + " frame " +
                                       o.get("--frame", "0"));
  write_obj(out, content);
  return 0;
}

}  // namespace

const Command& export_command() {
  static const Command c{
      "export", "export [MODEL] --frame F [--clip C] [--weights rigid|linear|smooth] [--bind] --out FILE.obj",
      {"--frame", "--clip", "--weights", "--band", "--bind", "--out", "--skinning", "--method", "--mesh", "--skeleton",
       "--animation", "--texture", "--names"},
      1, run};
  return c;
}

}  // namespace skinlab::cli
