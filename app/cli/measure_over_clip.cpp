#include "app/cli/measure_over_clip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/deform.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/pose_options.hpp"
#include "app/common/computed_weights.hpp"
#include "app/common/usage_error.hpp"
#include "core/analysis/clip_comparison.hpp"
#include "core/error.hpp"
#include "core/io/font_file.hpp"
#include "core/io/image_file.hpp"
#include "core/io/model_loader.hpp"
#include "gpu/line_plot.hpp"

namespace skinlab::cli {

namespace {

// --method lbs,dqs,cor: each once, in the order given.
std::vector<SkinningMethod> parse_methods(const std::string& text) {
  std::vector<SkinningMethod> methods;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const SkinningMethod m = parse_method(text.substr(start, comma - start));
    for (const SkinningMethod seen : methods)
      if (seen == m) throw UsageError("--method names " + std::string(skinning_method_name(m)) + " twice");
    methods.push_back(m);
    start = comma + 1;
  }
  return methods;
}

std::vector<Measure> taken_measures(const ClipComparison& c) {
  std::vector<Measure> taken;
  for (const Measure m : kMeasures)
    if (summarize(c.methods.front(), m)) taken.push_back(m);
  return taken;
}

void print_summary(const Model& model, const ClipComparison& c) {
  std::printf("model %s, clip %s: %d frames at %g fps (one loop), every frame by each method\n\n", model.name.c_str(),
              c.clip.c_str(), c.frame_count, static_cast<double>(c.fps));
  std::size_t width = 6;
  for (const MethodOverClip& m : c.methods) width = std::max(width, m.label.size());
  const int w = static_cast<int>(width);
  std::printf("%-*s %-14s %12s %8s %12s\n", w, "method", "measure", "worst", "(frame)", "mean");
  for (const MethodOverClip& m : c.methods)
    for (const Measure measure : taken_measures(c)) {
      const MeasureSummary s = *summarize(m, measure);
      std::printf("%-*s %-14s %12.6f %8d %12.6f\n", w, m.label.c_str(), measure_name(measure), s.worst, s.worst_frame,
                  s.mean);
    }
  std::printf("\nworst: the value farthest from the rest pose's (edge_change 0, the ratios 1)\n");
}

void write_csv(const std::string& path, const ClipComparison& c) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write the CSV file");
  const std::vector<Measure> measures = taken_measures(c);
  out << "frame";
  for (const MethodOverClip& m : c.methods)
    for (const Measure measure : measures) out << ',' << m.label << '_' << measure_name(measure);
  out << '\n';
  char cell[32];
  for (int f = 0; f < c.frame_count; ++f) {
    out << f;
    for (const MethodOverClip& m : c.methods)
      for (const Measure measure : measures) {
        std::snprintf(cell, sizeof cell, ",%.9g", *measure_value(m.frames[static_cast<std::size_t>(f)], measure));
        out << cell;
      }
    out << '\n';
  }
  if (!out) throw Error(path + ": writing the CSV file failed");
}

void write_plot(const std::string& path, const Model& model, const ClipComparison& c,
                const gpu::GlyphRasterizer& font) {
  gpu::LinePlot plot;
  plot.title = model.name + ", clip " + c.clip;
  plot.x_label = "time, s";
  for (int f = 0; f < c.frame_count; ++f) plot.x.push_back(f / static_cast<double>(c.fps));
  for (const Measure measure : taken_measures(c)) {
    gpu::PlotPanel panel{measure_axis_label(measure), {}};
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      const MethodOverClip& m = c.methods[i];
      // The method's colour; a later weight set's row by the same method a darker shade of it.
      const auto earlier = std::count_if(c.methods.begin(), c.methods.begin() + static_cast<std::ptrdiff_t>(i),
                                         [&](const MethodOverClip& e) { return e.method == m.method; });
      const glm::vec3 colour = skinning_method_info(m.method).colour * std::pow(0.6f, static_cast<float>(earlier));
      gpu::PlotCurve curve{m.label, colour, {}};
      for (const DeformationMeasures& d : m.frames) curve.y.push_back(*measure_value(d, measure));
      panel.curves.push_back(std::move(curve));
    }
    plot.panels.push_back(std::move(panel));
  }
  Image image;
  const int height = 120 + 220 * static_cast<int>(plot.panels.size());
  gpu::render_line_plot(plot, {900, height}, font, image);
  write_png(path, image);
}

}  // namespace

int measure_over_clip(const Options& o) {
  if (o.has("--frame") || o.has("--time"))
    throw UsageError("--over-clip measures every frame: give --clip, not --frame or --time");
  if (o.has("--csv")) check_output_name(o, "--csv", o.get("--csv"), {".csv"}, "table");
  if (o.has("--plot")) check_output_name(o, "--plot", o.get("--plot"), {".png"}, "plot");
  // The plot's font before any work, so that a missing one fails with nothing written.
  std::optional<gpu::GlyphRasterizer> font;
  if (o.has("--plot")) font.emplace(read_font_file(), font_file_path());
  const std::vector<SkinningMethod> methods = parse_methods(o.required("--method"));
  // --weights own,heat,...: each weight set by every method, rows "heat/dqs" when there are several sets.
  const std::vector<WeightsChoice> weights = parse_weights_list(o.get("--weights", "own"));
  const CorChoice cor = choose_cor(o);
  Options without_weights = o;
  without_weights.values.erase("--weights");
  const ModelRequest base = without_weights.model_request();
  // The cylinder's cross-section at its middle joint, z = L / 2.
  const std::optional<float> height =
      base.model == "cylinder" ? std::optional<float>(0.5f * base.cylinder.length) : std::nullopt;
  ClipComparison c;
  std::optional<Model> first;
  for (const WeightsChoice& w : weights) {
    ModelRequest request = base;
    apply_weights_choice(request, w);
    Model model = load_model(request);
    const PoseChoice choice = choose_pose(model, o);
    if (choice.bind || choice.clip < 0) throw UsageError(model.name + " has no clips to measure");
    ClipComparison one = compare_over_clip(model, choice.clip, methods, height, cor.centres());
    if (weights.size() > 1)
      for (MethodOverClip& m : one.methods) m.label = w.name + "/" + m.label;
    if (!first) {
      c = std::move(one);
      first = std::move(model);
    } else {
      c.methods.insert(c.methods.end(), std::make_move_iterator(one.methods.begin()),
                       std::make_move_iterator(one.methods.end()));
    }
  }
  const Model& model = *first;
  print_summary(model, c);
  if (o.has("--csv")) write_csv(o.get("--csv"), c);
  if (o.has("--plot")) write_plot(o.get("--plot"), model, c, *font);
  for (const char* written : {"--csv", "--plot"})
    if (o.has(written)) report_written(o, o.get(written));
  return 0;
}

}  // namespace skinlab::cli
