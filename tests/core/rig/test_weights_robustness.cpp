// The automatic weights on the cases that leave Blender's bone heat with unweighted
// vertices or no solution, each built here: both methods weight every vertex, keep
// seams closed and do not depend on the scale; bone heat's weights are derived by
// hand where the case decides them.
#include <catch2/catch.hpp>

#include "core/io/model_loader.hpp"
#include "tests/core/rig/rig_cases.hpp"

using namespace skinlab;
using namespace rig_test;

namespace {

// Two parallel bones, joint 0 -> 1 at x = -2 and joint 2 -> 3 at x = +2, from z = -3 to
// z = 3; their leaves outside every box below.
RigCase two_bones() {
  RigCase c;
  c.joint(-1, {-2.0f, 0.0f, -3.0f});
  c.joint(0, {-2.0f, 0.0f, 3.0f});
  c.joint(-1, {2.0f, 0.0f, -3.0f});
  c.joint(2, {2.0f, 0.0f, 3.0f});
  return c;
}

// A body around both bones (z within 2 of 0, where only the segments are near).
void add_body(RigCase& c, int skip = -1) { add_box(c.mesh, {-3.5f, -1.5f, -2.0f}, {3.5f, 1.5f, 2.0f}, 6, skip); }

std::size_t vertices_so_far(const RigCase& c) { return c.mesh.vertex_count(); }

void require_sound(const RigCase& c, const ComputedWeights& w) {
  require_every_vertex_weighted(c.mesh, w.weights, static_cast<int>(c.parents.size()));
  CHECK(w.report.direct + w.report.indirect + w.report.fallback == w.report.points);
  CHECK(w.report.max_influences <= kMaxInfluences);
}

}  // namespace

TEST_CASE("a shell inside the body is weighted, and a shell around one bone only follows it alone", "[rig][weights]") {
  RigCase c = two_bones();
  add_body(c);
  const std::size_t inner = vertices_so_far(c);
  add_box(c.mesh, {-2.6f, -0.5f, -0.5f}, {-1.4f, 0.5f, 0.5f}, 3);  // around bone 0 -> 1 only
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const ComputedWeights w = c.weights(m);
    require_sound(c, w);
    for (std::size_t v = inner; v < c.mesh.vertex_count(); ++v) {
      // Heat: every point of the shell is nearest bone 0 -> 1 and sees it, the system
      // then has w_0 = 1 on the shell exactly. Geodesic: joint 0 dominates.
      if (m == WeightMethod::heat) REQUIRE(weight_of(w.weights, v, 0) == Approx(1.0).margin(1e-6));
      else REQUIRE(weight_of(w.weights, v, 0) > 0.9);
    }
  }
}

TEST_CASE("a shell that no ray from a bone reaches still gets the nearest bone's weight", "[rig][weights]") {
  RigCase c = two_bones();
  add_body(c);
  add_box(c.mesh, {0.2f, -0.4f, -0.4f}, {1.0f, 0.4f, 0.4f}, 3);  // a closed shell...
  const std::size_t hidden = vertices_so_far(c);
  add_box(c.mesh, {0.4f, -0.2f, -0.2f}, {0.8f, 0.2f, 0.2f}, 2);  // ...around this one: no straight line out
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const ComputedWeights w = c.weights(m);
    require_sound(c, w);
    if (m == WeightMethod::heat) CHECK(w.report.fallback == box_points(2));  // the hidden shell alone
    for (std::size_t v = hidden; v < c.mesh.vertex_count(); ++v) {
      // Nearest bone 2 -> 3 (x = 2: 1.2 to 1.6 away; bone 0 -> 1 is 2.4 or more).
      if (m == WeightMethod::heat) REQUIRE(weight_of(w.weights, v, 2) == Approx(1.0).margin(1e-6));
      else REQUIRE(weight_of(w.weights, v, 2) > 0.5);
    }
  }
}

TEST_CASE("seams of duplicated vertices get one row: both sides identical", "[rig][weights]") {
  RigCase c = two_bones();
  add_body(c);  // every edge of the box is a seam: its faces have vertices of their own
  REQUIRE(c.mesh.vertex_count() > box_points(6));
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const ComputedWeights w = c.weights(m);
    require_sound(c, w);  // checks seams bit for bit
    CHECK(w.report.points == box_points(6));
  }
}

TEST_CASE("three triangles on one edge, a hole, two boxes that cross, an isolated triangle and vertex",
          "[rig][weights]") {
  SECTION("non-manifold edge") {
    RigCase c = two_bones();
    add_body(c);
    // Two fins on the body's top front edge (y = -1.5, z = 2): four triangles on it.
    add_triangle(c.mesh, {-1.0f, -1.5f, 2.0f}, {1.0f, -1.5f, 2.0f}, {0.0f, -3.0f, 3.0f});
    add_triangle(c.mesh, {-1.0f, -1.5f, 2.0f}, {1.0f, -1.5f, 2.0f}, {0.0f, -3.0f, 1.0f});
    for (const WeightMethod m : kWeightMethods) require_sound(c, c.weights(m));
  }
  SECTION("a hole") {
    RigCase c = two_bones();
    add_body(c, 5);  // the top face left open
    for (const WeightMethod m : kWeightMethods) require_sound(c, c.weights(m));
  }
  SECTION("two boxes that cross, one around each bone") {
    RigCase c = two_bones();
    const std::size_t second = [&] {
      add_box(c.mesh, {-3.0f, -1.0f, -2.0f}, {0.5f, 1.0f, 2.0f}, 5);
      return c.mesh.vertex_count();
    }();
    add_box(c.mesh, {-0.5f, -1.0f, -2.0f}, {3.0f, 1.0f, 2.0f}, 5);
    for (const WeightMethod m : kWeightMethods) {
      INFO(weight_method_name(m));
      const ComputedWeights w = c.weights(m);
      require_sound(c, w);
      // Each box's far end (|x| >= 2.5) follows its own bone.
      for (std::size_t v = 0; v < c.mesh.vertex_count(); ++v) {
        const float x = c.mesh.positions[v].x;
        if (x <= -2.5f) REQUIRE(weight_of(w.weights, v, 0) > 0.9);
        if (x >= 2.5f) REQUIRE(weight_of(w.weights, v, 2) > 0.9);
      }
      CHECK(second > 0);
    }
  }
  SECTION("a single isolated triangle, and a vertex no triangle uses") {
    RigCase c;
    c.joint(-1, {0.0f, 0.0f, 0.0f});  // one joint: a point
    add_triangle(c.mesh, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f});
    add_vertex(c.mesh, {2.0f, 2.0f, 2.0f});
    for (const WeightMethod m : kWeightMethods) {
      const ComputedWeights w = c.weights(m);
      require_sound(c, w);
      for (std::size_t v = 0; v < 4; ++v) REQUIRE(weight_of(w.weights, v, 0) == 1.0);
    }
  }
}

TEST_CASE("a bone outside the mesh takes no vertex that a bone inside is nearer", "[rig][weights]") {
  RigCase c = two_bones();
  c.joint(-1, {20.0f, 0.0f, -3.0f});  // joint 4 -> 5, far outside the box around bone 0 -> 1
  c.joint(4, {20.0f, 0.0f, 3.0f});
  add_box(c.mesh, {-3.0f, -1.0f, -2.0f}, {-1.0f, 1.0f, 2.0f}, 4);
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const ComputedWeights w = c.weights(m);
    require_sound(c, w);
    for (std::size_t v = 0; v < c.mesh.vertex_count(); ++v) {
      REQUIRE(weight_of(w.weights, v, 4) == 0.0);
      // Heat: bone 0 -> 1 is the nearest and seen from every vertex (at most 1 away,
      // bone 2 -> 3 at least 3): weight 1.
      if (m == WeightMethod::heat) REQUIRE(weight_of(w.weights, v, 0) == Approx(1.0).margin(1e-6));
    }
  }
}

TEST_CASE("the weights do not depend on the scale: x 0.001 and x 1000 give the same within 1e-6", "[rig][weights]") {
  RigCase c = two_bones();
  add_body(c);
  add_box(c.mesh, {0.2f, -0.4f, -0.4f}, {1.0f, 0.4f, 0.4f}, 3);
  add_box(c.mesh, {0.4f, -0.2f, -0.2f}, {0.8f, 0.2f, 0.2f}, 2);
  add_triangle(c.mesh, {-1.0f, -1.5f, 2.0f}, {1.0f, -1.5f, 2.0f}, {0.0f, -3.0f, 3.0f});
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const SkinWeights unit = c.weights(m).weights;
    for (const float scale : {0.001f, 1000.0f}) {
      INFO("scale " << scale);
      RigCase s = c;
      for (glm::vec3& p : s.mesh.positions) p *= scale;
      for (RigidFrame& f : s.bind) f.translation *= scale;
      CHECK(largest_difference(unit, s.weights(m).weights, 4) <= 1e-6);
    }
  }
}

TEST_CASE("the same weights bit for bit on 1 and 2 threads (the project's cat)", "[rig][weights]") {
  ModelRequest r;
  r.model = "cat";
  const Model cat = load_model(r);
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const ComputedWeights one = compute_weights(cat.mesh, cat.skeleton.parents, cat.bind_global, m, 1);
    const ComputedWeights two = compute_weights(cat.mesh, cat.skeleton.parents, cat.bind_global, m, 2);
    CHECK(one.weights.joints == two.weights.joints);
    CHECK(one.weights.weights == two.weights.weights);
    require_every_vertex_weighted(cat.mesh, two.weights, cat.joint_count());
  }
}
