#pragma once
// The lab sheet's two-bone cylinder: mesh (question 3), skeleton (7-8),
// bend clip (13), weights (16 rigid, 20 linear, and a smooth band).
#include <string>
#include <string_view>

#include "core/model/model.hpp"

namespace skinlab {

enum class CylinderWeights { rigid, linear, smooth };
inline constexpr CylinderWeights kCylinderWeights[] = {CylinderWeights::rigid, CylinderWeights::linear,
                                                       CylinderWeights::smooth};
// "rigid" | "linear" | "smooth"; throws Error for anything else.
CylinderWeights parse_cylinder_weights(const std::string& name);
const char* to_string(CylinderWeights w);
// "rigid, linear or smooth", or joined by `separator` ("rigid|linear|smooth").
std::string cylinder_weights_names(std::string_view separator = {});

struct CylinderParams {
  float radius = 4.0f;
  float length = 50.0f;
  int samples_around = 40;  // vertices per ring (plus one seam copy for the texture)
  int samples_along = 40;   // rings from z = 0 to z = length
  CylinderWeights weights = CylinderWeights::linear;
  float band = 10.0f;  // width of the smooth blend, centred on z = length / 2
};

// Why the parameters cannot build a cylinder, or nothing.
std::optional<std::string> validate(const CylinderParams& p);

// A tube along +z from z = 0 to z = length. Ring i (0..samples_along-1) is at
// z = length * i / (samples_along - 1); each ring has samples_around + 1 vertices,
// the last repeating the first with u = 1. Outward normals, uv = (around, along).
Mesh build_cylinder_mesh(float radius, float length, int samples_around, int samples_along);

// Joint 0 at the origin, joint 1 at (0, 0, L/2) from 0, joint 2 at (0, 0, L/2)
// from 1; identity rotations. Local frames.
std::vector<RigidFrame> cylinder_bind_pose(float length);

// Four keys: joint 1 turned 0, 30, 60, 90 degrees about its local +x; joints 0
// and 2 unrotated. Named "bend".
Clip cylinder_bend_clip(float length);

// Four keys: joint 1 turned 0, 60, 120, 180 degrees about its local +z. Named "twist".
Clip cylinder_twist_clip(float length);

SkinWeights cylinder_weights(const Mesh& mesh, CylinderWeights mode, float length, float band);

Model make_cylinder(const CylinderParams& p);

}  // namespace skinlab
