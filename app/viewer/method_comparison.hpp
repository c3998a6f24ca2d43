#pragma once
// The viewer's comparison of the skinning methods (the panel's "methods
// compared" section, method_comparison_panel.cpp): the three measures of the
// current pose for the method(s) on screen, and each measure over the whole clip
// for every method (core's compare_over_clip), computed once per model, weight
// set and clip and kept. Window-free: the tests drive it on an OSMesa context.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/split_view.hpp"
#include "app/viewer/view_settings.hpp"
#include "core/analysis/clip_comparison.hpp"
#include "core/anim/pose.hpp"
#include "core/model/model.hpp"

namespace skinlab::viewer {

// The methods the views show, each once (view_halves): a split view's two when its
// halves differ in method, else display.method. A value, not a vector: the panel
// asks every frame and allocates nothing.
struct ScreenMethods {
  std::array<SkinningMethod, 2> methods{};
  std::size_t count = 0;
  const SkinningMethod* begin() const { return methods.data(); }
  const SkinningMethod* end() const { return methods.data() + count; }
  std::size_t size() const { return count; }
};
ScreenMethods methods_on_screen(const ViewSettings& settings);

class MethodComparison {
 public:
  // Every method over every frame of `clip` of `model`, with the cross-section
  // at `section_height` (the cylinder's joint) when given, cor about centres from
  // `centres`: computed on the first call for this model content, clip and sigma,
  // then kept. Throws Error as compare_over_clip does.
  const ClipComparison& over_clip(const Model& model, int clip, std::optional<float> section_height,
                                  const CentresSource& centres);
  // The curve of `measure` for `method` out of the last over_clip, as floats (ImGui's
  // PlotLines), with the plots' shared scale: the range of that measure over all
  // methods, padded by 8 % (at least 1e-4) so no curve runs along the frame's edge;
  // empty when not taken.
  const std::vector<float>& curve(SkinningMethod method, Measure measure) const;
  std::array<float, 2> range(Measure measure) const;
  // The smallest and largest value of that curve, unpadded (the plot's label); 0, 0
  // for an empty one.
  std::array<float, 2> extent(SkinningMethod method, Measure measure) const;

  // The measures of `pose` (at `frame` of `clip`) by `method`: recomputed when the
  // pose moved on and at least `min_interval` seconds of `now` passed since the
  // last computation, so a playing clip costs a few computations a second; none
  // allocates once the model's first has (DeformationMeter).
  const DeformationMeasures& current(const Model& model, const Pose& pose, SkinningMethod method, int clip,
                                     double frame, std::optional<float> section_height, const CentresSource& centres,
                                     double now, double min_interval = 0.25);
  // How many times over_clip computed (for the tests: once per model and clip).
  int computations() const { return computations_; }

 private:
  struct Key {
    const Model* model = nullptr;
    std::size_t vertices = 0;
    double weight_checksum = 0.0;
    int clip = -1;
    float sigma = 0.0f;
    bool operator==(const Key&) const = default;
  };
  struct Current {
    Key key;
    double frame = -1.0, computed_at = -1e300;
    DeformationMeasures measures;
  };
  static Key key_of(const Model& model, int clip, float sigma);
  Key key_;
  ClipComparison comparison_;
  std::vector<std::vector<float>> curves_;  // [method index * 3 + measure]
  std::array<std::array<float, 2>, 3> ranges_{};
  std::array<Current, std::size(kSkinningMethods)> current_;
  DeformationMeter meter_;  // for current(): no allocation per computation
  Key meter_key_;
  std::optional<float> meter_height_;
  int computations_ = 0;
};

}  // namespace skinlab::viewer
