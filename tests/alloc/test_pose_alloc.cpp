// The pose path (sample, local to global, S_j and their dual quaternions) allocates
// nothing per frame once the pose is sized, at 1,000 joints as at 37.
#include <catch2/catch.hpp>

#include "core/anim/pose.hpp"
#include "core/anim/synthetic_model.hpp"
#include "counting_new.hpp"

using namespace skinlab;
using skinlab::alloc_test::allocations_during;

TEST_CASE("evaluating a pose allocates nothing once it is sized", "[alloc][pose]") {
  for (const int joints : {37, 1000}) {
    const Model model = make_synthetic_skeleton(joints);
    REQUIRE(model.joint_count() == joints);
    Pose pose;
    evaluate_pose(model, 0, 0.0, ClipEnd::loop, pose);  // sizes it
    const auto allocations = allocations_during([&] {
      for (int i = 0; i < 200; ++i) evaluate_pose(model, 0, 0.37 * i, ClipEnd::loop, pose);
    });
    INFO(joints << " joints");
    CHECK(allocations == 0);
    CHECK(pose.dual_quaternions_valid);  // the whole path ran, palette included
  }
}
