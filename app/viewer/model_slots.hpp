#pragma once
// The models the viewer can switch between: the cylinder (its parameters edited
// live in the panel) and each MODEL of the command line. A model that fails to
// load keeps its error message for the panel instead of stopping the viewer.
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
  bool is_cylinder() const { return request.model == "cylinder"; }
};

// Loads (or reloads) the slot's model from its request; on failure leaves the
// slot without a model and with the loader's message.
void load(ModelSlot& slot);

// The slots for a command line: each MODEL in order, then the cylinder when no
// MODEL named it. With no MODEL at all: the project's cat first when it loads
// (silently dropped when it does not), then the cylinder.
std::vector<ModelSlot> make_slots(const std::vector<ModelRequest>& models, const CylinderParams& cylinder);

}  // namespace skinlab::viewer
