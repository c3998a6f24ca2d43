// Q3's check: what a mesh is as a cylinder, whatever its tessellation.
#include <catch2/catch.hpp>

#include <cmath>

#include "lab/grader/cylinder_summary.hpp"
#include "lab/reference/lab_reference.hpp"

using namespace skinlab;

namespace {

// A tube written another way than the reference: no seam vertex, rings from the
// top down, each quad cut along the other diagonal.
lab::mesh_skinned other_tessellation(float r, float length, int around, int along) {
  lab::mesh_skinned m;
  for (int i = along - 1; i >= 0; --i)
    for (int k = 0; k < around; ++k) {
      const double a = 2.0 * M_PI * k / around;
      m.positions.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                             length * static_cast<float>(i) / static_cast<float>(along - 1)});
    }
  for (int i = 0; i + 1 < along; ++i)
    for (int k = 0; k < around; ++k) {
      // Ring i is the higher one here.
      const unsigned top = static_cast<unsigned>(i * around), bottom = top + static_cast<unsigned>(around);
      const unsigned a = bottom + k, b = bottom + (k + 1) % around, c = top + k, d = top + (k + 1) % around;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({b, d, c});
    }
  return m;
}

std::vector<double> item(const grader::Output& out, const std::string& label) {
  for (const grader::Item& i : out.items)
    if (i.label == label) return i.values;
  FAIL("no item " << label);
  return {};
}

}  // namespace

TEST_CASE("cylinder summary: the smallest tube, by hand", "[lab][cylinder_summary]") {
  const grader::Output s = grader::cylinder_summary(lab_reference::build_cylinder(1, 2, 3, 2), 1, 2, 3, 2);
  CHECK(item(s, "triangle indices past the last vertex") == std::vector<double>{0});
  CHECK(item(s, "distance of the vertices to the z axis (min, max)")[0] == Approx(1));
  CHECK(item(s, "height z of the vertices (min, max)")[1] == Approx(2));
  CHECK(item(s, "rings (distinct heights)") == std::vector<double>{2});
  CHECK(item(s, "spacing between rings (min, max)")[0] == Approx(2));
  CHECK(item(s, "vertices per ring (min, max)") == std::vector<double>{3, 3});
  CHECK(item(s, "angle in degrees between neighbours on a ring (min, max)")[1] == Approx(120));
  CHECK(item(s, "triangles wound inward (clockwise seen from outside)") == std::vector<double>{0});
  CHECK(item(s, "edges on one triangle only (the two rims)") == std::vector<double>{6});
  CHECK(item(s, "edges on three triangles or more") == std::vector<double>{0});
  // Three rectangles of side 2 sin(60 degrees) by 2.
  CHECK(item(s, "area of the triangles")[0] == Approx(3 * 2 * std::sin(M_PI / 3) * 2));
}

TEST_CASE("cylinder summary: another tessellation of the same tube is the same", "[lab][cylinder_summary]") {
  for (const auto& [around, along] : {std::pair{3, 2}, std::pair{8, 5}, std::pair{40, 40}}) {
    const grader::Output reference =
        grader::cylinder_summary(lab_reference::build_cylinder(4, 50, around, along), 4, 50, around, along);
    const grader::Output other =
        grader::cylinder_summary(other_tessellation(4, 50, around, along), 4, 50, around, along);
    CHECK(grader::first_difference(reference, other) == -1);
  }
}

TEST_CASE("cylinder summary: each defect shows in its own item", "[lab][cylinder_summary]") {
  const lab::mesh_skinned good = lab_reference::build_cylinder(4, 50, 8, 5);
  const grader::Output expected = grader::cylinder_summary(good, 4, 50, 8, 5);
  auto first_bad = [&](const lab::mesh_skinned& m) {
    const int i = grader::first_difference(expected, grader::cylinder_summary(m, 4, 50, 8, 5));
    return i < 0 ? std::string("none") : expected.items[static_cast<std::size_t>(i)].label;
  };
  lab::mesh_skinned flipped = good;
  for (glm::uvec3& t : flipped.triangles) std::swap(t.y, t.z);
  CHECK(first_bad(flipped) == "triangles wound inward (clockwise seen from outside)");
  lab::mesh_skinned holed = good;
  holed.triangles.pop_back();
  CHECK(first_bad(holed) == "edges on one triangle only (the two rims)");
  lab::mesh_skinned wide = good;
  for (glm::vec3& p : wide.positions) p.x *= 1.01f;
  CHECK(first_bad(wide) == "distance of the vertices to the z axis (min, max)");
  lab::mesh_skinned past = good;
  past.triangles.push_back({0, 1, static_cast<unsigned>(past.positions.size())});
  CHECK(first_bad(past) == "triangle indices past the last vertex");
  CHECK(first_bad(lab::mesh_skinned{}) == "distance of the vertices to the z axis (min, max)");
}
