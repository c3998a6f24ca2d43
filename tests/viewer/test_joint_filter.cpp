// The joint list's filter: names holding the text in any case, or the index typed.
#include <catch2/catch.hpp>

#include "app/viewer/joint_filter.hpp"

using skinlab::viewer::joint_matches;

TEST_CASE("the joint list's filter: part of the name in any case, or the index", "[panel]") {
  CHECK(joint_matches("front_shoulder_L", 33, ""));
  CHECK(joint_matches("front_shoulder_L", 33, "   "));
  CHECK(joint_matches("front_shoulder_L", 33, "shoulder"));
  CHECK(joint_matches("front_shoulder_L", 33, "SHOULDER_l"));
  CHECK(joint_matches("front_shoulder_L", 33, " front "));
  CHECK(joint_matches("front_shoulder_L", 33, "33"));
  CHECK_FALSE(joint_matches("front_shoulder_L", 33, "3"));  // an index is whole, not a part
  CHECK_FALSE(joint_matches("front_shoulder_L", 33, "back"));
  CHECK_FALSE(joint_matches("front_shoulder_L", 33, "shoulder_R"));
  CHECK(joint_matches("joint3", 3, "3"));  // the index, and the name holds it too
  CHECK(joint_matches("eye_L", 12, "e"));
}
