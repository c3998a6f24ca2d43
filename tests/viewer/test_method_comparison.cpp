// The viewer's comparison of the methods (method_comparison.hpp): the split
// view's pairs, the methods on screen, the clip's curves computed once per model
// and clip and equal to core's compare_over_clip, and the current pose's
// measures equal to measure_deformation, recomputed only when the pose moves on.
#include <catch2/catch.hpp>

#include "app/common/usage_error.hpp"
#include "app/viewer/method_comparison.hpp"
#include "app/viewer/viewer_args.hpp"
#include "core/model/cylinder.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("the split view takes any two methods", "[method_comparison]") {
  const MethodPair p = parse_split_methods("dqs,cor");
  CHECK(p.left == SkinningMethod::dual_quaternion);
  CHECK(p.right == SkinningMethod::centres_of_rotation);
  CHECK_THROWS_AS(parse_split_methods("cor,cor"), UsageError);
  CHECK_THROWS_AS(parse_split_methods("lbs"), UsageError);
  CHECK_THROWS_AS(parse_split_methods("lbs,dqs,cor"), UsageError);
  CHECK_THROWS_AS(parse_split_methods("lbs,xyz"), UsageError);
  ViewSettings s;
  s.display.method = SkinningMethod::centres_of_rotation;
  const auto list = [](const ScreenMethods& m) { return std::vector<SkinningMethod>(m.begin(), m.end()); };
  CHECK(list(methods_on_screen(s)) == std::vector<SkinningMethod>{SkinningMethod::centres_of_rotation});
  s.split = true;
  s.split_left = SkinningMethod::linear_blend;
  s.split_right = SkinningMethod::centres_of_rotation;
  CHECK(list(methods_on_screen(s)) ==
        std::vector<SkinningMethod>{SkinningMethod::linear_blend, SkinningMethod::centres_of_rotation});
  const ViewerArgs a = parse_viewer_args({"cylinder", "--split-methods", "lbs,cor"});
  CHECK(a.view.split);
  CHECK(a.view.split_left == SkinningMethod::linear_blend);
  CHECK(a.view.split_right == SkinningMethod::centres_of_rotation);
}

TEST_CASE("the clip's curves are computed once per model and clip, as core computes them", "[method_comparison]") {
  CylinderParams params;
  Model model = make_cylinder(params);
  const int twist = model.find_clip("twist");
  const CentresCache cache;
  const CentresSource centres{&cache, kDefaultCorSigma};
  MethodComparison c;
  const ClipComparison& got = c.over_clip(model, twist, 25.0f, centres);
  const ClipComparison want = compare_over_clip(model, twist, kSkinningMethods, 25.0f, centres);
  REQUIRE(got.frame_count == 4);
  for (std::size_t m = 0; m < std::size(kSkinningMethods); ++m)
    for (const Measure measure : kMeasures) {
      const std::vector<float>& curve = c.curve(kSkinningMethods[m], measure);
      REQUIRE(curve.size() == 4);
      for (std::size_t f = 0; f < 4; ++f)
        CHECK(curve[f] == static_cast<float>(*measure_value(want.methods[m].frames[f], measure)));
      CHECK(c.range(measure)[0] <= *std::min_element(curve.begin(), curve.end()));
      CHECK(c.range(measure)[1] >= *std::max_element(curve.begin(), curve.end()));
      // The label's numbers: the data's own least and greatest, core's frames' values.
      double lo = 1e300, hi = -1e300;
      for (const DeformationMeasures& d : want.methods[m].frames) {
        lo = std::min(lo, *measure_value(d, measure));
        hi = std::max(hi, *measure_value(d, measure));
      }
      CHECK(c.extent(kSkinningMethods[m], measure)[0] == static_cast<float>(lo));
      CHECK(c.extent(kSkinningMethods[m], measure)[1] == static_cast<float>(hi));
      CHECK(c.range(measure)[0] < c.extent(kSkinningMethods[m], measure)[0]);  // the plot's scale is padded
    }
  // LBS at 180 degrees: the joint's ring on its axis (radius ratio 0).
  CHECK(c.curve(SkinningMethod::linear_blend, Measure::radius_ratio)[3] == Approx(0.0).margin(1e-5));
  c.over_clip(model, twist, 25.0f, centres);
  CHECK(c.computations() == 1);
  c.over_clip(model, model.find_clip("bend"), 25.0f, centres);
  CHECK(c.computations() == 2);
  // New weights (the panel's rigid | linear | smooth): computed anew.
  model.weights = cylinder_weights(model.mesh, CylinderWeights::smooth, params.length, params.band);
  c.over_clip(model, model.find_clip("bend"), 25.0f, centres);
  CHECK(c.computations() == 3);
  // Another sigma: other centres, computed anew.
  c.over_clip(model, model.find_clip("bend"), 25.0f, {&cache, 0.3f});
  CHECK(c.computations() == 4);
  c.over_clip(model, model.find_clip("bend"), 25.0f, {&cache, 0.3f});
  CHECK(c.computations() == 4);
}

TEST_CASE("the current pose's measures follow the pose, a few times a second at most", "[method_comparison]") {
  const Model model = make_cylinder(CylinderParams{});
  const int bend = model.find_clip("bend");
  const CentresCache cache;
  const CentresSource centres{&cache, kDefaultCorSigma};
  MethodComparison c;
  Pose pose;
  evaluate_pose(model, bend, 3.0, ClipEnd::clamp, pose);
  const SkinningMethod cor = SkinningMethod::centres_of_rotation;
  const DeformationMeasures want = measure_deformation(model, pose, cor, 25.0f, centres);
  const DeformationMeasures& got = c.current(model, pose, cor, bend, 3.0, 25.0f, centres, 10.0);
  CHECK(got.edge_change == want.edge_change);
  CHECK(got.volume_ratio == want.volume_ratio);
  CHECK(got.radius_ratio == want.radius_ratio);
  // The pose moves on 0.1 s later: kept; 0.3 s later: recomputed.
  evaluate_pose(model, bend, 1.0, ClipEnd::clamp, pose);
  CHECK(c.current(model, pose, cor, bend, 1.0, 25.0f, centres, 10.1).edge_change == want.edge_change);
  const DeformationMeasures at_one = measure_deformation(model, pose, cor, 25.0f, centres);
  CHECK(c.current(model, pose, cor, bend, 1.0, 25.0f, centres, 10.3).edge_change == at_one.edge_change);
}
