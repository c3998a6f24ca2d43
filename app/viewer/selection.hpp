#pragma once
// What the user clicked: a joint or a mesh vertex of the model in one slot
// (a selection made on another model means nothing once the model changes).
#include "core/skin/skinning_method.hpp"

namespace skinlab::viewer {

struct Selection {
  enum class Kind { none, joint, vertex };
  Kind kind = Kind::none;
  int index = -1;  // joint or vertex index
  int slot = -1;   // ViewerApp::current() when it was made
  // The method of the view it was picked in (a split view's half, or the one
  // view): the vertex is reported where that method puts it.
  SkinningMethod view_method = SkinningMethod::linear_blend;
};

}  // namespace skinlab::viewer
