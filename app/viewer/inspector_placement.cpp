#include "app/viewer/inspector_placement.hpp"

#include <limits>
#include <vector>

#include "app/viewer/picking.hpp"
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

namespace {

bool holds(const Rect& r, glm::vec2 p) {
  return p.x >= r.min.x && p.x <= r.max().x && p.y >= r.min.y && p.y <= r.max().y;
}

}  // namespace

InspectorDock choose_inspector_dock(const LayoutInput& in, const ScreenFootprint& model,
                                    std::optional<glm::vec2> selection) {
  LayoutInput at = in;
  at.inspector = true;
  const double panel_cost = 0.1 * model.total();
  InspectorDock best = kInspectorDocks[0];
  double best_cost = std::numeric_limits<double>::infinity();
  bool best_holds = true;
  for (const InspectorDock dock : kInspectorDocks) {
    at.inspector_dock = dock;
    const Rect r = dock_windows(at).inspector;
    if (r.empty()) continue;
    const bool over_selection = selection && holds(r, *selection);
    const double cost = model.covered(r) + (dock.column == InspectorDock::Column::panel ? panel_cost : 0.0);
    // Not over the selection beats over it; then the lower cost.
    if ((best_holds && !over_selection) || (over_selection == best_holds && cost < best_cost)) {
      best = dock;
      best_cost = cost;
      best_holds = over_selection;
    }
  }
  return best;
}

ScreenFootprint model_footprint(const ViewerApp& app) {
  const glm::vec2 window = app.window_units();
  ScreenFootprint footprint(window);
  const Model* m = app.model();
  if (!m || window.x <= 0.0f || window.y <= 0.0f) return footprint;
  int count = 0;
  const auto views = app.views(glm::ivec2(window), count);
  std::vector<glm::vec3> positions, normals;
  for (int i = 0; i < count; ++i) {
    const gpu::FrameSettings& view = views[static_cast<std::size_t>(i)];
    const glm::vec2 size(view.size);
    if (size.x <= 0.0f || size.y <= 0.0f) continue;
    skin_as_drawn(app, view.display.method, positions, normals);
    footprint.add_triangles(positions, m->mesh.indices, gpu::view_projection_matrix(app.camera(), size.x / size.y),
                            {static_cast<float>(view.origin.x), window.y - static_cast<float>(view.origin.y) - size.y},
                            size);
  }
  return footprint;
}

}  // namespace skinlab::viewer
