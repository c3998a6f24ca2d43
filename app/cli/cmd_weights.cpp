// skinlab-cli weights MODEL [--skeleton FILE] --weights heat|geodesic --out DIR:
// computes MODEL's weights for its mesh and skeleton (core/rig) and writes the model
// in the course's formats (core/io/course_writer.hpp) so every other command reads
// it. MODEL may be an OBJ without sk lines with --skeleton FILE, or any model.
#include <cstdio>
#include <filesystem>

#include "app/cli/command.hpp"
#include "app/common/computed_weights.hpp"
#include "core/error.hpp"
#include "core/io/course_writer.hpp"
#include "core/io/model_loader.hpp"

namespace skinlab::cli {

namespace {

// What each count of the report means for `method`.
struct PathNames {
  const char* direct;
  const char* indirect;
  const char* fallback;
};
PathNames path_names(WeightMethod method) {
  if (method == WeightMethod::heat)
    return {"heated by the nearest bone they see", "see no bone: heated through the surface by their neighbours",
            "fallback: in a piece that sees no bone, heated by the nearest bone unseen"};
  return {"reach a bone through the solid", "reach a bone only across empty space",
          "fallback: reached by no bone, bound to the nearest in a straight line"};
}

// The files' stem: MODEL's name without its folder and extension ("cat", "tp-cat").
std::string stem_of(const std::string& name) {
  std::string stem = std::filesystem::path(name).filename().string();
  if (stem.empty()) stem = std::filesystem::path(name).parent_path().filename().string();
  const std::string no_ext = std::filesystem::path(stem).stem().string();
  return no_ext.empty() ? std::string("model") : no_ext;
}

int run(const Options& o) {
  const std::string out = o.required("--out");
  const WeightsChoice choice = parse_weights_choice(o.required("--weights"));
  if (!choice.computed)
    throw UsageError("weights: --weights " + choice.name + " computes nothing: give " + weight_method_names());
  ModelRequest request = o.model_request();
  std::shared_ptr<const ComputedWeights> computed;
  const WeightMethod method = *choice.computed;
  request.weights = [&](const Model& m) {
    computed = computed_weights(m, method);
    return computed->weights;
  };
  const Model model = load_model(request);
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec))
    throw Error(out + ": --out names a file, not a directory");
  std::filesystem::create_directories(out, ec);
  if (ec) throw Error(out + ": cannot create the directory: " + ec.message());
  const std::vector<std::string> written = write_course_model(out, stem_of(model.name), model);

  const WeightsReport& r = computed->report;
  const PathNames names = path_names(method);
  std::printf("weights %s for %s: %zu vertices (%zu distinct positions), %zu triangles, %d joints, %.3f s\n",
              weight_method_name(method), model.name.c_str(), r.vertices, r.points, r.triangles, model.joint_count(),
              r.seconds);
  std::printf("  %8zu positions %s\n  %8zu positions %s\n  %8zu positions %s\n", r.direct, names.direct, r.indirect,
              names.indirect, r.fallback, names.fallback);
  if (method == WeightMethod::geodesic) std::printf("  grid: %d voxels along the longest side\n", r.grid);
  std::printf("  at most %d influences per vertex\n", r.max_influences);
  for (const std::string& path : written) std::printf("wrote %s\n", path.c_str());
  return 0;
}

}  // namespace

const Command& weights_command() {
  static const Command c = [] {
    Command w{"weights",
              "[MODEL]",
              "automatic weights for MODEL (an OBJ without sk lines with --skeleton FILE), written with it in the "
              "course's formats",
              with_model_options({OptionUse("--out")
                                      .with_value("DIR")
                                      .with_meaning("the directory written: mesh, skeleton, clips and names")
                                      .as_required()}),
              1,
              run};
    OptionUse& weights = use_in(w.options, "--weights");
    weights.value = weight_method_names("|");
    weights.meaning = "the method: bone heat, or geodesic voxel binding (docs/methods.md)";
    weights.default_value = "";  // none: it must be given
    weights.required = true;
    return w;
  }();
  return c;
}

}  // namespace skinlab::cli
