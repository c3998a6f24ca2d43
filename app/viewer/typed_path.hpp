#pragma once
// What a path typed in File → Open names. The field starts with the window's
// folder, selected whole, so typing replaces it: a path starting with / is taken
// as it is, ~ and ~/... start at the home folder, anything else is in the window's
// folder. No window here: the tests check it.
#include <string>
#include <string_view>

namespace skinlab::viewer {

// `typed` without its leading and trailing blanks, resolved as above against
// `folder` and `home` ($HOME; empty: a ~ is a name like any other). "" for blank text.
std::string resolve_typed_path(std::string_view typed, const std::string& folder, const std::string& home);

}  // namespace skinlab::viewer
