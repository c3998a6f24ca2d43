#pragma once
// The colours of weight painting, the same formulas as shaders/mesh.vert:
// each joint a distinct hue (golden-ratio steps around the colour wheel), and a
// heat ramp for one joint's weight (0 dark blue, 0.5 green, 1 red). For legends
// and swatches in the viewer's panel.
#include <glm/glm.hpp>

namespace skinlab::gpu {

glm::vec3 joint_colour(int joint);
glm::vec3 heat_colour(float weight);

// The skeleton overlay's colours (skeleton_overlay.hpp), for the panel's legend too:
// bones, the root joint's dot, the other joints' dots, the bind-pose ghost.
inline const glm::vec4 kBoneColour(1.0f, 0.86f, 0.32f, 1.0f);
inline const glm::vec4 kRootJointColour(1.0f, 0.45f, 0.3f, 1.0f);
inline const glm::vec4 kJointColour(0.97f, 0.97f, 0.97f, 1.0f);
inline const glm::vec4 kBindGhostColour(0.62f, 0.66f, 0.74f, 1.0f);

}  // namespace skinlab::gpu
