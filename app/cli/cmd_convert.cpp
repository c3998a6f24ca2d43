// skinlab-cli convert: the model as glTF 2.0 (core/io/gltf_writer.hpp), for Blender, three.js or any glTF player.
#include <algorithm>

#include "app/cli/command.hpp"
#include "app/cli/output_file.hpp"
#include "core/io/gltf_writer.hpp"
#include "core/io/model_loader.hpp"

namespace skinlab::cli {

namespace {

int run(const Options& o) {
  const std::string out = o.required("--out");
  check_output_name(o, "--out", out, {".glb", ".gltf"}, "glTF file");
  const Model model = load_model(o.model_request());
  std::vector<int> clips;
  const auto named = o.repeated.find("--clip");
  if (named != o.repeated.end()) {
    for (const std::string& name : named->second) {
      const int c = model.find_clip(name);
      if (c < 0) {
        std::string names;
        for (const Clip& clip : model.clips) names += (names.empty() ? "" : ", ") + clip.name;
        throw UsageError("--clip: " + model.name + " has no clip '" + name + "' (it has " +
                         (names.empty() ? std::string("none") : names) + ")");
      }
      if (std::find(clips.begin(), clips.end(), c) == clips.end()) clips.push_back(c);
    }
  }
  write_gltf(out, model, clips);
  report_written(o, out);
  return 0;
}

}  // namespace

const Command& convert_command() {
  static const Command c{
      "convert",
      "[MODEL]",
      "the model as glTF 2.0 (docs/formats.md), for Blender, three.js or any glTF player",
      with_model_options({OptionUse("--clip...").with_meaning("a clip written, by name (default: every clip)"),
                          "--quiet",
                          OptionUse("--out")
                              .with_value("FILE.glb|FILE.gltf")
                              .with_meaning("the glTF file written: binary (.glb) or text (.gltf)")
                              .as_required()}),
      1,
      run};
  return c;
}

}  // namespace skinlab::cli
