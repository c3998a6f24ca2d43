// skinlab-cli measure: what the skinning method costs in that pose, against the rest pose (see
// core/analysis/deformation_measures.hpp for the definitions). With --over-clip,
// every frame by several methods (measure_over_clip.hpp).
#include <cstdio>

#include "app/cli/command.hpp"
#include "app/cli/deform.hpp"
#include "app/cli/json_writer.hpp"
#include "app/cli/measure_over_clip.hpp"
#include "app/cli/pose_options.hpp"
#include "app/common/computed_weights.hpp"
#include "core/analysis/deformation_measures.hpp"
#include "core/io/model_loader.hpp"

namespace skinlab::cli {

namespace {

int run(const Options& o) {
  if (o.has("--over-clip")) return measure_over_clip(o);
  if (o.has("--csv") || o.has("--plot")) throw UsageError("--csv and --plot go with --over-clip");
  o.required("--method");
  const DeformChoice deform_choice = choose_deform(o);
  const ModelRequest request = o.model_request();
  const Model model = load_model(request);
  const PoseChoice choice = choose_pose(model, o);
  if (choice.bind) throw UsageError(model.name + " has no clips to measure");
  Pose pose;
  evaluate(model, choice, pose);
  // The cylinder's cross-section at its middle joint, z = L / 2.
  const bool cylinder = request.model == "cylinder";
  const std::optional<float> height = cylinder ? std::optional<float>(0.5f * request.cylinder.length) : std::nullopt;
  const DeformationMeasures m =
      measure_deformation(model, pose, deform_choice.method, height, deform_choice.cor.centres());
  const std::string& clip = model.clips[static_cast<std::size_t>(choice.clip)].name;

  if (o.has("--json")) {
    JsonWriter j;
    j.begin_object();
    j.field("model", model.name).field("clip", clip).field("frame", choice.frame);
    j.field("method", skinning_method_name(deform_choice.method));
    j.field("edge_change", m.edge_change);
    j.field("volume_ratio", m.volume_ratio);
    if (m.radius_ratio) {
      j.field("radius_ratio", *m.radius_ratio);
      j.field("section_z", *height).field("section_points", m.section_points);
    }
    j.end_object();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf("model         %s, clip %s, frame %g, method %s\n", model.name.c_str(), clip.c_str(), choice.frame,
              skinning_method_name(deform_choice.method));
  std::printf("edge_change   %.6f   mean |l / l0 - 1| over the mesh's edges\n", m.edge_change);
  std::printf("volume_ratio  %.6f   enclosed volume (open ends capped) over the rest volume\n", m.volume_ratio);
  if (m.radius_ratio)
    std::printf(
        "radius_ratio  %.6f   cross-section z = %g (%zu points): mean distance from its centroid over "
        "the rest value\n",
        *m.radius_ratio, static_cast<double>(*height), m.section_points);
  return 0;
}

}  // namespace

const Command& measure_command() {
  static const Command c = [] {
    Command m{"measure",
              "[MODEL]",
              "what a skinning method costs against the rest pose, in one pose or over a clip: edges, volume, radius",
              with_model_options(option_list(
                  {pose_options({"--frame", "--time"}),
                   {"--clip", "--clip-end", "--cor-sigma", "--json", "--over-clip", "--csv", "--plot", "--quiet",
                    OptionUse("--method")
                        .with_value(skinning_method_names("|") + "[,...]")
                        .with_meaning("the skinning method; with --over-clip, a comma-separated list of them")
                        .with_default("")
                        .as_required()}})),
              1,
              run};
    OptionUse& weights = use_in(m.options, "--weights");
    weights.value = weights_choice_names("|") + "[,...]";
    weights.meaning = weights.row().meaning + "; with --over-clip, a comma-separated list of them";
    return m;
  }();
  return c;
}

}  // namespace skinlab::cli
