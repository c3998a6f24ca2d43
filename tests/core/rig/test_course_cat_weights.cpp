// The automatic weights on the course's cat, where Blender's bone heat leaves 1,237
// vertices unweighted, fails at x 0.01 and opens the seams: every vertex weighted,
// seams closed, the same weights at x 0.01, a sphere inside the head and the welded
// cat weighted too; and over the clip they deform the cat about as well as the
// painted weights (issue 30's targets).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "core/analysis/clip_comparison.hpp"
#include "core/anim/pose.hpp"
#include "core/analysis/deformation_measures.hpp"
#include "core/skin/skin.hpp"
#include "tests/core/rig/rig_cases.hpp"
#include "tests/core/test_course_data.hpp"

using namespace skinlab;
using namespace rig_test;

namespace {

const Model& cat_with(WeightMethod m) {
  static std::map<WeightMethod, Model> models;
  auto it = models.find(m);
  if (it == models.end()) {
    Model model = course_test::cat();
    model.weights = compute_weights(model.mesh, model.skeleton.parents, model.bind_global, m, 2).weights;
    it = models.emplace(m, std::move(model)).first;
  }
  return it->second;
}

// The largest distance each vertex moves from rest over the clip (linear blend skinning).
std::vector<double> largest_motion(const Model& model) {
  std::vector<double> out(model.mesh.vertex_count(), 0.0);
  Pose pose;
  std::vector<glm::vec3> positions;
  for (int f = 0; f < model.clips[0].key_count(); ++f) {
    evaluate_pose(model, 0, static_cast<double>(f), ClipEnd::clamp, pose);
    skin_points(model, pose, SkinningMethod::linear_blend, model.mesh.positions, model.weights, positions);
    for (std::size_t v = 0; v < out.size(); ++v)
      out[v] = std::max(out[v], static_cast<double>(glm::length(positions[v] - model.mesh.positions[v])));
  }
  return out;
}

}  // namespace

TEST_CASE("the course's cat: every vertex weighted, seams closed, the same at x 0.01", "[rig][weights][course_cat]") {
  const Model& cat = course_test::cat();
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const Model& weighted = cat_with(m);
    require_every_vertex_weighted(cat.mesh, weighted.weights, cat.joint_count());
    const auto scaled = [&](float k) {
      Model s = cat;
      for (glm::vec3& p : s.mesh.positions) p *= k;
      for (RigidFrame& f : s.bind_global) f.translation *= k;
      return compute_weights(s.mesh, s.skeleton.parents, s.bind_global, m, 2).weights;
    };
    // x 2^-7 scales every float exactly: the same weights bit for bit.
    const SkinWeights exact = scaled(1.0f / 128.0f);
    CHECK(exact.joints == weighted.weights.joints);
    CHECK(exact.weights == weighted.weights.weights);
    // x 0.01 rounds each coordinate (by up to 3e-8 of the cat's size): the weights move
    // by what that input change moves them, measured 1.7e-6 at most.
    CHECK(largest_difference(weighted.weights, scaled(0.01f), cat.joint_count()) <= 5e-6);
  }
}

TEST_CASE("the course's cat with a sphere inside its head, and welded by position: every vertex weighted",
          "[rig][weights][course_cat]") {
  const Model& cat = course_test::cat();
  const int head = cat.skeleton.find("head");
  REQUIRE(head >= 0);
  Mesh with_sphere = cat.mesh;
  const glm::vec3 centre = cat.bind_global[static_cast<std::size_t>(head)].translation;
  // A small closed box (a coarse sphere) just beside the head joint.
  add_box(with_sphere, centre + glm::vec3(0.5f), centre + glm::vec3(1.5f), 4);
  Mesh welded;
  {
    const std::vector<std::uint32_t> weld = weld_by_position(cat.mesh.positions);
    std::vector<std::uint32_t> index(cat.mesh.vertex_count());
    for (std::size_t v = 0; v < cat.mesh.vertex_count(); ++v)
      index[v] = weld[v] == v ? add_vertex(welded, cat.mesh.positions[v]) : index[weld[v]];
    for (const std::uint32_t i : cat.mesh.indices) welded.indices.push_back(index[i]);
  }
  CHECK(welded.vertex_count() == 4699);  // issue 30's count
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    for (const Mesh* mesh : {&with_sphere, &welded}) {
      const ComputedWeights w = compute_weights(*mesh, cat.skeleton.parents, cat.bind_global, m, 2);
      require_every_vertex_weighted(*mesh, w.weights, cat.joint_count());
    }
  }
}

TEST_CASE(
    "the course's cat over its clip: edge change and volume loss within 20% of the painted weights', "
    "no vertex left at rest that they move",
    "[rig][weights][course_cat]") {
  const Model& own = course_test::cat();
  const SkinningMethod lbs[] = {SkinningMethod::linear_blend};
  const ClipComparison painted = compare_over_clip(own, 0, lbs, std::nullopt);
  const double size = compute_bounds(own.mesh.positions).diagonal();
  const std::vector<double> own_motion = largest_motion(own);
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const ClipComparison computed = compare_over_clip(cat_with(m), 0, lbs, std::nullopt);
    const MeasureSummary e0 = *summarize(painted.methods[0], Measure::edge_change);
    const MeasureSummary e1 = *summarize(computed.methods[0], Measure::edge_change);
    const MeasureSummary v0 = *summarize(painted.methods[0], Measure::volume_ratio);
    const MeasureSummary v1 = *summarize(computed.methods[0], Measure::volume_ratio);
    CHECK(e1.mean <= 1.2 * e0.mean);
    CHECK(std::fabs(1.0 - v1.mean) <= 1.2 * std::fabs(1.0 - v0.mean));
    // A vertex the painted weights move by more than 1% of the size moves with these too
    // (more than 0.1% of it: what a vertex left unweighted, at rest, would not).
    const std::vector<double> motion = largest_motion(cat_with(m));
    std::size_t left = 0;
    for (std::size_t v = 0; v < motion.size(); ++v) left += own_motion[v] > 0.01 * size && motion[v] <= 0.001 * size;
    CHECK(left == 0);
  }
}
