#include "app/viewer/ui/inspector_window.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_internal.h>  // the size the window's content asks for, a table's columns' width

#include "core/analysis/inspection.hpp"
#include "core/skin/centres_cache.hpp"
#include "app/viewer/picking.hpp"
#include "app/viewer/readout.hpp"
#include "app/viewer/script_output.hpp"
#include "app/viewer/ui/text_fit.hpp"

namespace skinlab::viewer {

namespace {

// The reports and the read-back buffers, kept from frame to frame so that an
// inspector left open allocates nothing (skin_on_gpu sizes the buffers to the mesh).
struct InspectorState {
  JointReport joint;
  VertexReport vertex;
  std::vector<glm::vec3> positions, normals;
  // The lab's comparison as last printed (script_output.hpp), to print it on a change only.
  int reported_joint = -1;
  std::array<glm::vec3, 4> reported_translations{};
  std::array<glm::quat, 4> reported_rotations{};
  std::size_t reported_vertex = SIZE_MAX;
  std::array<glm::vec3, 2> reported_positions{};
};

InspectorState& state() {
  static InspectorState s;
  return s;
}

constexpr const char* kCut = "inspector";  // what a cut-off cell is reported as (text_fit.hpp)
constexpr ImGuiTableFlags kTable = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoHostExtendX;

// A table as wide as its columns' content asks (ImGui's measure of the frame before):
// in a window narrower than that the window scrolls sideways, where a table of the
// window's width would shrink its last columns and clip their numbers.
bool begin_table(const char* id, int columns, ImGuiTableFlags flags = kTable) {
  const ImGuiTable* before = ImGui::TableFindByID(ImGui::GetID(id));
  return ImGui::BeginTable(id, columns, flags, ImVec2(before ? before->ColumnsAutoFitWidth : 0.0f, 0.0f));
}

void text_cell(const char* text) {
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(text);
  check_text_fits(kCut);
}

// A number right-aligned in the next cell, with `decimals` decimals and no "-0"
// (a proportional font does not line up padded numbers: the columns do).
void number_cell(double value, int decimals = 4) {
  ImGui::TableNextColumn();
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, shown(value, decimals));
  const float room = ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(text).x;
  if (room > 0.0f) ImGui::SetCursorPosX(ImGui::GetCursorPosX() + room);
  ImGui::TextUnformatted(text);
  check_text_fits(kCut);
}

// A row of a label and three or four numbers.
void vector_row(const char* label, const glm::vec3& v) {
  ImGui::TableNextRow();
  text_cell(label);
  for (int i = 0; i < 3; ++i) number_cell(v[i]);
}

// One frame: its quaternion, translation and 4x4 matrix in a table, its rotation as
// an angle about a unit axis below.
void frame_rows(const char* title, const FrameNumbers& f) {
  if (!ImGui::TreeNodeEx(title, ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (begin_table("##frame", 5)) {
    const glm::quat& q = f.rotation;
    ImGui::TableNextRow();
    text_cell("q (x y z w)");
    for (const float c : {q.x, q.y, q.z, q.w}) number_cell(c);
    vector_row("t", f.translation);
    for (int r = 0; r < 4; ++r) {
      ImGui::TableNextRow();
      text_cell(r == 0 ? "matrix" : "");
      for (int c = 0; c < 4; ++c) number_cell(f.matrix[c][r]);
    }
    ImGui::EndTable();
  }
  const glm::vec3 axis = shown_axis(f.axis);
  ImGui::Text("%.3f° about (%.4f, %.4f, %.4f)", shown(f.angle_degrees, 3), shown(axis.x, 4), shown(axis.y, 4),
              shown(axis.z, 4));
  check_text_fits(kCut);
  ImGui::TreePop();
}

glm::mat4 view_projection(const ViewerApp& app, glm::vec2 viewport) {
  const float aspect = viewport.x > 0.0f && viewport.y > 0.0f ? viewport.x / viewport.y : 1.0f;
  return gpu::view_projection_matrix(app.camera(), aspect);
}

// `draw(view, viewport, view_projection)` once for each view of the window (two in
// split view); a point projected by view_projection into viewport is offset by
// the view's origin to land in the window.
template <class Draw>
void for_each_view(const ViewerApp& app, Draw draw) {
  const ImGuiIO& io = ImGui::GetIO();
  int count = 0;
  const auto views =
      app.views(glm::ivec2(static_cast<int>(io.DisplaySize.x), static_cast<int>(io.DisplaySize.y)), count);
  for (int i = 0; i < count; ++i) {
    const gpu::FrameSettings& view = views[static_cast<std::size_t>(i)];
    const glm::vec2 viewport(view.size);
    draw(view, viewport, view_projection(app, viewport));
  }
}

void mark_joint(const ViewerApp& app, const RigidFrame& g) {
  const gpu::RenderModel* rm = app.render_model();
  const float length = rm ? 0.1f * rm->motion_bounds().diagonal() : 1.0f;
  for_each_view(app, [&](const gpu::FrameSettings& view, glm::vec2 viewport, const glm::mat4& vp) {
    const ImVec2 offset(static_cast<float>(view.origin.x), 0.0f);
    glm::vec2 o;
    if (!project_to_screen(vp, g.translation, viewport, o)) return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImU32 colours[3] = {IM_COL32(255, 60, 60, 255), IM_COL32(60, 230, 60, 255), IM_COL32(80, 120, 255, 255)};
    for (int a = 0; a < 3; ++a) {
      glm::vec3 axis(0.0f);
      axis[a] = length;
      glm::vec2 tip;
      if (project_to_screen(vp, transform_point(g, axis), viewport, tip))
        draw->AddLine(ImVec2(o.x + offset.x, o.y), ImVec2(tip.x + offset.x, tip.y), colours[a], 4.0f);
    }
    draw->AddCircle(ImVec2(o.x + offset.x, o.y), 10.0f, IM_COL32(255, 255, 0, 255), 0, 2.0f);
  });
}

// The vertex where each view draws it: by its method (DQS when it can).
void mark_vertex(const ViewerApp& app, const VertexReport& r) {
  for_each_view(app, [&](const gpu::FrameSettings& view, glm::vec2 viewport, const glm::mat4& vp) {
    glm::vec2 s;
    if (project_to_screen(vp, reported_position(r, view.display.method), viewport, s))
      ImGui::GetBackgroundDrawList()->AddCircle(ImVec2(s.x + static_cast<float>(view.origin.x), s.y), 7.0f,
                                                IM_COL32(255, 255, 0, 255), 0, 2.0f);
  });
}

// skinlab --lab: the student's numbers beside the reference's for the joint (G_j and
// S_j, from the lab's last pose), printed for scripts when they change.
void lab_compare(const ViewerApp& app, JointReport& r) {
  if (!app.lab() || !app.lab_drawable() || !app.lab()->compare(r)) return;
  InspectorState& s = state();
  const std::array<glm::vec3, 4> t = {r.compared_global[0].translation, r.compared_global[1].translation,
                                      r.compared_skinning[0].translation, r.compared_skinning[1].translation};
  const std::array<glm::quat, 4> q = {r.compared_global[0].rotation, r.compared_global[1].rotation,
                                      r.compared_skinning[0].rotation, r.compared_skinning[1].rotation};
  if (s.reported_joint != r.joint || s.reported_translations != t || s.reported_rotations != q) {
    s.reported_joint = r.joint;
    s.reported_translations = t;
    s.reported_rotations = q;
    report_lab_inspected(r);
  }
}

void lab_joint_rows(const JointReport& r) {
  if (!r.compared) return;
  if (!ImGui::TreeNodeEx("yours | reference (the lab's pipelines)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (begin_table("##lab joint", 5)) {
    char label[64];
    for (int f = 0; f < 2; ++f) {
      const std::array<FrameNumbers, 2>& frames = f == 0 ? r.compared_global : r.compared_skinning;
      for (std::size_t side = 0; side < 2; ++side) {
        ImGui::TableNextRow();
        std::snprintf(label, sizeof label, "%s %s q", kComparedSides[side], f == 0 ? "G_j" : "S_j");
        text_cell(label);
        const glm::quat& rq = frames[side].rotation;
        for (const float c : {rq.x, rq.y, rq.z, rq.w}) number_cell(c);
        std::snprintf(label, sizeof label, "%s %s t", kComparedSides[side], f == 0 ? "G_j" : "S_j");
        vector_row(label, frames[side].translation);
      }
    }
    ImGui::EndTable();
  }
  ImGui::Text("|G_j t yours − reference| %.3g",
              glm::length(r.compared_global[0].translation - r.compared_global[1].translation));
  check_text_fits(kCut);
  ImGui::TreePop();
}

// The same for the vertex: both pipelines' CPU-skinned positions and their distance.
void lab_compare(const ViewerApp& app, VertexReport& r) {
  if (!app.lab() || !app.lab_drawable() || !app.lab()->compare(r)) return;
  InspectorState& s = state();
  if (s.reported_vertex != r.vertex || s.reported_positions != r.compared_positions) {
    s.reported_vertex = r.vertex;
    s.reported_positions = r.compared_positions;
    report_lab_inspected(r);
  }
}

void lab_vertex_rows(const VertexReport& r) {
  if (!r.compared) return;
  if (begin_table("##lab vertex", 4)) {
    char label[64];
    for (std::size_t side = 0; side < 2; ++side) {
      std::snprintf(label, sizeof label, "%s (the lab's)", kComparedSides[side]);
      vector_row(label, r.compared_positions[side]);
    }
    ImGui::EndTable();
  }
  ImGui::Text("|yours − reference| %.3g", r.compared_distance);
  check_text_fits(kCut);
}

void joint_body(ViewerApp& app, const Model& m) {
  JointReport& r = state().joint;
  inspect_joint(m, app.pose(), app.selection().index, r);
  lab_compare(app, r);
  mark_joint(app, app.pose().global[static_cast<std::size_t>(r.joint)]);
  ImGui::Text("joint %d  %s", r.joint, r.name.c_str());
  if (r.parent >= 0) ImGui::Text("parent %d  %s", r.parent, r.parent_name.c_str());
  else ImGui::TextUnformatted("root (no parent)");
  if (ImGui::Button("copy to clipboard")) ImGui::SetClipboardText(format_joint(r).c_str());
  frame_rows("local L_j (in the parent's frame)", r.local);
  frame_rows("global G_j = G_parent L_j", r.global);
  frame_rows("bind B_j", r.bind);
  frame_rows("inverse bind B_j⁻¹", r.inverse_bind);
  frame_rows("skinning S_j = G_j B_j⁻¹", r.skinning);
  const DualQuaternion& d = r.skinning_dual_quaternion;
  ImGui::TextUnformatted("S_j as a dual quaternion (x y z w):");
  if (begin_table("##dual quaternion", 5)) {
    for (const auto& [label, part] : {std::pair{"real", d.real}, std::pair{"dual", d.dual}}) {
      ImGui::TableNextRow();
      text_cell(label);
      for (const float c : {part.x, part.y, part.z, part.w}) number_cell(c);
    }
    ImGui::EndTable();
  }
  if (std::fabs(r.skinning_scale - 1.0f) > 1e-6f) ImGui::Text("uniform scale %.6g", r.skinning_scale);
  lab_joint_rows(r);
}

void vertex_body(ViewerApp& app, const Model& m) {
  InspectorState& readback = state();
  const auto v = static_cast<std::size_t>(app.selection().index);
  VertexReport& r = readback.vertex;
  // cor's numbers when its centres are there (computed once cor was on screen): the
  // render model's, held once drawn; else a lookup (which fingerprints the model).
  gpu::RenderModel* rm = app.render_model();
  const CentresOfRotation* held = rm ? rm->held_centres() : nullptr;
  const auto found = held ? nullptr : app.centres_precompute().source().find_model_centres(m);
  const CentresOfRotation* centres = held ? held : found.get();
  inspect_vertex(m, app.pose(), v, r,
                 centres ? std::span<const glm::vec3>(centres->centres) : std::span<const glm::vec3>());
  std::string gpu_error;
  if (rm) {
    try {
      for (const SkinningMethod method : kSkinningMethods) {
        MethodPosition& p = r.methods[method];
        if (!p.valid || !rm->has_gpu_program(method)) continue;
        app.renderer().skin_on_gpu(*rm, app.pose(), readback.positions, readback.normals, method);
        p.gpu = readback.positions[v];
        p.has_gpu = true;
      }
    } catch (const std::exception& e) {
      for (MethodPosition& p : r.methods.values) p.has_gpu = false;  // every method's or none
      gpu_error = e.what();
    }
  }
  lab_compare(app, r);
  mark_vertex(app, r);
  ImGui::Text("vertex %zu", v);
  if (ImGui::Button("copy to clipboard")) ImGui::SetClipboardText(format_vertex(r).c_str());
  if (begin_table("##rest", 4)) {
    vector_row("rest p0", r.rest);
    ImGui::EndTable();
  }
  if (begin_table("##influences", 5, kTable | ImGuiTableFlags_Borders)) {
    for (const char* name : {"joint", "weight", "S_j p0: x", "y", "z"}) ImGui::TableSetupColumn(name);
    ImGui::TableHeadersRow();
    char joint[96];
    for (const InfluenceNumbers& n : r.influences) {
      ImGui::TableNextRow();
      std::snprintf(joint, sizeof joint, "%d %s", n.joint, n.name.c_str());
      text_cell(joint);
      number_cell(n.weight);
      for (int i = 0; i < 3; ++i) number_cell(n.transformed[i]);
    }
    ImGui::EndTable();
  }
  char label[64];
  bool unavailable = false;
  if (begin_table("##methods", 4)) {
    for (const SkinningMethod method : kSkinningMethods) {
      const SkinningMethodInfo& info = skinning_method_info(method);
      const MethodPosition& p = r.methods[method];
      if (!p.valid) {
        // A method short of its centre (not computed yet) says nothing.
        unavailable |= info.needs.palette() && !r.palette_valid;
        continue;
      }
      if (info.needs.centres) {
        std::snprintf(label, sizeof label, "%s centre p*", info.abbreviation);
        vector_row(label, r.centre);
      }
      // The linear blend's by the lab sheet's formula.
      std::snprintf(label, sizeof label, "%s %s", info.abbreviation,
                    method == SkinningMethod::linear_blend ? "Σ w_j S_j p0" : "on the CPU");
      vector_row(label, p.cpu);
      if (p.has_gpu) {
        std::snprintf(label, sizeof label, "%s the GPU drew", info.abbreviation);
        vector_row(label, p.gpu);
        ImGui::TableNextRow();
        std::snprintf(label, sizeof label, "%s |GPU − CPU|", info.abbreviation);
        text_cell(label);
        ImGui::TableNextColumn();
        ImGui::Text("%.3g", glm::length(p.gpu - p.cpu));
        check_text_fits(kCut);
      }
    }
    ImGui::EndTable();
  }
  if (unavailable) ImGui::TextUnformatted("dqs, cor: not available, the joints are not rigid");
  if (!gpu_error.empty()) ImGui::TextWrapped("GPU read-back: %s", gpu_error.c_str());
  lab_vertex_rows(r);
}

// The window's place and size as drawn, in a line for scripts when they changed
// (script_output.hpp).
void report_placed(ImVec2 at, ImVec2 size) {
  static glm::vec4 reported(-1.0f);
  if (ImGui::IsWindowAppearing()) return;  // ImGui's first, hidden frame: not placed yet
  const glm::vec4 now(at.x, at.y, size.x, size.y);
  if (now == reported) return;
  reported = now;
  report_inspector({at.x, at.y}, {size.x, size.y});
}

}  // namespace

void draw_inspector(ViewerApp& app) {
  Selection& s = app.selection();
  const Model* m = app.model();
  if (s.kind != Selection::Kind::none && (s.slot != app.current() || !m)) s = Selection{};
  if (s.kind == Selection::Kind::joint && s.index >= m->joint_count()) s = Selection{};
  if (s.kind == Selection::Kind::vertex && static_cast<std::size_t>(s.index) >= m->mesh.vertex_count()) s = Selection{};
  if (s.kind == Selection::Kind::none) return;  // nothing to show: no window
  // At its dock (layout.hpp: where it hid least of the model when it opened), sized
  // to its content within the dock's bounds, scrolling beyond them; collapsible.
  const Layout layout = app.layout();
  const Rect& b = layout.inspector_bounds;
  const InspectorDock dock = app.inspector_dock();
  const bool right = dock.column == InspectorDock::Column::right_edge;
  ImGui::SetNextWindowPos(ImVec2(right ? b.max().x : b.min.x, dock.bottom ? b.max().y : b.min.y), ImGuiCond_Always,
                          ImVec2(right ? 1.0f : 0.0f, dock.bottom ? 1.0f : 0.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(160.0f, b.size.x), 0.0f), ImVec2(b.size.x, b.size.y));
  bool open = true;
  ImGui::Begin("Inspector", &open,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_HorizontalScrollbar |
                   ImGuiWindowFlags_NoSavedSettings);
  report_placed(ImGui::GetWindowPos(), ImGui::GetWindowSize());
  ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(5.0f, 1.0f));  // numbers apart, rows close
  if (s.kind == Selection::Kind::joint) joint_body(app, *m);
  else vertex_body(app, *m);
  ImGui::PopStyleVar();
  ImGui::End();
  // The size its content asks for (within the bounds of the dock it goes to: layout.hpp),
  // known after the first, hidden frame: the layout's, and the placement's.
  if (ImGuiWindow* w = ImGui::FindWindowByName("Inspector"); w && !w->Collapsed) {
    const ImVec2 wanted = ImGui::CalcWindowNextAutoFitSize(w);
    app.set_inspector_size({wanted.x, wanted.y});
  }
  if (!open) app.selection() = Selection{};  // its close button
}

}  // namespace skinlab::viewer
