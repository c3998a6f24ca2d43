#pragma once
// The scene the lab sheet sets for each of its questions, in lab mode: the
// panel's question list and --question Q set it. The cylinder's weights, the
// pose (its frame at one key a second, playing or not), what is drawn: Q3 the
// mesh's wireframe in the bind pose, Q8 the skeleton in the bind pose, Q14 the
// four keys played, Q19 the 60° pose of the sheet's figure 4 with rigid
// weights, Q20 the bend with linear weights, Q24 the cat's animation played
// with its skeleton and the error view, Q25 the weights' colours (on the cat when
// a model is listed with --lab: the sheet's Q24-25 are the cat's).
#include <string>

#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// Sets question `id`'s scene ("Q19") and selects it in the lab panel; false for
// a question the lab does not have.
bool apply_lab_question(ViewerApp& app, const std::string& id, float aspect);

}  // namespace skinlab::viewer
