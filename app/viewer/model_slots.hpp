#pragma once
// The models the viewer can switch between: the cylinder (its parameters edited
// live in the panel) and each MODEL of the command line. A model that fails to
// load keeps its error message for the panel instead of stopping the viewer.
// A slot is loaded when it is first shown (ViewerApp::select), not before: the
// start-up reads only the model the first frame shows.
#include <optional>
#include <string>
#include <vector>

#include "core/io/model_loader.hpp"

namespace skinlab::viewer {

struct ModelSlot {
  std::string label;  // as listed in the panel: the file's name (model_names.hpp)
  ModelRequest request;
  std::optional<Model> model;  // empty when loading failed
  std::string error;           // why, one line
  bool tried = false;          // whether load() has run since the request last changed
  bool is_cylinder() const { return request.model == "cylinder"; }
};

// Loads (or reloads) the slot's model from its request; on failure leaves the
// slot without a model and with the loader's message.
void load(ModelSlot& slot);

// Loads the slot unless it has been tried already.
void load_if_untried(ModelSlot& slot);

// The slots for a command line, none loaded: each MODEL in order, then the
// cylinder when no MODEL named it. With no MODEL at all: the project's cat first
// when it loads (loaded here, to know; silently dropped when it does not), then
// the cylinder.
std::vector<ModelSlot> make_slots(const std::vector<ModelRequest>& models, const CylinderParams& cylinder);

}  // namespace skinlab::viewer
