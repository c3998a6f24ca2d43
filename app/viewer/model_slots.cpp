#include "app/viewer/model_slots.hpp"

#include <exception>

#include "app/viewer/model_names.hpp"

namespace skinlab::viewer {

void load(ModelSlot& slot) {
  slot.model.reset();
  slot.error.clear();
  slot.tried = true;
  try {
    slot.model = load_model(slot.request);
    if (slot.model->mesh.vertex_count() == 0) {
      slot.model.reset();
      slot.error = slot.label + ": the model has no vertices";
    }
  } catch (const std::exception& e) {
    slot.error = e.what();
  }
}

void load_if_untried(ModelSlot& slot) {
  if (!slot.tried) load(slot);
}

std::vector<ModelSlot> make_slots(const std::vector<ModelRequest>& models, const CylinderParams& cylinder) {
  std::vector<ModelSlot> slots;
  bool have_cylinder = false;
  for (const ModelRequest& r : models) {
    ModelSlot s;
    s.label = model_display_name(r.model);  // the full path in the panel's tooltip
    s.request = r;
    have_cylinder = have_cylinder || s.is_cylinder();
    slots.push_back(std::move(s));
  }
  if (models.empty()) {
    ModelSlot cat;
    cat.label = "cat";
    cat.request.model = "cat";
    load(cat);
    if (cat.model) slots.push_back(std::move(cat));
  }
  if (!have_cylinder) {
    ModelSlot s;
    s.label = "cylinder";
    s.request.model = "cylinder";
    s.request.cylinder = cylinder;
    slots.push_back(std::move(s));
  }
  return slots;
}

}  // namespace skinlab::viewer
