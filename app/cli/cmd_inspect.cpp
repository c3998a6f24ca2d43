// skinlab-cli inspect: the numbers behind the deformation, a joint's frames or a
// vertex's influences.
#include <cstdio>
#include <utility>

#include "app/cli/command.hpp"
#include "app/cli/deform.hpp"
#include "app/cli/json_writer.hpp"
#include "app/cli/pose_options.hpp"
#include "core/analysis/inspection.hpp"
#include "core/io/model_loader.hpp"
#include "core/skin/centres_of_rotation.hpp"

namespace skinlab::cli {

namespace {

void write_vec3(JsonWriter& j, const glm::vec3& v) { j.begin_array().value(v.x).value(v.y).value(v.z).end_array(); }

void write_quat(JsonWriter& j, const glm::quat& q) {
  j.begin_array().value(q.x).value(q.y).value(q.z).value(q.w).end_array();
}

void write_frame(JsonWriter& j, const FrameNumbers& f) {
  j.begin_object();
  j.key("rotation");
  write_quat(j, f.rotation);
  j.key("translation");
  write_vec3(j, f.translation);
  j.key("axis");  // of the shorter rotation (q and -q are the same one)
  write_vec3(j, f.axis);
  j.field("angle_degrees", f.angle_degrees);
  j.key("matrix").begin_array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) j.value(f.matrix[c][r]);
  j.end_array();
  j.end_object();
}

// The joint's part of the inspection report (core/analysis/inspection.hpp), as JSON.
void write_joint(JsonWriter& j, const JointReport& r) {
  j.field("joint", r.joint);
  j.field("name", r.name);
  j.field("parent", r.parent);
  const std::pair<const char*, const FrameNumbers*> frames[] = {{"local", &r.local},
                                                                {"global", &r.global},
                                                                {"bind", &r.bind},
                                                                {"inverse_bind", &r.inverse_bind},
                                                                {"skinning", &r.skinning}};
  for (const auto& [key, frame] : frames) {
    j.key(key);
    write_frame(j, *frame);
  }
  j.key("dual_quaternion").begin_object();  // S_j's, with its uniform scale as its size
  j.key("real");
  write_quat(j, r.skinning_dual_quaternion.real);
  j.key("dual");
  write_quat(j, r.skinning_dual_quaternion.dual);
  j.end_object();
}

// The vertex's part of the report, and what export writes for it by the chosen method.
void write_vertex(JsonWriter& j, const Model& model, const Pose& pose, const DeformChoice& deform_choice,
                  std::size_t v) {
  const VertexReport r = inspect_vertex(model, pose, v);
  j.field("vertex", v);
  j.field("method", skinning_method_name(deform_choice.method));
  j.key("rest");
  write_vec3(j, r.rest);
  j.key("influences").begin_array();
  for (const InfluenceNumbers& n : r.influences) {
    j.begin_object().field("joint", n.joint).field("name", n.name);
    j.field("weight", n.weight).key("transformed");
    write_vec3(j, n.transformed);
    j.end_object();
  }
  j.end_array();
  j.key("weighted_sum");  // sum of w_j S_j p0: the linear blend
  write_vec3(j, r.methods[SkinningMethod::linear_blend].cpu);
  std::vector<glm::vec3> positions, normals;
  deform(model, pose, deform_choice, positions, normals);
  j.key("position");  // what export writes for this vertex, by the chosen method
  write_vec3(j, positions[v]);
  j.key("normal");
  write_vec3(j, normals[v]);
  if (skinning_method_info(deform_choice.method).needs.centres) {
    j.key("centre_of_rotation");  // p*_v, the centre the vertex turns about
    write_vec3(j, deform_choice.cor.centres().model_centres(model)->centres[v]);
  }
}

int run(const Options& o) {
  if (o.has("--joint") == o.has("--vertex")) throw UsageError("inspect: give one of --joint or --vertex");
  const DeformChoice deform_choice = choose_deform(o);
  const Model model = load_model(o.model_request());
  const PoseChoice choice = choose_pose(model, o);
  Pose pose;
  evaluate(model, choice, pose);
  JsonWriter j;
  j.begin_object();
  j.field("model", model.name);
  if (choice.clip >= 0 && !choice.bind) {
    j.field("clip", model.clips[static_cast<std::size_t>(choice.clip)].name);
    j.field("frame", choice.frame);
  } else {
    j.field("bind", true);
  }
  if (o.has("--joint")) {
    write_joint(j, inspect_joint(model, pose, require_joint(model, "--joint", o.get("--joint"))));
  } else {
    const int v = o.integer("--vertex", -1);
    if (v < 0 || static_cast<std::size_t>(v) >= model.mesh.vertex_count())
      throw UsageError("--vertex " + o.get("--vertex") + ": " + model.name + " has vertices 0 to " +
                       std::to_string(model.mesh.vertex_count() - 1));
    write_vertex(j, model, pose, deform_choice, static_cast<std::size_t>(v));
  }
  j.end_object();
  std::printf("%s\n", j.str().c_str());
  return 0;
}

}  // namespace

const Command& inspect_command() {
  static const Command c{
      "inspect",
      "[MODEL]",
      "the numbers behind a pose as JSON, the viewer's inspector: a joint's frames, or a vertex's influences",
      with_model_options(
          option_list({pose_options({"--frame", "--bind"}),
                       {"--clip", "--method", "--cor-sigma", OptionUse("--skinning").with_default("cpu"),
                        OptionUse("--json").with_meaning("accepted: the report is always one JSON object"),
                        OptionUse("--joint").in_group("subject").as_required(),
                        OptionUse("--vertex").in_group("subject").as_required()}})),
      1,
      run};
  return c;
}

}  // namespace skinlab::cli
