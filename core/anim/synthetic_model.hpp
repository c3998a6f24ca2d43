#pragma once
// A skeleton of any size with one keyed clip and no mesh, for measuring the pose
// path (`skinlab-cli bench pose`) and checking it allocates nothing at scale.
#include "core/model/model.hpp"

namespace skinlab {

// `joints` joints in a binary tree (joint j's parent is (j - 1) / 2), each one
// unit above its parent at rest; one clip "wave" of `keys` keys at 30 fps in
// which every joint turns about its own axis by up to 20 degrees.
Model make_synthetic_skeleton(int joints, int keys = 30);

}  // namespace skinlab
