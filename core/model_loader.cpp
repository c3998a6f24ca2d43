#include "core/model_loader.hpp"

#include "core/error.hpp"

namespace skinlab {

Model load_model(const ModelRequest& request) {
  if (request.model == "cylinder") return make_cylinder(request.cylinder);
  throw Error("unknown model '" + request.model + "' (expected cylinder)");
}

}  // namespace skinlab
