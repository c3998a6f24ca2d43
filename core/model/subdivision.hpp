#pragma once
// A denser copy of a skinned model of the same shape and weights: what a large
// imported model costs the precomputations (bench cor --large, and the tests of
// the centres of rotation on a large model).
#include "core/model/model.hpp"

namespace skinlab {

// `m` with every triangle cut into four at its edges' midpoints: a midpoint's
// position is the mean of its edge's ends, its normal their normalized sum, its
// weights the mean of theirs (the kMaxInfluences largest kept, scaled to sum 1);
// the old vertices keep their indices. Texture coordinates and submeshes are dropped.
Model subdivided(const Model& m);

}  // namespace skinlab
