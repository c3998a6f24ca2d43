// Comparing outputs item by item: tolerances, rotations up to sign, sizes.
#include <catch2/catch.hpp>

#include <cmath>

#include "lab/grader/output.hpp"

using namespace skinlab::grader;

TEST_CASE("output: values within the expected item's tolerance are equal", "[lab][output]") {
  const Item e{"joint 0 translation", {1, 2, 3}, 1e-4};
  CHECK(same_item(e, Item{"joint 0 translation", {1.00009, 2, 3}, 0}));
  CHECK_FALSE(same_item(e, Item{"joint 0 translation", {1.0002, 2, 3}, 0}));
  CHECK_FALSE(same_item(e, Item{"joint 0 translation", {NAN, 2, 3}, 0}));
  CHECK_FALSE(same_item(e, Item{"joint 1 translation", {1, 2, 3}, 0}));
}

TEST_CASE("output: q and -q are the same rotation, not the same vector", "[lab][output]") {
  const Item rotation{"joint 0 rotation", {0.5, 0.5, -0.5, 0.5}, 1e-5, true};
  CHECK(same_item(rotation, Item{"joint 0 rotation", {-0.5, -0.5, 0.5, -0.5}, 0, true}));
  Item vector = rotation;
  vector.rotation = false;
  CHECK_FALSE(same_item(vector, Item{"joint 0 rotation", {-0.5, -0.5, 0.5, -0.5}, 0}));
}

TEST_CASE("output: the first difference, a shorter or longer output included", "[lab][output]") {
  Output a, b;
  a.add_count("number of joints", 2);
  a.add("joint 0 translation", glm::vec3(0), 1e-4);
  a.add("joint 1 translation", glm::vec3(1), 1e-4);
  b = a;
  CHECK(first_difference(a, b) == -1);
  b.items[2].values[1] = 2;
  CHECK(first_difference(a, b) == 2);
  b.items.pop_back();
  CHECK(first_difference(a, b) == 2);
  CHECK(first_difference(b, a) == 2);
}

TEST_CASE("output: values as a person reads them", "[lab][output]") {
  CHECK(format_values({1, 0, 25}) == "(1, 0, 25)");
  CHECK(format_values({3}) == "3");
  CHECK(format_values({-0.0, 5.96046e-08}, 1e-4) == "(0, 0)");
  CHECK(format_values({0.5, 1e-3}, 1e-4) == "(0.5, 0.001)");
}
