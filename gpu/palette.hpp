#pragma once
// The colours of weight painting, the same formulas as shaders/mesh.vert:
// each joint a distinct hue (golden-ratio steps around the colour wheel), and a
// heat ramp for one joint's weight (0 dark blue, 0.5 green, 1 red). For legends
// and swatches in the viewer's panel.
#include <glm/glm.hpp>

namespace skinlab::gpu {

glm::vec3 joint_colour(int joint);
glm::vec3 heat_colour(float weight);

}  // namespace skinlab::gpu
