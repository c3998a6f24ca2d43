// The deformation measures (edge change, enclosed volume, cross-section radius)
// on shapes whose values are known by hand, then what linear blend and dual
// quaternion skinning cost on the twisted and the bent cylinder.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/model/cylinder.hpp"
#include "core/analysis/deformation_measures.hpp"
#include "core/anim/pose.hpp"

using namespace skinlab;

namespace {

const double kPi = std::numbers::pi;

DeformationMeasures measure(const Model& model, const char* clip, double frame, SkinningMethod method) {
  Pose pose;
  evaluate_pose(model, model.find_clip(clip), frame, ClipEnd::clamp, pose);
  return measure_deformation(model, pose, method, 25.0f);
}

// A tetrahedron with outward faces; volume 1/6.
Mesh tetrahedron(bool open) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2};
  if (!open) m.indices.insert(m.indices.end(), {1, 2, 3});
  return m;
}

}  // namespace

TEST_CASE("edge change is 0 for a rigid motion and 1 for a doubling", "[measures]") {
  const Model model = make_cylinder(CylinderParams{});
  const std::vector<glm::vec3>& rest = model.mesh.positions;
  REQUIRE(mean_relative_edge_change(model.mesh, rest) == 0.0);
  std::vector<glm::vec3> doubled, moved;
  const RigidFrame f{axis_angle({1, 2, 3}, 50), {7, -3, 2}};
  for (const glm::vec3& p : rest) {
    doubled.push_back(2.0f * p);
    moved.push_back(transform_point(f, p));
  }
  REQUIRE(mean_relative_edge_change(model.mesh, doubled) == Approx(1.0).epsilon(1e-6));
  REQUIRE(mean_relative_edge_change(model.mesh, moved) < 1e-5);
}

TEST_CASE("weld_by_position joins the cylinder's seam copies", "[measures]") {
  const Mesh m = build_cylinder_mesh(4, 50, 40, 40);
  const std::vector<std::uint32_t> weld = weld_by_position(m.positions);
  std::size_t distinct = 0;
  for (std::size_t v = 0; v < weld.size(); ++v) distinct += weld[v] == v;
  REQUIRE(distinct == 40 * 40);
  REQUIRE(weld[40] == 0);  // ring 0's seam copy
  REQUIRE(weld[41 * 7 + 40] == 41 * 7);
}

TEST_CASE("enclosed volume: a tetrahedron, open or closed, and the capped tube", "[measures]") {
  const Mesh closed = tetrahedron(false), open = tetrahedron(true);
  REQUIRE(enclosed_volume(closed, closed.positions) == Approx(1.0 / 6.0));
  // The missing face is closed by a fan to its centroid: the same flat triangle.
  REQUIRE(enclosed_volume(open, open.positions) == Approx(1.0 / 6.0));
  // The tube is a prism on a regular 40-gon of radius 4: L * 40/2 * r^2 sin(2 pi / 40).
  const Model model = make_cylinder(CylinderParams{});
  const double prism = 50.0 * 20.0 * 16.0 * std::sin(2.0 * kPi / 40.0);
  REQUIRE(enclosed_volume(model.mesh, model.mesh.positions) == Approx(prism).epsilon(1e-6));
  std::vector<glm::vec3> doubled;
  for (const glm::vec3& p : model.mesh.positions) doubled.push_back(2.0f * p + glm::vec3(3, 1, -2));
  REQUIRE(enclosed_volume(model.mesh, doubled) == Approx(8.0 * prism).epsilon(1e-6));
}

TEST_CASE("the cross-section at z = L/2 lies where the triangles meet the plane", "[measures][cylinder]") {
  // 40 rings put none at z = 25: it falls midway between rings 19 and 20. The
  // plane cuts the 40 vertical edges on the circle (radius 4) and the 40
  // diagonals at their midpoints (radius 4 cos(pi / 40)), the seam counted once.
  const Model model = make_cylinder(CylinderParams{});
  const SurfaceSection s = section_at_height(model.mesh, model.weights, 25.0f);
  REQUIRE(s.positions.size() == 80);
  int on_circle = 0, on_chord = 0;
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const glm::vec3 p = s.positions[i];
    REQUIRE(p.z == 25.0f);
    const double r = std::hypot(p.x, p.y);
    on_circle += std::fabs(r - 4.0) < 1e-5;
    on_chord += std::fabs(r - 4.0 * std::cos(kPi / 40.0)) < 1e-5;
    // Linear weights w1 = z / L: a half on each joint at the joint.
    REQUIRE(s.weights.weights[i * kMaxInfluences + 0] == Approx(0.5f).epsilon(1e-6));
    REQUIRE(s.weights.weights[i * kMaxInfluences + 1] == Approx(0.5f).epsilon(1e-6));
    REQUIRE(s.weights.joints[i * kMaxInfluences + 1] == 1);
  }
  REQUIRE(on_circle == 40);
  REQUIRE(on_chord == 40);
  REQUIRE(mean_distance_from_centroid(s.positions) == Approx(2.0 * (1.0 + std::cos(kPi / 40.0))).epsilon(1e-6));

  // With 41 rings, ring 20 lies on the plane and is the section, vertex for vertex.
  CylinderParams odd;
  odd.samples_along = 41;
  const Model m41 = make_cylinder(odd);
  const SurfaceSection ring = section_at_height(m41.mesh, m41.weights, 25.0f);
  REQUIRE(ring.positions.size() == 40);
  for (std::size_t k = 0; k < 40; ++k) {
    bool found = false;
    for (const glm::vec3& p : ring.positions) found = found || p == m41.mesh.positions[20 * 41 + k];
    REQUIRE(found);
  }
  REQUIRE(mean_distance_from_centroid(ring.positions) == Approx(4.0).epsilon(1e-6));
  // Outside the tube: no section.
  REQUIRE(section_at_height(model.mesh, model.weights, 60.0f).positions.empty());
}

TEST_CASE("the twisted cylinder: LBS collapses the joint, DQS keeps its radius",
          "[measures][cylinder][dual_quaternion]") {
  const Model model = make_cylinder(CylinderParams{});  // linear weights
  // 90 degrees at frame 1.5, halfway from 60 to 120. At the joint w = 1/2: LBS
  // gives (p + Rz(90) p) / 2, of length |p| cos 45; DQS a rotation by 45.
  const DeformationMeasures lbs90 = measure(model, "twist", 1.5, SkinningMethod::linear_blend);
  const DeformationMeasures dqs90 = measure(model, "twist", 1.5, SkinningMethod::dual_quaternion);
  REQUIRE(lbs90.radius_ratio.value() == Approx(std::cos(kPi / 4.0)).margin(1e-5));
  REQUIRE(dqs90.radius_ratio.value() == Approx(1.0).margin(1e-4));
  // 180 degrees at frame 3: (p + Rz(180) p) / 2 = (0, 0, z), the ring on its axis.
  const DeformationMeasures lbs180 = measure(model, "twist", 3.0, SkinningMethod::linear_blend);
  const DeformationMeasures dqs180 = measure(model, "twist", 3.0, SkinningMethod::dual_quaternion);
  REQUIRE(lbs180.radius_ratio.value() == Approx(0.0).margin(1e-5));
  REQUIRE(dqs180.radius_ratio.value() == Approx(1.0).margin(1e-4));
  REQUIRE(lbs180.section_points == 80);
  // Volume. LBS at 180 degrees scales each cross-section by 1 - 2w (through the
  // axis), w = z / L varying linearly, so the area goes as (1 - 2w)^2 and the
  // volume ratio is the integral of (1 - 2w)^2 over [0, 1] = 1/3, exactly so for
  // the piecewise-linear tube too (the scale is linear along each side). At 90
  // degrees the area factor is |(1 - w) + w i|^2 = (1 - w)^2 + w^2, integral 2/3
  // (the mesh's twisted quads only approximate it). DQS keeps it, up to the
  // twisted quads' non-planarity: their diagonals lean with a turn one way and
  // against it the other, and at 180 degrees the turn is the way the clip comes
  // from (w = 0 exactly at the key, no hemisphere flip), 3.2e-3 off.
  REQUIRE(lbs180.volume_ratio == Approx(1.0 / 3.0).margin(1e-5));
  REQUIRE(lbs90.volume_ratio == Approx(2.0 / 3.0).margin(2e-3));
  REQUIRE(std::fabs(dqs180.volume_ratio - 1.0) < 4e-3);
  REQUIRE(std::fabs(dqs90.volume_ratio - 1.0) < 2e-3);
  REQUIRE(lbs180.edge_change > dqs180.edge_change);
  REQUIRE(lbs90.volume_ratio < dqs90.volume_ratio);
}

TEST_CASE("the bent cylinder: DQS keeps more volume and thickness than LBS", "[measures][cylinder][dual_quaternion]") {
  const Model model = make_cylinder(CylinderParams{});
  for (const double frame : {1.0, 2.0, 3.0}) {
    const double theta = glm::radians(30.0 * frame);
    INFO("bend " << 30.0 * frame << " degrees");
    const DeformationMeasures lbs = measure(model, "bend", frame, SkinningMethod::linear_blend);
    const DeformationMeasures dqs = measure(model, "bend", frame, SkinningMethod::dual_quaternion);
    REQUIRE(std::fabs(dqs.volume_ratio - 1.0) < std::fabs(lbs.volume_ratio - 1.0));
    REQUIRE(lbs.volume_ratio < 1.0);
    // At the joint LBS maps (x, y, 0) to (x, y (1 + cos t) / 2, y sin t / 2): an
    // ellipse of half-axes r and r cos(t / 2) about the joint. The section's points:
    // 40 of radius 4 at 9k degrees, 40 of radius 4 cos 4.5 at 9k + 4.5 degrees.
    double sum = 0.0, rest = 0.0;
    for (int k = 0; k < 80; ++k) {
      const double a = glm::radians(4.5 * k), r = k % 2 ? 4.0 * std::cos(kPi / 40.0) : 4.0;
      const double c = std::cos(theta / 2.0);
      sum += r * std::sqrt(std::cos(a) * std::cos(a) + c * c * std::sin(a) * std::sin(a));
      rest += r;
    }
    REQUIRE(lbs.radius_ratio.value() == Approx(sum / rest).margin(1e-5));
    REQUIRE(dqs.radius_ratio.value() == Approx(1.0).margin(1e-4));
  }
}

TEST_CASE("the cylinder's clips: bend first (the default), then twist about joint 1's local z", "[cylinder][clip]") {
  const Model model = make_cylinder(CylinderParams{});
  REQUIRE(model.clips.size() == 2);
  REQUIRE(model.clips[0].name == "bend");
  REQUIRE(model.find_clip("twist") == 1);
  const Clip& twist = model.clips[1];
  REQUIRE(twist.key_count() == 4);
  for (int k = 0; k < 4; ++k) {
    const std::span<const RigidFrame> key = twist.key(k);
    INFO("key " << k);
    REQUIRE(rotation_angle_degrees(key[0].rotation) == Approx(0.0f).margin(1e-4));
    REQUIRE(rotation_angle_degrees(key[2].rotation) == Approx(0.0f).margin(1e-4));
    REQUIRE(rotation_angle_degrees(key[1].rotation) == Approx(60.0f * k).margin(1e-3));
    // About +z: x turns towards +y (for k = 3, 180 degrees, x goes to -x).
    const glm::vec3 x = key[1].rotation * glm::vec3(1, 0, 0);
    REQUIRE(x.x == Approx(std::cos(glm::radians(60.0f * k))).margin(1e-6));
    REQUIRE(x.y == Approx(std::sin(glm::radians(60.0f * k))).margin(1e-6));
    REQUIRE(x.z == Approx(0.0f).margin(1e-6));
    REQUIRE(key[1].translation == glm::vec3(0, 0, 25));
  }
}
