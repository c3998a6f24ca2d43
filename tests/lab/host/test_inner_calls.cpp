// A loaded lab library's calls between its own lab functions reach the program's
// (inner_calls()), so the grader answers them with the reference; the table holds
// the library's own definitions.
#include <catch2/catch.hpp>

#include <dlfcn.h>

#include "lab/host/inner_calls.hpp"
#include "lab/reference/lab_reference.hpp"
#include "tests/lab/lab_solution.hpp"

using namespace skinlab;

namespace {

int interpolated_calls = 0;
lab::skeleton_geometry counting_interpolated(const lab::skeleton_geometry& a, const lab::skeleton_geometry& b,
                                             float alpha) {
  ++interpolated_calls;
  return lab_reference::interpolated(a, b, alpha);
}

}  // namespace

TEST_CASE("inner calls: the program exports every lab function under its C++ name", "[lab][inner_calls]") {
  const lab_host::LabSymbols& s = lab_host::lab_symbols();
  CHECK(std::string(s.multiply) == "_ZN3lab8multiplyERKSt6vectorINS_11joint_frameESaIS1_EES5_");
  CHECK(std::string(s.current_key) == "_ZN3lab11current_keyEiii");
  CHECK(dlsym(RTLD_DEFAULT, s.pose_at) == reinterpret_cast<void*>(&lab::pose_at));
}

TEST_CASE("inner calls: the program's lab functions answer as the reference", "[lab][inner_calls]") {
  const lab::skeleton_geometry a = {{{1, 2, 3}, {1, 0, 0, 0}}};
  CHECK(lab::inversed(a)[0].translation == glm::vec3(-1, -2, -3));
  CHECK(lab::current_key(2000, 500, 4) == 0);
}

TEST_CASE("inner calls: the solution's pose_at calls interpolated through them", "[lab][inner_calls][solution]") {
  const lab_host::LabFunctions& solution = lab_test::solution_functions();
  REQUIRE(solution.pose_at);
  // The table holds the library's definitions, not the program's.
  CHECK(reinterpret_cast<void*>(solution.pose_at) != reinterpret_cast<void*>(&lab::pose_at));
  CHECK(reinterpret_cast<void*>(solution.multiply) != reinterpret_cast<void*>(&lab::multiply));

  lab_host::LabFunctions& inner = lab_host::inner_calls();
  const auto saved = inner.interpolated;
  inner.interpolated = counting_interpolated;
  interpolated_calls = 0;
  const lab::skeleton_animation keys = lab_reference::cylinder_animation(50);
  const lab::skeleton_geometry pose = solution.pose_at(keys, {-1, 0, 1}, 1, 0.5f);
  inner.interpolated = saved;
  CHECK(interpolated_calls == 1);
  REQUIRE(pose.size() == 3);
  // Halfway from 30 to 60 degrees: joint 2 at 45 degrees about x, 25 above joint 1 at z = 25.
  CHECK(pose[2].translation.y == Approx(-25 * std::sin(glm::radians(45.0f))).margin(1e-4));
  CHECK(pose[2].translation.z == Approx(25 + 25 * std::cos(glm::radians(45.0f))).margin(1e-4));
}
