#pragma once
// Inputs of the skinning checks (Q19 on the CPU, Q28 on the GPU): the sheet's bend
// and random weights over six joints.
#include "lab/grader/case_data.hpp"

namespace skinlab::grader {

// The cylinder's bend at `key` (key 2: joint 1 at 60 degrees, the sheet's figure 4),
// length 50: T and B global, and S = T B^-1 (the reference's).
struct SheetBend {
  ::lab::skeleton_geometry animated_global, bind_global, binded;
};
SheetBend sheet_bend(int key);

// `vertices` random points, each with six random influences over `joints` joints
// (weights summing to 1), and random rigid frames S for the joints.
struct RandomSkin {
  ::lab::mesh_skinned mesh;
  ::lab::skeleton_geometry binded;
};
RandomSkin random_skin(CaseRandom& random, int vertices, int joints);

}  // namespace skinlab::grader
