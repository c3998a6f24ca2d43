#pragma once
// The cat as designed: its joints (bind pose, all frames axis-aligned) and the
// implicit shapes of its body, each carried by a joint. Faces +z, +y up, its
// left side is +x, paws on y = 0.
#include <array>
#include <string>
#include <vector>

#include "tools/catgen/implicit.hpp"

namespace catgen {

struct Joint {
  std::string name;
  int parent;      // -1 for the root, otherwise an earlier joint
  dvec3 position;  // bind pose, world space
};

struct Eye {
  int eye_joint, upper_lid_joint, lower_lid_joint;
  dvec3 center;
  double radius;
  double yaw_degrees;  // the gaze turns outwards by this much about +y
  // The eye's frame: columns are its right, up and gaze directions.
  glm::dmat3 frame() const;
};

// Eyelids: shells of a sphere around the eye between two elevations (degrees, about
// the eye's right axis, 0 = the gaze) and radii (in eye radii).
struct Lid {
  double edge_elevation, far_elevation;  // the lid's free edge, and where it ends inside
  double inner_radius, outer_radius;
  double closed_rotation;  // rotation about the eye's right axis that closes it
};
// Shut, the two lids must cover the whole eyeball that the socket shows, the back
// too (seen from the side, the socket shows the eye's outer pole and what lies
// behind it): each reaches past the back of the eye (upper from 32 over the top to
// 235 degrees, lower from -30 under it to -205), so that turned shut (upper -12 to
// 191, lower -178 to -3) they overlap by 9 degrees in front and behind.
inline constexpr Lid kUpperLid{32.0, 235.0, 1.10, 1.20, 44.0};
inline constexpr Lid kLowerLid{-30.0, -205.0, 1.03, 1.09, -27.0};

struct Design {
  std::vector<Joint> joints;
  Field body;
  std::array<Eye, 2> eyes;                  // left (+x), right
  int find(const std::string& name) const;  // throws when missing
};

Design make_design();

}  // namespace catgen
