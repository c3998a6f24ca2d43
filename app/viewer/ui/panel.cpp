#include "app/viewer/ui/panel.hpp"

#include <cfloat>
#include <cstdio>

#include <imgui.h>

#include "app/viewer/ui/animation_controls_panel.hpp"
#include "app/viewer/ui/frame_breakdown_panel.hpp"
#include "app/viewer/ui/inspector_window.hpp"
#include "app/viewer/joint_filter.hpp"
#include "app/viewer/ui/lab_panel.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/ui/lesson_window.hpp"
#include "app/viewer/ui/model_loading_panel.hpp"
#include "app/viewer/ui/method_comparison_panel.hpp"
#include "app/viewer/ui/model_slots_panel.hpp"
#include "app/viewer/ui/split_outlines.hpp"
#include "app/viewer/ui/timeline.hpp"
#include "app/viewer/ui/weights_panel.hpp"
#include "app/viewer/ui/controls_panel.hpp"
#include "gpu/palette.hpp"

namespace skinlab::viewer {

namespace {

// The cylinder's sliders: changed ones rebuild it.
void cylinder_section(ViewerApp& app, float aspect) {
  CylinderParams p = app.cylinder_params();
  bool changed = false;
  changed |= ImGui::SliderFloat("radius", &p.radius, 0.5f, 20.0f, "%.1f");
  changed |= ImGui::SliderFloat("length", &p.length, 5.0f, 200.0f, "%.0f");
  changed |= ImGui::SliderInt("samples around", &p.samples_around, 3, 128);
  changed |= ImGui::SliderInt("samples along", &p.samples_along, 2, 128);
  int mode = static_cast<int>(p.weights);
  changed |= ImGui::RadioButton("rigid", &mode, static_cast<int>(CylinderWeights::rigid));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("linear", &mode, static_cast<int>(CylinderWeights::linear));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("smooth", &mode, static_cast<int>(CylinderWeights::smooth));
  p.weights = static_cast<CylinderWeights>(mode);
  if (p.weights == CylinderWeights::smooth) changed |= ImGui::SliderFloat("band", &p.band, 0.1f, p.length, "%.1f");
  if (changed) app.rebuild_cylinder(p, aspect);
  if (!app.cylinder_error().empty())
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", app.cylinder_error().c_str());
}

void model_section(ViewerApp& app, float aspect) {
  // The models, a remove button, every failure's message (model_slots_panel.hpp).
  model_picker(app, aspect);
  const int current = app.current();
  draw_loading_status(app);
  // What the importer adapted and the textures that could not be read: one
  // closed line unless asked for, so a model with many does not push the panel down.
  const Model* model = app.model();
  const gpu::RenderModel* rm = app.render_model();
  const std::size_t warnings = (model ? model->import_warnings.size() : 0) + (rm ? rm->warnings().size() : 0);
  if (warnings > 0 && ImGui::TreeNode("warnings", "%zu warning%s", warnings, warnings == 1 ? "" : "s")) {
    auto show = [](const std::vector<std::string>& lines) {
      for (const std::string& w : lines) {
        ImGui::Bullet();
        ImGui::TextWrapped("%s", w.c_str());
      }
    };
    if (model) show(model->import_warnings);
    if (rm) show(rm->warnings());
    ImGui::TreePop();
  }
  if (current >= 0 && app.slot(current).is_cylinder()) cylinder_section(app, aspect);  // its own weights' mode
  weights_choice(app);
}

// What the skeleton overlay's colours mean, in its colours (gpu/palette.hpp).
void skeleton_legend(const gpu::DisplayOptions& d) {
  const auto swatch = [](const glm::vec4& c, const char* what) {
    ImGui::ColorButton(what, ImVec4(c.r, c.g, c.b, c.a), ImGuiColorEditFlags_NoTooltip,
                       ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
    ImGui::SameLine(0.0f, 4.0f);
    ImGui::TextUnformatted(what);
  };
  if (d.skeleton) {
    swatch(gpu::kRootJointColour, "root joint");
    ImGui::SameLine();
    swatch(gpu::kJointColour, "joint");
    ImGui::SameLine();
    swatch(gpu::kBoneColour, "bone");
    if (d.bind_ghost) ImGui::SameLine();
  }
  if (d.bind_ghost) swatch(gpu::kBindGhostColour, "bind pose");
}

// The display toggles and the weight colouring, for the model `m` as uploaded (`rm`).
void display_section(ViewSettings& settings, const Model* m, const gpu::RenderModel* rm) {
  gpu::DisplayOptions& d = settings.display;
  int bind = settings.bind_pose ? 1 : 0;
  ImGui::RadioButton("animated", &bind, 0);
  ImGui::SameLine();
  ImGui::RadioButton("bind pose", &bind, 1);
  settings.bind_pose = bind == 1;
  ImGui::Checkbox("mesh", &d.mesh);
  ImGui::SameLine();
  ImGui::Checkbox("skeleton", &d.skeleton);
  ImGui::SameLine();
  ImGui::Checkbox("joint axes", &d.joint_axes);
  ImGui::Checkbox("wireframe", &d.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("ground", &d.ground);
  ImGui::SameLine();
  ImGui::BeginDisabled(!rm || !rm->has_texture());
  ImGui::Checkbox("texture", &d.texture);
  ImGui::EndDisabled();
  ImGui::Checkbox("bind pose ghost", &d.bind_ghost);
  if (d.skeleton || d.bind_ghost) skeleton_legend(d);

  int colouring = static_cast<int>(d.colouring);
  ImGui::RadioButton("shaded", &colouring, static_cast<int>(gpu::Colouring::shaded));
  ImGui::SameLine();
  ImGui::RadioButton("weights", &colouring, static_cast<int>(gpu::Colouring::weights));
  ImGui::SameLine();
  ImGui::RadioButton("one joint", &colouring, static_cast<int>(gpu::Colouring::heatmap));
  d.colouring = static_cast<gpu::Colouring>(colouring);
  if (m && d.colouring != gpu::Colouring::shaded) {
    // The joints as a list: the heatmap's choice, each with its weight colour.
    static char filter[64] = "";  // the list's filter box, kept between frames
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputTextWithHint("##joint filter", "filter joints (name or index)", filter, sizeof filter);
    if (ImGui::BeginListBox("##joints", ImVec2(-FLT_MIN, kJointListRows * ImGui::GetTextLineHeightWithSpacing()))) {
      for (int j = 0; j < m->joint_count(); ++j) {
        if (!joint_matches(m->skeleton.names[static_cast<std::size_t>(j)], j, filter)) continue;
        const glm::vec3 c = gpu::joint_colour(j);
        ImGui::ColorButton("##c", ImVec4(c.r, c.g, c.b, 1.0f), ImGuiColorEditFlags_NoTooltip,
                           ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
        ImGui::SameLine();
        ImGui::PushID(j);
        if (ImGui::Selectable(m->skeleton.names[static_cast<std::size_t>(j)].c_str(), d.heat_joint == j)) {
          d.heat_joint = j;
          d.colouring = gpu::Colouring::heatmap;
        }
        ImGui::PopID();
      }
      ImGui::EndListBox();
    }
  }
}

// The skinning path and method (a split view of two methods draws its own two).
void method_choice(gpu::DisplayOptions& d, bool split) {
  int path = static_cast<int>(d.skinning);
  ImGui::RadioButton("GPU skinning", &path, static_cast<int>(gpu::Skinning::gpu));
  ImGui::SameLine();
  ImGui::RadioButton("CPU skinning", &path, static_cast<int>(gpu::Skinning::cpu));
  d.skinning = static_cast<gpu::Skinning>(path);
  int method = static_cast<int>(d.method);
  ImGui::BeginDisabled(split);  // the split view draws both
  for (const SkinningMethod m : kSkinningMethods) {
    if (m != kSkinningMethods[0]) {
      ImGui::SameLine();  // unless the button would not fit: then on the next line
      const float needed = ImGui::CalcTextSize(skinning_method_title(m)).x + ImGui::GetFrameHeight() +
                           ImGui::GetStyle().ItemInnerSpacing.x;
      if (ImGui::GetContentRegionAvail().x < needed) ImGui::NewLine();
    }
    ImGui::RadioButton(skinning_method_title(m), &method, static_cast<int>(m));
  }
  ImGui::EndDisabled();
  d.method = static_cast<SkinningMethod>(method);
}

// Each skinning path's cost per frame.
void path_timing_rows(const PathTiming& gpu_path, const PathTiming& cpu_path) {
  auto row = [](const char* name, const PathTiming& t) {
    if (t.cpu_ms < 0.0) ImGui::Text("%s: not measured yet", name);
    else if (t.gpu_ms < 0.0) ImGui::Text("%s: %.3f ms CPU / frame", name, t.cpu_ms);
    else ImGui::Text("%s: %.3f ms CPU, %.3f ms GPU / frame", name, t.cpu_ms, t.gpu_ms);
  };
  row("GPU path", gpu_path);
  row("CPU path", cpu_path);
}

void skinning_section(ViewerApp& app, float aspect) {
  const ViewSettings& s = app.settings();
  method_choice(app.settings().display, s.split && s.split_differs == SplitSetting::method);
  split_controls(app, aspect);
  centres_progress_line(app.centres_precompute());
  path_timing_rows(app.gpu_timing(), app.cpu_timing());
}

// Play/pause and the step buttons of `p` (the timeline has the same).
void transport_buttons(Player& p) {
  if (ImGui::Button(p.playing() ? "pause" : "play")) toggle_play(p);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) step_key(p, -1);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##forward", ImGuiDir_Right)) step_key(p, +1);
}

// The player's speed, loop mode and frame.
void player_sliders(Player& p) {
  float speed = static_cast<float>(p.speed());
  if (ImGui::SliderFloat("speed", &speed, -2.0f, 4.0f, "%.2f")) p.set_speed(speed);
  int mode = static_cast<int>(p.loop_mode());
  static const char* const kModes[] = {"loop", "ping-pong", "clamp"};
  if (ImGui::Combo("at the end", &mode, kModes, 3)) p.set_loop_mode(static_cast<LoopMode>(mode));
  float frame = static_cast<float>(p.frame());
  if (ImGui::SliderFloat("frame", &frame, 0.0f, static_cast<float>(last_frame(p)), "%.2f")) p.seek_frame(frame);
}

void playback_section(ViewerApp& app) {
  Player* p = app.player();
  if (!p) return;
  if (script_controls(app)) return;  // a script drives the pose
  AnimationChoices& choices = app.animation();
  clip_controls(*p, choices.transition);
  transport_buttons(*p);
  ImGui::SameLine();
  ImGui::BeginDisabled(!app.can_blink());
  if (ImGui::Button("blink")) app.blink();
  ImGui::EndDisabled();
  if (!app.can_blink() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("%s", app.blink_unavailable().c_str());
  if (app.can_blink()) {
    ImGui::SliderFloat("lids shut", &choices.held_blink, 0.0f, 1.0f, "%.2f");
    auto_blink_controls(choices.auto_blink);
  }
  player_sliders(*p);
}

void statistics_section(const Model* m, const FrameProbe& probe) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::Text("%.1f fps (%.2f ms)", io.Framerate, io.Framerate > 0.0f ? 1000.0f / io.Framerate : 0.0f);
  if (m)
    ImGui::Text("%zu vertices, %zu triangles, %d joints", m->mesh.vertex_count(), m->mesh.triangle_count(),
                m->joint_count());
  draw_frame_breakdown(probe.breakdown());
}

}  // namespace

void draw_panel(ViewerApp& app, const FrameProbe& probe, const StatusLine& status, float aspect) {
  // Docked along the left edge (layout.hpp); it scrolls when taller than the window.
  const Rect docked = app.layout().panel;
  ImGui::SetNextWindowPos(ImVec2(docked.min.x, docked.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(docked.size.x, docked.size.y), ImGuiCond_Always);
  ImGui::Begin(
      "Skinlab", nullptr,
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_MenuBar);
  if (ImGui::BeginMenuBar()) {
    file_menu();
    ImGui::EndMenuBar();
  }
  ImGui::PushItemWidth(ImGui::GetWindowWidth() * 0.55f);  // room for the labels in a narrow panel
  lab_section(app, aspect);                               // --lab only
  model_section(app, aspect);
  if (ImGui::CollapsingHeader("display", ImGuiTreeNodeFlags_DefaultOpen))
    display_section(app.settings(), app.model(), app.render_model());
  if (ImGui::CollapsingHeader("skinning", ImGuiTreeNodeFlags_DefaultOpen)) skinning_section(app, aspect);
  if (ImGui::CollapsingHeader("playback", ImGuiTreeNodeFlags_DefaultOpen)) playback_section(app);
  method_comparison_section(app);
  if (ImGui::CollapsingHeader("statistics", ImGuiTreeNodeFlags_DefaultOpen)) statistics_section(app.model(), probe);
  draw_developer_section(probe.allocations_last_frame());
  if (ImGui::CollapsingHeader("controls")) controls_section(app, aspect);
  if (app.lesson_step() < 0) {
    char label[64];  // formatted here: no allocation per frame
    const int left_at = app.lesson_left_at();
    if (left_at < 0) std::snprintf(label, sizeof label, "start the lesson (PageDown)###lesson");
    else std::snprintf(label, sizeof label, "back to the lesson, step %d (PageDown)###lesson", left_at + 1);
    if (ImGui::Button(label)) move_lesson(app, +1, aspect);
  }
  // Last, so that nothing above it moves while it shows (the saved screenshot's path).
  if (ImGui::GetTime() < status.until) ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1.0f), "%s", status.text.c_str());
  ImGui::PopItemWidth();
  ImGui::End();
  split_labels(app);
  draw_split_outlines(app);
  draw_open_window(app, aspect);
  draw_inspector(app);
  draw_lesson_window(app, aspect);
  if (Player* p = app.player(); p && !app.script())
    draw_timeline(app.layout().timeline, *p);  // a script shows its clock in the panel
}

}  // namespace skinlab::viewer
