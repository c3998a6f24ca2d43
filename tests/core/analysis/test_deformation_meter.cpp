// The deformation measures prepared once per model (DeformationMeter, what the
// viewer's panel measures with during playback): the same numbers as
// measure_deformation and as the measures' own functions, by every method, on the
// open cylinder (two boundary loops, capped) and the closed cat; and no heap
// allocation per pose once prepared.
#include <catch2/catch.hpp>

#include "core/analysis/deformation_measures.hpp"
#include "core/anim/pose.hpp"
#include "core/model/cylinder.hpp"
#include "core/io/model_loader.hpp"
#include "core/skin/skin.hpp"
#include "tests/alloc/counting_new.hpp"

using namespace skinlab;

namespace {

Model smooth_cylinder() {
  CylinderParams p;
  p.weights = CylinderWeights::smooth;
  return make_cylinder(p);
}

Model own_cat() {
  ModelRequest r;
  r.model = "cat";
  return load_model(r);
}

}  // namespace

TEST_CASE("the prepared meter gives measure_deformation's numbers, bit for bit", "[measures][own_cat]") {
  const Model cylinder = smooth_cylinder(), cat = own_cat();
  const CentresCache cache;
  const CentresSource centres{&cache, kDefaultCorSigma};
  for (const Model* model : {&cylinder, &cat}) {
    const std::optional<float> height =
        model == &cylinder ? std::optional<float>(0.5f * 50.0f) : std::nullopt;  // the cylinder's joint
    DeformationMeter meter;
    meter.prepare(*model, height);
    for (const double frame : {0.0, 1.5, 3.0}) {
      Pose pose;
      evaluate_pose(*model, 0, frame, ClipEnd::clamp, pose);
      for (const SkinningMethod method : kSkinningMethods) {
        INFO(model->name << " frame " << frame << " " << skinning_method_name(method));
        const DeformationMeasures want = measure_deformation(*model, pose, method, height, centres);
        const DeformationMeasures got = meter.measure(*model, pose, method, centres);
        CHECK(got.edge_change == want.edge_change);
        CHECK(got.volume_ratio == want.volume_ratio);
        CHECK(got.radius_ratio == want.radius_ratio);
        CHECK(got.section_points == want.section_points);
        // And against the measures' functions themselves on the skinned mesh.
        std::vector<glm::vec3> p, n;
        skin(*model, pose, method, p, n, nullptr, skinning_centres(centres, *model, pose, method).get());
        CHECK(got.edge_change == mean_relative_edge_change(model->mesh, p));
        CHECK(got.volume_ratio ==
              enclosed_volume(model->mesh, p) / enclosed_volume(model->mesh, model->mesh.positions));
      }
    }
  }
}

TEST_CASE("the prepared meter allocates nothing per pose", "[measures][alloc]") {
  const Model model = smooth_cylinder();
  const CentresCache cache;
  const CentresSource centres{&cache, kDefaultCorSigma};
  DeformationMeter meter;
  meter.prepare(model, 25.0f);
  Pose pose;
  evaluate_pose(model, 0, 1.0, ClipEnd::clamp, pose);
  for (const SkinningMethod method : kSkinningMethods)
    meter.measure(model, pose, method, centres);  // sizes; cor's centres computed and kept
  double sum = 0.0;
  const long allocations = alloc_test::allocations_during([&] {
    for (int i = 0; i < 20; ++i) {
      evaluate_pose(model, 0, 0.15 * i, ClipEnd::clamp, pose);
      for (const SkinningMethod method : kSkinningMethods)
        sum += meter.measure(model, pose, method, centres).edge_change;
    }
  });
  CHECK(allocations == 0);
  CHECK(sum > 0.0);  // the poses bent it
}
