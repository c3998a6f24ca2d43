// skinlab-cli export: the skinned mesh as OBJ, vertices in the mesh's own order.

#include "app/cli/command.hpp"
#include "app/cli/deform.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/pose_options.hpp"
#include "core/io/model_loader.hpp"
#include "core/io/obj_writer.hpp"

namespace skinlab::cli {

namespace {

int run(const Options& o) {
  const std::string out = o.required("--out");
  check_output_name(o, "--out", out, {".obj"}, "mesh");  // export writes OBJ text only
  const DeformChoice deform_choice = choose_deform(o);
  if (o.has("--script") && !o.has("--time")) throw UsageError("export: --script needs --time T, the moment to export");
  const Model model = load_model(o.model_request());
  const PoseChoice choice = choose_pose(model, o);
  Pose pose;
  evaluate(model, choice, pose);
  std::vector<glm::vec3> positions, normals;
  if (choice.bind && choice.blink == 0.0f) {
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
  content.comment =
      "skinlab " + model.name +
      (choice.script ? " script " + o.get("--script") + " time " + o.get("--time")
       : choice.bind ? std::string(" bind pose")
                     : " clip " + model.clips[static_cast<std::size_t>(choice.clip)].name +
                           (o.has("--time") ? " time " + o.get("--time") : " frame " + o.get("--frame", "0"))) +
      (choice.blink > 0.0f ? " blink " + o.get("--blink") : std::string());
  write_obj(out, content);
  report_written(o, out);
  return 0;
}

}  // namespace

const Command& export_command() {
  static const Command c{
      "export",
      "[MODEL]",
      "the skinned mesh of one pose as OBJ, one v line per vertex in the mesh's own order",
      with_model_options(option_list(
          {pose_options({"--frame", "--time", "--bind", "--script"}),
           {"--clip", "--clip-end", "--blink", "--method", "--cor-sigma", OptionUse("--skinning").with_default("cpu"),
            "--quiet", OptionUse("--out").with_value("FILE.obj").with_meaning("the OBJ file written").as_required()}})),
      1,
      run};
  return c;
}

}  // namespace skinlab::cli
