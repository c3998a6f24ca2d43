#pragma once
// Who answers a lab function's call to another lab function (the student's
// pose_at calling interpolated, interpolated calling slerp, cylinder_animation
// calling cylinder_bind_pose): by default the reference, so that one wrong
// answer fails one question only.
//
// How: the lab library is built with -fsemantic-interposition and without
// -Bsymbolic (lab/library/CMakeLists.txt), so its calls to its own lab::
// functions go through the dynamic linker, which looks in the program first.
// A program linking skinlab_lab_host defines every lab:: function (inner_calls.cpp)
// and exports them (exports.list, added to its link by CMake): each forwards to
// the table below. The student's own definitions stay reachable by dlsym on the
// library's handle, which is how lab_library.hpp fills a student's table.
#include "lab/host/lab_functions.hpp"

namespace skinlab::lab_host {

// The table the program's lab:: functions forward to; reference_functions() until
// set. A viewer showing a student's whole pipeline may point it at the student's.
LabFunctions& inner_calls();

// The symbol name (mangled) of each lab:: function as this program exports it,
// e.g. "_ZN3lab8multiplyERKSt6vectorINS_11joint_frameESaIS1_EES5_"; throws Error
// when the program does not export them (linked without exports.list).
#define SKINLAB_LAB_SYMBOL(name, question) const char* name;
struct LabSymbols {
  SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_SYMBOL)
};
#undef SKINLAB_LAB_SYMBOL
const LabSymbols& lab_symbols();

}  // namespace skinlab::lab_host
