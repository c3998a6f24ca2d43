#include "app/viewer/picking.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <vector>

#include "app/viewer/script_output.hpp"
#include "core/analysis/inspection.hpp"
#include "core/skin/centres_cache.hpp"
#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/skin/skin.hpp"

namespace skinlab::viewer {

namespace {

glm::mat4 view_projection_of(const gpu::OrbitCamera& camera, glm::vec2 viewport) {
  const float aspect = viewport.x > 0.0f && viewport.y > 0.0f ? viewport.x / viewport.y : 1.0f;
  return gpu::view_projection_matrix(camera, aspect);
}

// Moeller-Trumbore: the ray's parameter at triangle (a, b, c), with the hit's
// barycentric (u, v) for b and c; false when it misses.
bool intersect(const glm::vec3& origin, const glm::vec3& dir, const glm::vec3& a, const glm::vec3& b,
               const glm::vec3& c, float& t, float& u, float& v) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 p = glm::cross(dir, e2);
  const float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12f) return false;
  const float inv = 1.0f / det;
  const glm::vec3 s = origin - a;
  u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return false;
  const glm::vec3 q = glm::cross(s, e1);
  v = glm::dot(dir, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return false;
  t = glm::dot(e2, q) * inv;
  return t > 0.0f;
}

}  // namespace

bool project_to_screen(const glm::mat4& view_projection, const glm::vec3& p, glm::vec2 viewport, glm::vec2& out) {
  const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
  if (clip.w <= 0.0f) return false;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  out = glm::vec2((ndc.x * 0.5f + 0.5f) * viewport.x, (0.5f - ndc.y * 0.5f) * viewport.y);
  return true;
}

int pick_joint(std::span<const RigidFrame> global, const glm::mat4& view_projection, glm::vec2 viewport,
               glm::vec2 cursor, float radius) {
  int best = -1;
  float best_distance = radius;
  for (std::size_t j = 0; j < global.size(); ++j) {
    glm::vec2 s;
    if (!project_to_screen(view_projection, global[j].translation, viewport, s)) continue;
    const float d = glm::length(s - cursor);
    if (d <= best_distance) {
      best_distance = d;
      best = static_cast<int>(j);
    }
  }
  return best;
}

std::int64_t pick_vertex(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                         const glm::mat4& view_projection, glm::vec2 viewport, glm::vec2 cursor) {
  if (viewport.x <= 0.0f || viewport.y <= 0.0f) return -1;
  // The cursor's ray: its points on the near and far planes, back in world space.
  const glm::vec2 ndc(2.0f * cursor.x / viewport.x - 1.0f, 1.0f - 2.0f * cursor.y / viewport.y);
  const glm::mat4 inv = glm::inverse(view_projection);
  const glm::vec4 near4 = inv * glm::vec4(ndc, -1.0f, 1.0f), far4 = inv * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 origin = glm::vec3(near4) / near4.w;
  const glm::vec3 dir = glm::normalize(glm::vec3(far4) / far4.w - origin);
  std::int64_t best = -1;
  float best_t = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    const std::uint32_t ia = indices[i], ib = indices[i + 1], ic = indices[i + 2];
    float t, u, v;
    if (!intersect(origin, dir, positions[ia], positions[ib], positions[ic], t, u, v) || t >= best_t) continue;
    best_t = t;
    const float w = 1.0f - u - v;
    best = w >= u && w >= v ? ia : (u >= v ? ib : ic);
  }
  return best;
}

SkinningMethod skin_as_drawn(const ViewerApp& app, SkinningMethod method, std::vector<glm::vec3>& positions,
                             std::vector<glm::vec3>& normals) {
  const Model& m = *app.model();
  const Pose& pose = app.pose();
  const SkinningMethod shown = pose.dual_quaternions_valid ? method : SkinningMethod::linear_blend;
  skin(m, pose, shown, positions, normals, nullptr,
       skinning_centres(app.centres_precompute().source(), m, pose, shown).get());
  return shown;
}

namespace {

Selection pick_in_view(ViewerApp& app, glm::vec2 cursor, glm::vec2 window) {
  const Model* m = app.model();
  if (!m) return {};
  // The view under the cursor (in split view, the half it is over), in its own pixels.
  int count = 0;
  const auto views = app.views(glm::ivec2(window), count);
  const gpu::FrameSettings* view = &views[0];
  for (int i = 1; i < count; ++i)
    if (cursor.x >= static_cast<float>(views[static_cast<std::size_t>(i)].origin.x))
      view = &views[static_cast<std::size_t>(i)];
  cursor.x -= static_cast<float>(view->origin.x);
  const glm::vec2 viewport(view->size);
  const Pose& pose = app.pose();
  const glm::mat4 vp = view_projection_of(app.camera(), viewport);
  const gpu::DisplayOptions& d = view->display;
  if (d.skeleton || d.joint_axes) {
    const int j = pick_joint(pose.global, vp, viewport, cursor);
    if (j >= 0) return {Selection::Kind::joint, j, app.current()};
  }
  if (!d.mesh && !d.wireframe) return {};
  // The surface as the view shows it; only on a click, so the buffers are local.
  std::vector<glm::vec3> positions, normals;
  const SkinningMethod shown = skin_as_drawn(app, d.method, positions, normals);
  const std::int64_t v = pick_vertex(positions, m->mesh.indices, vp, viewport, cursor);
  if (v >= 0) return {Selection::Kind::vertex, static_cast<int>(v), app.current(), shown};
  return {};
}

}  // namespace

Selection pick(ViewerApp& app, glm::vec2 cursor, glm::vec2 window) {
  app.selection() = pick_in_view(app, cursor, window);
  const Selection& s = app.selection();
  gpu::DisplayOptions& d = app.settings().display;
  if (s.kind == Selection::Kind::joint && d.colouring == gpu::Colouring::heatmap) d.heat_joint = s.index;
  if (s.kind != Selection::Kind::none) app.place_inspector(cursor);
  return s;
}

void print_selection(const ViewerApp& app) {
  const Selection& s = app.selection();
  const Model* m = app.model();
  if (s.kind == Selection::Kind::joint && m)
    report_selected_joint(s.index, m->skeleton.names[static_cast<std::size_t>(s.index)]);
  else if (s.kind == Selection::Kind::vertex && m) {
    // The position the vertex inspector shows for the method of the view it was picked in (CPU).
    VertexReport r;
    const auto centres = app.centres_precompute().source().find_model_centres(*m);  // there when a cor view drew it
    inspect_vertex(*m, app.pose(), static_cast<std::size_t>(s.index), r,
                   centres ? std::span<const glm::vec3>(centres->centres) : std::span<const glm::vec3>());
    report_selected_vertex(s.index, reported_position(r, s.view_method));
  } else report_selected_nothing();
}

}  // namespace skinlab::viewer
