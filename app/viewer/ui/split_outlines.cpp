#include "app/viewer/ui/split_outlines.hpp"

#include <imgui.h>

#include "app/viewer/picking.hpp"
#include "app/viewer/silhouette.hpp"
#include "core/skin/skin.hpp"

namespace skinlab::viewer {

namespace {

struct OutlineState {
  const Model* model = nullptr;
  std::size_t vertices = 0;
  Silhouette silhouette;
  std::vector<glm::vec3> positions, normals;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
};

OutlineState& state() {
  static OutlineState s;
  return s;
}

ImU32 colour_of(SkinningMethod m) {
  const glm::vec3 c = skinning_method_info(m).colour;
  return IM_COL32(static_cast<int>(255 * c.r), static_cast<int>(255 * c.g), static_cast<int>(255 * c.b), 255);
}

}  // namespace

void draw_split_outlines(ViewerApp& app) {
  const ViewSettings& settings = app.settings();
  const Model* m = app.model();
  gpu::RenderModel* rm = app.render_model();
  // Outlined by the other half's method on the model's own weights: only a split by method.
  if (!settings.split || settings.split_differs != SplitSetting::method || !settings.split_outlines || !m || !rm)
    return;
  OutlineState& s = state();
  if (s.model != m || s.vertices != m->mesh.vertex_count()) {  // another model, or the cylinder rebuilt
    s.silhouette = Silhouette(m->mesh.positions, m->mesh.indices);
    s.model = m;
    s.vertices = m->mesh.vertex_count();
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  int count = 0;
  const auto views = app.views(glm::ivec2(static_cast<int>(display.x), static_cast<int>(display.y)), count);
  if (count < 2) return;
  const glm::vec3 eye = gpu::eye_position(app.camera());
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  for (int i = 0; i < 2; ++i) {
    const gpu::FrameSettings& view = views[static_cast<std::size_t>(i)];
    const SkinningMethod other = views[static_cast<std::size_t>(1 - i)].display.method;
    // The other half's surface as it draws it: cor about the centres its view holds.
    const bool needs_centres = skinning_method_info(other).needs.centres;
    const CentresOfRotation* centres = needs_centres ? rm->held_centres() : nullptr;
    if ((needs_centres && !centres) || (other != SkinningMethod::linear_blend && !app.pose().dual_quaternions_valid))
      continue;
    skin(*m, app.pose(), other, s.positions, s.normals, nullptr, centres);
    s.silhouette.find(s.positions, eye, s.edges);
    const glm::vec2 viewport(view.size);
    const glm::mat4 vp = gpu::view_projection_matrix(app.camera(), viewport.x / viewport.y);
    const float x0 = static_cast<float>(view.origin.x);
    draw->PushClipRect(ImVec2(x0, 0.0f), ImVec2(x0 + viewport.x, viewport.y), true);
    const ImU32 colour = colour_of(other);
    for (const auto& [a, b] : s.edges) {
      glm::vec2 p, q;
      if (project_to_screen(vp, s.positions[a], viewport, p) && project_to_screen(vp, s.positions[b], viewport, q))
        draw->AddLine(ImVec2(x0 + p.x, p.y), ImVec2(x0 + q.x, q.y), colour, 2.0f);
    }
    draw->PopClipRect();
  }
}

}  // namespace skinlab::viewer
