#pragma once
// What a camera frames and a ground sits under, for a model over all its motion:
// pure geometry of the rest mesh, the skeleton, and a sample of every clip's
// poses (linear blend skinning), the same for every frame of the model.
#include <vector>

#include <glm/glm.hpp>

#include "core/model/mesh.hpp"
#include "core/model/model.hpp"

namespace skinlab {

// `b` grown to hold `p` (or every point of `points`).
void grow(Bounds& b, const glm::vec3& p);
void grow(Bounds& b, const std::vector<glm::vec3>& points);

struct Framing {
  Bounds rest;    // the rest mesh
  Bounds motion;  // rest mesh, bind skeleton, and the sampled poses' surfaces and joints
  // A sample of the surface's vertices (every one when few, else a spread-out
  // sample) and every joint, at rest and in each sampled pose: what the camera frames.
  std::vector<glm::vec3> points;
};

// Up to 25 poses of each clip (evaluate_pose, clamped), skinned by linear blend.
Framing compute_framing(const Model& model);

}  // namespace skinlab
