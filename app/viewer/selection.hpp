#pragma once
// What the user clicked: a joint or a mesh vertex of the model in one slot
// (a selection made on another model means nothing once the model changes).
namespace skinlab::viewer {

struct Selection {
  enum class Kind { none, joint, vertex };
  Kind kind = Kind::none;
  int index = -1;  // joint or vertex index
  int slot = -1;   // ViewerApp::current() when it was made
  // Picked in a view that draws by dual quaternions (the split view's right half,
  // or a DQS view): the vertex is where that view puts it.
  bool in_dqs_view = false;
};

}  // namespace skinlab::viewer
