#include "app/viewer/start.hpp"

#include <charconv>
#include <cstdint>
#include <cstdio>

#include "app/common/option_values.hpp"
#include "app/viewer/layout.hpp"
#include "app/viewer/lab_questions.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/picking.hpp"
#include "core/analysis/inspection.hpp"
#include "gpu/camera.hpp"
#include "core/io/timeline_script_reader.hpp"

namespace skinlab::viewer {

namespace {

// `text` as a whole number below `count`, or -1.
int index_below(const std::string& text, std::size_t count) {
  int index = -1;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (ec == std::errc() && ptr == text.data() + text.size() && index >= 0 && static_cast<std::size_t>(index) < count)
    return index;
  return -1;
}

// --heat, --blink, --clip, --frame and --auto-blink on the first model.
void apply_pose_options(ViewerApp& app, const ViewerArgs& args, const Model& m, Player& player) {
  if (!args.heat_joint.empty()) {
    app.settings().display.heat_joint = require_joint(m, "--heat", args.heat_joint);
  }
  if (args.blink > 0.0f) {
    if (!app.can_blink()) throw UsageError("--blink: " + m.name + " cannot blink: " + app.blink_unavailable());
    app.animation().held_blink = args.blink;
  }
  if (!args.clip.empty()) player.play(require_clip(m, args.clip));
  if (args.frame >= 0.0) {
    const int keys = key_count(player);
    if (args.frame > last_frame(player))
      throw UsageError("--frame " + std::to_string(args.frame) + " is past the clip's last key (" +
                       std::to_string(keys - 1) + ")");
    player.seek_frame(args.frame);
    player.set_playing(false);  // a still frame, as the CLI's --frame
  }
  if (args.auto_blink > 0.0) {
    if (!app.can_blink()) throw UsageError("--auto-blink: " + m.name + " cannot blink: " + app.blink_unavailable());
    app.animation().auto_blink.enabled = true;
    app.animation().auto_blink.interval = args.auto_blink;
  }
}

// The inspector opens as after a click on the selection: where it hides least of
// the model, and not over the selected joint or vertex (where it projects in the
// window; the split view's halves: not known here, then only the model counts).
void place_inspector_beside(ViewerApp& app, const Selection& s) {
  const glm::vec2 window = app.window_units();
  if (window.x <= 0.0f || window.y <= 0.0f) return;
  const Model& m = *app.model();
  const Pose& pose = app.pose();
  glm::vec3 p;
  if (s.kind == Selection::Kind::joint) {
    if (static_cast<std::size_t>(s.index) >= pose.global.size()) return;
    p = pose.global[static_cast<std::size_t>(s.index)].translation;
  } else {
    p = reported_position(inspect_vertex(m, pose, static_cast<std::size_t>(s.index)), SkinningMethod::linear_blend);
  }
  glm::vec2 at;
  const bool seen = !app.settings().split &&
                    project_to_screen(gpu::view_projection_matrix(app.camera(), window.x / window.y), p, window, at);
  app.place_inspector(seen ? std::optional<glm::vec2>(at) : std::nullopt);
}

// --select joint:NAME|INDEX or vertex:INDEX on the current model.
void apply_select(ViewerApp& app, const std::string& select) {
  const Model* m = app.model();
  if (!m) return;
  const std::size_t colon = select.find(':');
  const std::string what = select.substr(colon + 1);
  Selection s;
  s.slot = app.current();
  if (select.compare(0, colon, "joint") == 0) {
    s.kind = Selection::Kind::joint;
    s.index = require_joint(*m, "--select", what);
  } else {
    s.kind = Selection::Kind::vertex;
    s.index = index_below(what, m->mesh.vertex_count());
    if (s.index < 0)
      throw UsageError("--select: " + m->name + " has vertices 0 to " + std::to_string(m->mesh.vertex_count() - 1) +
                       ", not '" + what + "'");
  }
  s.view_method = view_halves(app.settings()).halves[0].method;  // the first view's: reported by it
  app.selection() = s;
  place_inspector_beside(app, s);
}

}  // namespace

ViewerApp::BackgroundLoading startup_background_loading(const ViewerArgs& args) {
  const bool scripted = args.frames > 0 || !args.screenshot.empty() || !args.heat_joint.empty() || args.blink > 0.0f ||
                        !args.clip.empty() || args.frame >= 0.0 || args.auto_blink > 0.0 || !args.script.empty() ||
                        args.lesson > 0 || !args.select.empty();
  if (scripted) return ViewerApp::BackgroundLoading::none;
  // A test driving the viewer by its frame events expects the model of its first
  // frames, except an import's, which it waits for ("skinlab: loaded NAME").
  if (args.print_frames) return ViewerApp::BackgroundLoading::imports;
  return ViewerApp::BackgroundLoading::all;
}

void apply_start(ViewerApp& app, const ViewerArgs& args, float aspect) {
  // A scripted run (--frames, --screenshot, ...) draws computed weights from its first
  // frame: they are computed before it, whatever the model's size.
  if (app.background_loading() == ViewerApp::BackgroundLoading::none)
    app.weights_precompute().background_vertices = SIZE_MAX;
  // The first slot that loads; the ones before it say why they did not. Those
  // after it load when shown. A slot read in the background takes over from
  // here (ViewerApp::poll_loading goes on to the next if it fails).
  int first = 0;
  for (int i = 0; i < app.slot_count(); ++i) {
    if (app.reads_in_background(i)) {  // no start option needs the model (startup_background_loading)
      app.select_in_background(i, aspect);
      return;
    }
    app.load_slot(i);
    if (app.slot(i).model) {
      first = i;
      break;
    }
    std::fprintf(stderr, "skinlab: %s\n", app.slot(i).error.c_str());
  }
  app.select(first, aspect);
  Player* player = app.player();
  const Model* m = app.model();
  if (!m || !player) return;  // the panel shows why
  apply_pose_options(app, args, *m, *player);
  // Throws Error "FILE:LINE: message" for a bad line, as skinlab-cli does.
  if (!args.script.empty()) app.play_script(parse_timeline_file(args.script));
  app.update(0.0);
  // The lesson's step sets model, pose and toggles over the options above.
  if (args.lesson > 0) apply_lesson_step(app, args.lesson - 1, aspect);
  if (!args.lab_question.empty() && !apply_lab_question(app, args.lab_question, aspect))
    throw UsageError("--question " + args.lab_question + ": the lab has no scene for it (Q3 to Q28)");
  // After the lesson, whose steps clear the selection (and may have chosen another model).
  if (!args.select.empty()) apply_select(app, args.select);
}

}  // namespace skinlab::viewer
