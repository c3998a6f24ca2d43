#pragma once
// The panel's joint list (the one-joint heat map's choice), filtered by what is
// typed in its box: a course cat has 37 to 39 joints.
#include <string_view>

namespace skinlab::viewer {

// Rows the list shows at once before it scrolls.
inline constexpr int kJointListRows = 12;

// Whether joint `index` named `name` is listed under `filter`: always for an empty
// one (spaces only), else when the name holds it ignoring case, or it is the index.
bool joint_matches(std::string_view name, int index, std::string_view filter);

}  // namespace skinlab::viewer
