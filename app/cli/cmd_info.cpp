// skinlab-cli info: what a model holds.
#include <cstdio>

#include "app/cli/command.hpp"
#include "app/cli/json_writer.hpp"
#include "core/io/model_loader.hpp"

namespace skinlab::cli {

namespace {

struct WeightStats {
  int max_influences = 0;
  double mean_influences = 0.0;
};

WeightStats weight_stats(const SkinWeights& w) {
  WeightStats s;
  s.max_influences = max_influences(w);
  std::size_t total = 0;
  for (const float x : w.weights) total += x > 0.0f;
  s.mean_influences = w.vertex_count() ? static_cast<double>(total) / static_cast<double>(w.vertex_count()) : 0.0;
  return s;
}

// info --json: the model's counts, skeleton, clips, weights and meshes as one object.
void print_json(const Model& model, const WeightStats& ws) {
  const Clip* clip = model.clips.empty() ? nullptr : &model.clips[0];
  JsonWriter j;
  j.begin_object();
  j.field("model", model.name);
  j.field("vertices", model.mesh.vertex_count());
  j.field("triangles", model.mesh.triangle_count());
  j.field("joints", model.joint_count());
  j.key("joint_names").begin_array();
  for (const std::string& n : model.skeleton.names) j.value(n);
  j.end_array();
  j.key("parents").begin_array();
  for (const int p : model.skeleton.parents) j.value(p);
  j.end_array();
  j.field("frames", clip ? clip->key_count() : 0);
  j.field("fps", clip ? clip->fps : 0.0f);
  j.field("duration", clip ? clip->duration() : 0.0f);
  j.key("clips").begin_array();
  for (const Clip& c : model.clips) {
    j.begin_object().field("name", c.name).field("frames", c.key_count()).field("fps", c.fps);
    j.field("duration", c.duration()).end_object();
  }
  j.end_array();
  j.field("max_influences", ws.max_influences);
  j.field("mean_influences", ws.mean_influences);
  j.field("weight_sum_min", model.loaded_weight_sum_min);
  j.field("weight_sum_max", model.loaded_weight_sum_max);
  j.field("texture", model.texture_path);
  j.key("meshes").begin_array();
  for (const Submesh& m : model.submeshes) {
    j.begin_object().field("name", m.name).field("vertices", static_cast<std::size_t>(m.vertex_count));
    j.field("triangles", static_cast<std::size_t>(m.index_count / 3)).field("texture", m.texture_path);
    j.field("embedded_texture",
            m.embedded_texture >= 0 ? model.embedded_textures[static_cast<std::size_t>(m.embedded_texture)].name : "");
    j.key("base_color").begin_array();
    for (int c = 0; c < 4; ++c) j.value(m.base_color[c]);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("warnings").begin_array();
  for (const std::string& w : model.import_warnings) j.value(w);
  j.end_array();
  j.end_object();
  std::printf("%s\n", j.str().c_str());
}

// info: the same as text, a line a fact.
void print_text(const Model& model, const WeightStats& ws) {
  std::printf("model      %s\n", model.name.c_str());
  std::printf("vertices   %zu\n", model.mesh.vertex_count());
  std::printf("triangles  %zu\n", model.mesh.triangle_count());
  std::printf("joints     %d\n", model.joint_count());
  for (int j = 0; j < model.joint_count(); ++j)
    std::printf("  %3d  %-24s parent %d\n", j, model.skeleton.names[static_cast<std::size_t>(j)].c_str(),
                model.skeleton.parents[static_cast<std::size_t>(j)]);
  std::printf("clips      %zu\n", model.clips.size());
  for (const Clip& c : model.clips)
    std::printf("  %-12s %d keys at %g fps (%.3f s)\n", c.name.c_str(), c.key_count(), c.fps, c.duration());
  std::printf("weights    at most %d influences per vertex, %.2f on average; sums as loaded %.5f to %.5f\n",
              ws.max_influences, ws.mean_influences, model.loaded_weight_sum_min, model.loaded_weight_sum_max);
  if (!model.texture_path.empty()) std::printf("texture    %s\n", model.texture_path.c_str());
  for (const Submesh& m : model.submeshes) {
    std::printf("mesh       %-24s %u vertices, %u triangles, colour (%.3g, %.3g, %.3g)%s%s", m.name.c_str(),
                m.vertex_count, m.index_count / 3, m.base_color.r, m.base_color.g, m.base_color.b,
                m.texture_path.empty() ? "" : ", texture ", m.texture_path.c_str());
    if (m.embedded_texture >= 0) {
      const EmbeddedTexture& e = model.embedded_textures[static_cast<std::size_t>(m.embedded_texture)];
      if (e.width > 0) std::printf(", embedded texture %s (%d x %d texels)", e.name.c_str(), e.width, e.height);
      else std::printf(", embedded texture %s (%zu bytes)", e.name.c_str(), e.data.size());
    }
    std::printf("\n");
  }
  for (const std::string& w : model.import_warnings) std::printf("warning    %s\n", w.c_str());
}

int run(const Options& o) {
  const Model model = load_model(o.model_request());
  const WeightStats ws = weight_stats(model.weights);
  if (o.has("--json")) print_json(model, ws);
  else print_text(model, ws);
  return 0;
}

}  // namespace

const Command& info_command() {
  static const Command c{"info",
                         "[MODEL]",
                         "what a model holds: counts, joints and parents, clips, weights, materials, import warnings",
                         with_model_options({"--json"}),
                         1,
                         run};
  return c;
}

}  // namespace skinlab::cli
