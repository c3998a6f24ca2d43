// skinlab-cli inspect MODEL [--clip C] --frame F --joint NAME|INDEX --json
// skinlab-cli inspect MODEL [--clip C] --frame F --vertex INDEX --json
// The numbers behind the deformation: a joint's frames, or a vertex's influences.
#include <charconv>
#include <cmath>
#include <cstdio>

#include "app/cli/command.hpp"
#include "app/cli/deform.hpp"
#include "app/cli/json_writer.hpp"
#include "app/cli/pose_options.hpp"
#include "core/io/model_loader.hpp"

namespace skinlab::cli {

namespace {

void write_vec3(JsonWriter& j, const glm::vec3& v) {
  j.begin_array().value(v.x).value(v.y).value(v.z).end_array();
}

void write_frame(JsonWriter& j, const RigidFrame& f, const glm::mat4& m) {
  j.begin_object();
  const glm::quat q = f.rotation;
  j.key("rotation").begin_array().value(q.x).value(q.y).value(q.z).value(q.w).end_array();
  j.key("translation");
  write_vec3(j, f.translation);
  // Axis and angle of the shorter rotation (q and -q are the same one).
  const glm::quat qs = q.w < 0.0f ? -q : q;
  const float s = std::sqrt(std::max(0.0f, 1.0f - qs.w * qs.w));
  const glm::vec3 axis = s > 1e-6f ? glm::vec3(qs.x, qs.y, qs.z) / s : glm::vec3(1, 0, 0);
  j.key("axis");
  write_vec3(j, axis);
  j.field("angle_degrees", rotation_angle_degrees(q));
  j.key("matrix").begin_array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) j.value(m[c][r]);
  j.end_array();
  j.end_object();
}

void inspect_joint(JsonWriter& j, const Model& model, const Pose& pose, int joint) {
  const auto k = static_cast<std::size_t>(joint);
  const RigidFrame bind = model.bind_global[k];
  const RigidFrame inverse_bind = inverse(bind);
  const RigidFrame skinning = pose.global[k] * inverse_bind;
  j.field("joint", joint);
  j.field("name", model.skeleton.names[k]);
  j.field("parent", model.skeleton.parents[k]);
  j.key("local");
  write_frame(j, pose.local[k], to_mat4(pose.local[k]));
  j.key("global");
  write_frame(j, pose.global[k], to_mat4(pose.global[k]));
  j.key("bind");
  write_frame(j, bind, to_mat4(bind));
  j.key("inverse_bind");
  write_frame(j, inverse_bind, model.inverse_bind[k]);
  j.key("skinning");
  write_frame(j, skinning, pose.skinning[k]);
}

void inspect_vertex(JsonWriter& j, const Model& model, const Pose& pose, const DeformChoice& deform_choice,
                    std::size_t v) {
  const glm::vec3 rest = model.mesh.positions[v];
  j.field("vertex", v);
  j.field("method", skinning_method_name(deform_choice.method));
  j.key("rest");
  write_vec3(j, rest);
  j.key("influences").begin_array();
  glm::vec3 sum(0.0f);
  for (int i = 0; i < kMaxInfluences; ++i) {
    const std::size_t slot = v * kMaxInfluences + static_cast<std::size_t>(i);
    const float w = model.weights.weights[slot];
    if (w == 0.0f) continue;
    const int joint = model.weights.joints[slot];
    const glm::vec3 moved = glm::vec3(pose.skinning[static_cast<std::size_t>(joint)] * glm::vec4(rest, 1.0f));
    sum += w * moved;
    j.begin_object().field("joint", joint).field("name", model.skeleton.names[static_cast<std::size_t>(joint)]);
    j.field("weight", w).key("transformed");
    write_vec3(j, moved);
    j.end_object();
  }
  j.end_array();
  j.key("weighted_sum");  // sum of w_j S_j p0: the linear blend
  write_vec3(j, sum);
  std::vector<glm::vec3> positions, normals;
  deform(model, pose, deform_choice, positions, normals);
  j.key("position");  // what export writes for this vertex, by the chosen method
  write_vec3(j, positions[v]);
  j.key("normal");
  write_vec3(j, normals[v]);
}

int run(const Options& o) {
  if (o.has("--joint") == o.has("--vertex")) throw UsageError("inspect: give one of --joint or --vertex");
  const DeformChoice deform_choice = choose_deform(o, "cpu");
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
    inspect_joint(j, model, pose, require_joint(model, "--joint", o.get("--joint")));
  } else {
    const int v = o.integer("--vertex", -1);
    if (v < 0 || static_cast<std::size_t>(v) >= model.mesh.vertex_count())
      throw UsageError("--vertex " + o.get("--vertex") + ": " + model.name + " has vertices 0 to " +
                       std::to_string(model.mesh.vertex_count() - 1));
    inspect_vertex(j, model, pose, deform_choice, static_cast<std::size_t>(v));
  }
  j.end_object();
  std::printf("%s\n", j.str().c_str());
  return 0;
}

}  // namespace

const Command& inspect_command() {
  static const Command c{
      "inspect", "inspect [MODEL] [--clip C] --frame F (--joint NAME|INDEX | --vertex INDEX) --json",
      with_model_options({"--frame", "--clip", "--bind", "--joint", "--vertex", "--json", "--method", "--skinning"}),
      1, run};
  return c;
}

}  // namespace skinlab::cli
