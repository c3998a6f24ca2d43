#pragma once
// The known mistakes of each question: a wrong variant of the student's function
// (the way a student gets it wrong, written as plainly as the solution), named,
// with a hint pointing at the sheet's formula. The grader names the one whose
// output the student's matches; the tests swap each into the solution's table.
#include <vector>

#include "lab/grader/question.hpp"

namespace skinlab::grader {

// A Mistake's apply: the wrong `Variant` in the table's `Field`.
template <auto Field, auto Variant>
void swap_in(LabFunctions& table) {
  table.*Field = Variant;
}

std::vector<Mistake> build_cylinder_mistakes();      // Q3
std::vector<Mistake> bind_pose_mistakes();           // Q8
std::vector<Mistake> cylinder_animation_mistakes();  // Q13
std::vector<Mistake> rigid_weights_mistakes();       // Q16
std::vector<Mistake> linear_weights_mistakes();      // Q20
std::vector<Mistake> local_to_global_mistakes();     // Q10
std::vector<Mistake> extract_bones_mistakes();       // Q11
std::vector<Mistake> inversed_mistakes();            // Q17
std::vector<Mistake> multiply_mistakes();            // Q18
std::vector<Mistake> current_key_mistakes();         // Q15
std::vector<Mistake> lerp_slerp_mistakes();          // Q21
std::vector<Mistake> interpolated_mistakes();        // Q22
std::vector<Mistake> pose_at_mistakes();             // Q23
std::vector<Mistake> skinning_mistakes();            // Q19
std::vector<Mistake> weight_colour_mistakes();       // Q25
std::vector<Mistake> shader_mistakes();              // Q28

}  // namespace skinlab::grader
