#include "app/viewer/method_comparison.hpp"

#include <algorithm>

namespace skinlab::viewer {

ScreenMethods methods_on_screen(const ViewSettings& settings) {
  const ViewHalves v = view_halves(settings);
  ScreenMethods shown{{v.halves[0].method, v.halves[0].method}, 1};
  if (v.count == 2 && v.halves[1].method != v.halves[0].method) shown = {{v.halves[0].method, v.halves[1].method}, 2};
  return shown;
}

MethodComparison::Key MethodComparison::key_of(const Model& model, int clip, float sigma) {
  // The weights' content (the cylinder's change with its panel), not only their address.
  double checksum = 0.0;
  for (std::size_t i = 0; i < model.weights.weights.size(); ++i)
    checksum += static_cast<double>(model.weights.weights[i]) * static_cast<double>(i % 97 + 1) +
                static_cast<double>(model.weights.joints[i]);
  return {&model, model.mesh.vertex_count(), checksum, clip, sigma};
}

const ClipComparison& MethodComparison::over_clip(const Model& model, int clip, std::optional<float> section_height,
                                                  const CentresSource& centres) {
  const Key key = key_of(model, clip, centres.sigma);
  if (key == key_ && computations_ > 0) return comparison_;
  comparison_ = compare_over_clip(model, clip, kSkinningMethods, section_height, centres);
  key_ = key;
  ++computations_;
  curves_.assign(std::size(kSkinningMethods) * std::size(kMeasures), {});
  for (const Measure measure : kMeasures) {
    auto& r = ranges_[static_cast<std::size_t>(measure)];
    r = {1e30f, -1e30f};
    for (const MethodOverClip& m : comparison_.methods) {
      std::vector<float>& c = curves_[static_cast<std::size_t>(m.method) * 3 + static_cast<std::size_t>(measure)];
      for (const DeformationMeasures& d : m.frames)
        if (const auto v = measure_value(d, measure)) c.push_back(static_cast<float>(*v));
      for (const float v : c) r = {std::min(r[0], v), std::max(r[1], v)};
    }
    if (r[0] > r[1]) r = {0.0f, 1.0f};
    const float pad = std::max(1e-4f, 0.08f * (r[1] - r[0]));
    r = {r[0] - pad, r[1] + pad};
  }
  return comparison_;
}

const std::vector<float>& MethodComparison::curve(SkinningMethod method, Measure measure) const {
  static const std::vector<float> none;
  const std::size_t i = static_cast<std::size_t>(method) * 3 + static_cast<std::size_t>(measure);
  return i < curves_.size() ? curves_[i] : none;
}

std::array<float, 2> MethodComparison::range(Measure measure) const {
  return ranges_[static_cast<std::size_t>(measure)];
}

std::array<float, 2> MethodComparison::extent(SkinningMethod method, Measure measure) const {
  const std::vector<float>& c = curve(method, measure);
  if (c.empty()) return {0.0f, 0.0f};
  const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
  return {*lo, *hi};
}

const DeformationMeasures& MethodComparison::current(const Model& model, const Pose& pose, SkinningMethod method,
                                                     int clip, double frame, std::optional<float> section_height,
                                                     const CentresSource& centres, double now, double min_interval) {
  Current& c = current_[static_cast<std::size_t>(method)];
  const Key key = key_of(model, clip, centres.sigma);
  const bool moved = !(key == c.key) || frame != c.frame;
  if (moved && (now - c.computed_at >= min_interval || !(key == c.key))) {
    // Prepared once per model and section (allocates), then measured without allocating.
    if (!(meter_key_ == key) || meter_height_ != section_height) {
      meter_.prepare(model, section_height);
      meter_key_ = key;
      meter_height_ = section_height;
    }
    c.measures = meter_.measure(model, pose, method, centres);
    c.key = key;
    c.frame = frame;
    c.computed_at = now;
  }
  return c.measures;
}

}  // namespace skinlab::viewer
