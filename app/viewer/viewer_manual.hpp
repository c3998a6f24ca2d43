#pragma once
// `skinlab --man`: the viewer's manual page in roff, skinlab(1), from the same
// option list as its --help (viewer_args.hpp) and the same shortcut table as its
// help overlay (shortcuts.hpp).
#include <string>

namespace skinlab::viewer {

std::string viewer_manual();

}  // namespace skinlab::viewer
