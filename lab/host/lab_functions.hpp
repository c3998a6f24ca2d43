#pragma once
// The lab's functions as a table of pointers, one field per function of lab.hpp
// (named as there), and the vertex shader's text. A student's library fills one
// (lab_library.hpp), the reference another (reference_functions()); the grader
// grades a table, so a test swaps one field for a mistaken variant without a build.
#include <string>

#include "lab/lab.hpp"

namespace skinlab::lab_host {

// Every function of lab.hpp, in the sheet's order, each with its question.
// (Left as written: clang-format 14 reflows an X-macro list differently on each pass.)
// clang-format off
#define SKINLAB_LAB_FUNCTIONS(X)                                                                          \
  X(build_cylinder, "Q3") X(cylinder_bind_pose, "Q8") X(cylinder_parent_id, "Q8") X(local_to_global, "Q10") \
  X(extract_bones, "Q11") X(cylinder_animation, "Q13") X(current_key, "Q15") X(rigid_weights, "Q16")       \
  X(inversed, "Q17") X(multiply, "Q18") X(binded_skeleton, "Q19") X(apply_skinning, "Q19")                  \
  X(linear_weights, "Q20") X(lerp, "Q21") X(slerp, "Q21") X(interpolated, "Q22") X(pose_at, "Q23")          \
  X(weight_colour, "Q25")
// clang-format on

struct LabFunctions {
#define SKINLAB_LAB_FIELD(name, question) decltype(&::lab::name) name = nullptr;
  SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_FIELD)
#undef SKINLAB_LAB_FIELD
  // Q28: skinning.vert's text and where it was read from; both empty when the
  // folder has none.
  std::string skinning_vert;
  std::string skinning_vert_path;
};

// The reference's table: core/ answering the lab's API (lab/reference), no shader.
const LabFunctions& reference_functions();

}  // namespace skinlab::lab_host
