#pragma once
// The viewer's state between frames: the models to switch between, the one on
// the GPU, its pose, the playback, the camera and the display toggles. The
// window, ImGui and input live at the edge (ui/main.cpp, ui/panel.cpp,
// ui/input.cpp); this is what they act on. Needs a current GL context.
//
// No public fields: the plain choices anyone may edit (what is drawn, the camera,
// the playback choices, the selection) come by reference from settings(),
// camera(), animation() and selection(), each read again every frame; every other
// change goes through a function that keeps what depends on it in step.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/animation_controls.hpp"
#include "app/viewer/model_loading.hpp"
#include "app/viewer/model_slots.hpp"
#include "app/viewer/camera_controls.hpp"
#include "app/viewer/lab_session.hpp"
#include "app/viewer/layout.hpp"
#include "app/viewer/centres_precompute.hpp"
#include "app/viewer/method_comparison.hpp"
#include "app/viewer/playback.hpp"
#include "app/viewer/script_playback.hpp"
#include "app/viewer/selection.hpp"
#include "app/viewer/view_settings.hpp"
#include "app/viewer/weights_precompute.hpp"
#include "core/anim/blink.hpp"
#include "core/anim/pose.hpp"
#include "gpu/renderer.hpp"

namespace skinlab::viewer {

// Smoothed per-frame cost of one skinning path, for the panel.
struct PathTiming {
  double cpu_ms = -1.0;  // skinning + upload + draw submission, on the CPU side
  double gpu_ms = -1.0;  // GPU time of the draw (timer query), -1 when unknown
};

class ViewerApp {
 public:
  // `weights_cache`: the one the slots' load hooks compute into (ViewerArgs), or a new one.
  ViewerApp(std::vector<ModelSlot> slots, const ViewSettings& settings,
            std::shared_ptr<const WeightsCache> weights_cache = std::make_shared<const WeightsCache>());
  ~ViewerApp();

  // ---- The models ----
  // The models to switch between (model_slots.hpp), each at a fixed address for
  // the app's lifetime (the current one's GPU copy and player refer to it).
  int slot_count() const { return static_cast<int>(slots_.size()); }
  const ModelSlot& slot(int index) const { return *slots_[static_cast<std::size_t>(index)]; }
  // Adds a slot at the end (loaded or not) and returns its index; the others stay where they are.
  // Under a computed settings().weights, a model file without weights of its own (an
  // OBJ without sk lines) takes that method's when it loads (own_weights_or).
  int add_slot(ModelSlot slot);
  // Removes slot `index` and hands it over (null for no such slot); the one after
  // takes its index. Removing the current slot leaves no model current
  // (current() == -1) until select().
  std::unique_ptr<ModelSlot> remove_slot(int index);
  // Puts a removed slot back at `index` (clamped to the list); the slots from there
  // on move one up, the current one with them. Returns its index.
  int insert_slot(int index, std::unique_ptr<ModelSlot> slot);
  // Loads slot `index` if it has not been tried yet (model_slots.hpp).
  void load_slot(int index);
  // Makes slot `index` current (-1: none): loads it if not tried yet, uploads it,
  // sizes the pose, puts the camera on it.
  // A model that cannot be uploaded keeps its error in the slot. Cancels a load
  // under way in the background.
  void select(int index, float aspect);
  // The current model as the first view draws it (with the weight set it draws: the
  // slot's model for its own, else a copy with the computed set), or null when its slot
  // failed to load or upload. What the inspector, picking and the methods compared read.
  const Model* model() const;
  int current() const { return current_; }
  // Its GPU copy, the first view's.
  const gpu::RenderModel* render_model() const;
  // For the inspector's read-back of what the GPU drew (Renderer::skin_on_gpu).
  gpu::RenderModel* render_model();
  gpu::Renderer& renderer() { return *renderer_; }

  // ---- Loading in the background ----
  // Which unread slots select_in_background reads on a worker thread: none (a
  // scripted run: --frames, --screenshot, options on the first model), imports
  // only (assimp files, which may take seconds), or every one (start.hpp chooses).
  enum class BackgroundLoading { none, imports, all };
  BackgroundLoading background_loading() const { return background_loading_; }
  void set_background_loading(BackgroundLoading loading) { background_loading_ = loading; }
  // select(), except that a slot not read yet (as background_loading says) is
  // read on a worker thread first (model_loading.hpp): the current model keeps
  // drawing meanwhile, and stays when the load fails or is cancelled.
  void select_in_background(int index, float aspect);
  // Once a frame: when the load has finished, uploads and selects its slot, or
  // keeps its error (and, with no model shown yet, starts on the next unread slot).
  void poll_loading(float aspect);
  // Whether select_in_background would read slot `index` on a worker thread.
  bool reads_in_background(int index) const;
  // The same for `slot` under `loading`, before there is an app (startup_models.hpp).
  static bool reads_in_background(const ModelSlot& slot, BackgroundLoading loading);
  // The textures of the model the next select() uploads, decoded already (the
  // start-up reads the first model while the window opens: startup_models.hpp).
  void use_decoded_textures(ModelTextures textures) { loaded_textures_ = std::move(textures); }
  // The load under way, or null.
  const BackgroundLoad* loading() const { return loading_.get(); }
  void cancel_loading();
  // Cancelled loads whose workers have not finished yet (poll_loading drops the others).
  std::size_t cancelled_loads_running() const;

  // ---- The cylinder ----
  // Its parameters (the panel's sliders, the lesson's weights), and why the last
  // ones given could not build a cylinder (empty when they could).
  const CylinderParams& cylinder_params() const { return cylinder_params_; }
  const std::string& cylinder_error() const { return cylinder_error_; }
  // Takes `params`, rebuilds the cylinder slot from them and re-uploads it when
  // current; parameters that cannot build one are kept, with their error, and the
  // old cylinder stays.
  void rebuild_cylinder(const CylinderParams& params, float aspect);

  // ---- A frame ----
  // Advances the player by `seconds` of wall time and evaluates the pose.
  void update(double seconds);
  // Draws the frame into the bound (window) framebuffer of `size` pixels: one
  // view, or with settings().split the two methods of the split view side by side.
  void render(glm::ivec2 size);
  // The views a window of `size` shows (`count` of them): the whole window, or in
  // split view its two halves (gpu::split_view) of the part right of the panel
  // (all of it when the panel is hidden), drawn_halves() left and right. Each with
  // this frame's camera, display (the half's method) and ground; origin and size in
  // the units of `size`.
  std::array<gpu::FrameSettings, 2> views(glm::ivec2 size, int& count) const;
  // Why the last frame could not draw the model by a method (dqs on joints that
  // scale, lbs on the GPU past its joint limit), or empty.
  const std::string& draw_refusal() const { return draw_refusal_; }
  // Each skinning path's smoothed cost, from the frames drawn by it (the panel's rows).
  const PathTiming& gpu_timing() const { return gpu_timing_; }
  const PathTiming& cpu_timing() const { return cpu_timing_; }
  // The last render()'s skinning and its upload (all views), in seconds: the
  // frame breakdown's skinning part (frame_probe.hpp).
  double skinning_seconds_last_render() const { return skinning_seconds_last_render_; }

  // ---- What is drawn ----
  // The panel's toggles and the command line's (view_settings.hpp): read by every
  // render(); turn the split view on and off with set_split, which re-frames.
  ViewSettings& settings() { return settings_; }
  const ViewSettings& settings() const { return settings_; }
  // Turns the split view on or off and frames the model for the view's new
  // aspect (the home view too); `aspect` is the framebuffer's.
  void set_split(bool on, float aspect);
  // The aspect a view has in a framebuffer of `aspect`: when split, half as wide
  // as the part right of the panel.
  float view_aspect(float aspect) const { return settings_.split ? 0.5f * aspect * (1.0f - split_left()) : aspect; }
  // The fraction of the width left of the split view: the panel's, when it shows.
  float split_left() const { return settings_.show_panel ? panel_cover_ : 0.0f; }

  // ---- The window ----
  // The window's size in window units (0 x 0: unknown, then the framing uses
  // panel_cover() alone) and the part of its width the panel hides: the home view
  // frames the model in the rest, beside the panel.
  glm::vec2 window_units() const { return window_units_; }
  float panel_cover() const { return panel_cover_; }
  // Once a frame (ui/main.cpp): the window's size, and the panel's share of it from the layout.
  void place_in_window(glm::vec2 units);
  // The panel's share without a window (tests).
  void set_panel_cover(float cover) { panel_cover_ = cover; }
  // Where the windows dock (layout.hpp): which are open, and their rectangles.
  LayoutInput layout_input() const;
  Layout layout() const { return dock_windows(layout_input()); }
  // Where the inspector opens (layout.hpp): chosen when something is selected (a
  // click at window point `at`, --select), where it hides least of the model as the
  // view shows it then (inspector_placement.hpp); it stays there while open.
  void place_inspector(std::optional<glm::vec2> at);
  InspectorDock inspector_dock() const { return inspector_dock_; }
  // The inspector's size as drawn last (the UI's, each frame), kept per kind of
  // selection: the next placement of a joint or a vertex uses it.
  void set_inspector_size(glm::vec2 size);
  // The part of a view (normalized device coordinates) that framings keep the model
  // in: the free area of layout(), or, in split view, its height over each half.
  gpu::ViewRegion framing_region() const;

  // ---- The camera ----
  // The orbit camera every view draws with; input orbits, pans and zooms it.
  gpu::OrbitCamera& camera() { return camera_; }
  const gpu::OrbitCamera& camera() const { return camera_; }
  void frame_model(float aspect);  // F: from the current direction
  void reset_camera();             // R
  // Keys 1 / 3 / 7 / 5 and the view buttons: the model framed from `direction`.
  void look_from(const gpu::ViewDirection& direction, float aspect);

  // ---- The animation ----
  // The current model's player (null without a model) and the pose update() evaluated.
  Player* player() { return player_ ? &*player_ : nullptr; }
  const Pose& pose() const { return pose_; }
  // The transition for a change of clip, the automatic blink and the eyelids
  // held shut (animation_controls.hpp): update() reads them.
  AnimationChoices& animation() { return animation_; }
  const AnimationChoices& animation() const { return animation_; }
  // A timeline script takes over the pose from the player (script_playback.hpp),
  // on the current model until another is selected. Throws Error naming the line
  // of a clip the model lacks or a blink it cannot do.
  void play_script(TimelineScript script);
  // Hands the script's player (clip, time, fade, speed, loop mode) to the panel's.
  void stop_script();
  ScriptPlayback* script() { return script_.get(); }
  // B: starts a blink (an additive layer on the player) when the model has
  // eyelids; false, with blink_unavailable() saying why, when it has none.
  bool blink();
  bool can_blink() const { return player_ && !blink_rig_.empty(); }
  const std::string& blink_unavailable() const { return blink_rig_.why_empty; }
  const BlinkRig& blink_rig() const { return blink_rig_; }

  // ---- The selection and the lesson ----
  // The clicked joint or vertex (picking.hpp), shown by the inspector.
  Selection& selection() { return selection_; }
  const Selection& selection() const { return selection_; }
  // The lesson's current step (lesson.hpp), -1 outside the lesson, and what the
  // step had to change (another model), or empty.
  int lesson_step() const { return lesson_step_; }
  const std::string& lesson_note() const { return lesson_note_; }
  void set_lesson_step(int step, std::string note);
  // Leaves the lesson, keeping the step it was at: lesson_left_at(), where the
  // lesson resumes (-1 while it has never been left).
  void leave_lesson() {
    if (lesson_step_ >= 0) lesson_left_at_ = lesson_step_;
    lesson_step_ = -1;
  }
  int lesson_left_at() const { return lesson_left_at_; }

  // ---- The lab (skinlab --lab DIR) ----
  // Starts the lab mode on `dir` (lab_session.hpp): the views of the model shown
  // (the cylinder, or a loaded model such as the course's cat) then draw the
  // student's pipeline (and, split, the reference's beside it).
  void start_lab(std::string dir, lab_host::LabBuildSettings settings);
  LabSession* lab() { return lab_.get(); }
  const LabSession* lab() const { return lab_.get(); }
  // Once a frame: the lab's scene asked again when the model shown or its clip
  // changed (the cylinder's, or the model's: lab_model_request), its answers; a
  // new cylinder scene replaces the cylinder's model, keeping the camera, the
  // clip, the frame and the playback; the time shown is asked.
  void poll_lab(float aspect);
  // The milliseconds since the animation's start that the lab is asked for (the
  // player's frame times the scene's key_ms: one key a second for the cylinder),
  // or -1 without a player.
  int lab_elapsed_ms() const;
  // Why the lab cannot run on the model shown (no skeleton, no clip, scaled
  // joints), or "": the model is then drawn as without --lab.
  const std::string& lab_refusal() const { return lab_refusal_; }
  // Whether the view drawing the student's (or the reference's) side has a lab
  // answer to draw this frame.
  bool lab_drawable() const;
  // Whether the lab's last scene is the model shown's (not one left from before a switch).
  bool lab_scene_current() const;
  // The student's skinning.vert on this context (Q28): whether the GPU path draws
  // with it, and its last error (the last good program drawing on), or "".
  bool lab_shader_in_use() const { return lab_program_.has_value(); }
  const std::string& lab_shader_error() const { return lab_shader_error_; }

  // ---- The weights ----
  // The current model's computed weight sets (weight_set.hpp), computed when a view
  // first shows one (settings().weights, or a weights split's pair), on a worker past
  // 20k vertices (weights_precompute.hpp); each then drawn from a copy of the model
  // with those weights, uploaded once and kept while the model is current. Until
  // then the view draws the model's own weights in their place.
  WeightsPrecompute& weights_precompute() { return weights_precompute_; }
  const WeightsPrecompute& weights_precompute() const { return weights_precompute_; }
  // Whether the current model's `set` is there to draw (its own always is).
  bool weights_drawable(WeightSet set) const;
  // What the views draw with: view_halves(settings()) with what is not there yet
  // drawn in its place (cor: the method shown before; computed weights: the own).
  ViewHalves drawn_halves() const;

  // ---- The methods compared ----
  // The panel's "methods compared" numbers (method_comparison.hpp).
  MethodComparison& comparison() { return comparison_; }
  // The current model's centres of rotation, computed on a worker thread when cor
  // is first on screen (centres_precompute.hpp); until then cor_drawable() is
  // false and views() draws the method shown before in place of cor.
  CentresPrecompute& centres_precompute() { return centres_precompute_; }
  const CentresPrecompute& centres_precompute() const { return centres_precompute_; }
  bool cor_drawable() const { return cor_drawable_; }

 private:
  std::vector<std::unique_ptr<ModelSlot>> slots_;  // owned one by one: addresses never move
  ViewSettings settings_;
  gpu::OrbitCamera camera_;
  AnimationChoices animation_;
  Selection selection_;
  int lesson_step_ = -1, lesson_left_at_ = -1;
  std::string lesson_note_;
  CylinderParams cylinder_params_;
  std::string cylinder_error_;
  BackgroundLoading background_loading_ = BackgroundLoading::imports;
  glm::vec2 window_units_{0.0f};
  float panel_cover_ = 0.0f;
  InspectorDock inspector_dock_;
  std::optional<glm::vec2> inspector_at_;       // the selection's window point when it was placed
  std::array<glm::vec2, 3> inspector_sizes_{};  // by Selection::Kind; 0 x 0 until drawn
  PathTiming gpu_timing_, cpu_timing_;
  double skinning_seconds_last_render_ = 0.0;
  MethodComparison comparison_;
  CentresPrecompute centres_precompute_;
  WeightsPrecompute weights_precompute_;  // before loading_: a load's hook computes into its cache
  std::unique_ptr<gpu::Renderer> renderer_;
  std::unique_ptr<BackgroundLoad> loading_;
  std::vector<std::unique_ptr<BackgroundLoad>> cancelled_loads_;  // dropped once their workers finish
  std::optional<ModelTextures> loaded_textures_;                  // a finished load's, for the select() that uploads it
  std::optional<gpu::RenderModel> render_model_;                  // the slot's model, with its own weights
  ModelTextures textures_;  // render_model_'s, decoded: the weighted copies' uploads
  struct WeightedModel {    // the current model with one computed weight set
    std::unique_ptr<Model> model;
    std::optional<gpu::RenderModel> render;
    bool failed = false;  // its upload threw (said on stderr once)
  };
  std::array<WeightedModel, std::size(kWeightMethods)> weighted_;  // by method
  const gpu::RenderModel* drawn_render_model(WeightSet set) const;
  gpu::RenderModel* drawn_render_model(WeightSet set);
  void update_weights();  // render()'s: the weighted copies the views need, and the lines printed
  gpu::Ground ground_;
  std::optional<Player> player_;
  BlinkRig blink_rig_;
  std::unique_ptr<ScriptPlayback> script_;
  std::string draw_refusal_;
  void draw_view(const gpu::FrameSettings& frame, gpu::RenderModel* model, int lab_side);
  // Reselects current slot `index` after `replace` changed its model: the camera,
  // clip, frame and playback stay (a live edit: the cylinder's sliders, the lab's code).
  void replace_current_model(int index, float aspect, const std::function<void(ModelSlot&)>& replace);
  std::unique_ptr<LabSession> lab_;
  int lab_scene_shown_ = 0, lab_pose_shown_ = 0;
  // What the lab's scene was last asked for: the slot shown, its clip, and the
  // selection (select() counts them: a model put in place again is asked again).
  int lab_asked_slot_ = -1, lab_asked_clip_ = -1;
  std::uint64_t lab_asked_selection_ = 0, selections_ = 0;
  bool lab_scene_stale_ = true;  // the cylinder changed: ask again
  std::string lab_refusal_;
  int lab_program_joints_ = 0;  // the MAX_JOINTS lab_program_ was built with
  void want_lab_scene();
  // Each side's pose for the skeleton overlay and its normals, from the last answer.
  struct LabSide {
    Pose pose;
    std::vector<glm::vec3> normals;
  };
  std::array<LabSide, 2> lab_sides_;                 // [0] the student's, [1] the reference's
  std::optional<gpu::RenderModel> lab_error_model_;  // the model again, its weights the errors' colours
  SkinWeights lab_heat_;
  // The model again, its weights' first three slots the student's weight_colour of
  // each vertex (Q25; Colouring::given): the weights view of the student's half.
  std::optional<gpu::RenderModel> lab_colour_model_;
  // The GPU path's: the student's program, the student's mesh and weights, the
  // positions and normals its transform feedback read back for the last pose.
  std::optional<gpu::ShaderProgram> lab_program_;
  std::string lab_shader_error_;
  std::optional<gpu::MeshBuffers> lab_student_buffers_;
  gpu::FeedbackBuffers lab_feedback_;
  std::vector<glm::vec3> lab_gpu_positions_, lab_gpu_normals_;
  std::vector<glm::mat4> lab_matrices_;
  bool lab_gpu_drawn_ = false;     // lab_gpu_* hold the last pose's
  bool lab_bones_differ_ = false;  // the student's extract_bones is not the reference's (beyond rounding)
  void take_lab_shader();
  void take_lab_scene(float aspect);
  void take_lab_pose();
  void update_centres();  // render()'s: cor_drawable_, and the line printed when the centres are ready
  SkinningMethod drawn(SkinningMethod method) const {
    return skinning_method_info(method).needs.centres && !cor_drawable_ ? method_before_cor_ : method;
  }
  bool cor_drawable_ = true;
  SkinningMethod method_before_cor_ = SkinningMethod::linear_blend;
  Pose pose_;
  gpu::OrbitCamera home_;
  gpu::OrbitCamera home_view(float aspect) const;
  int current_ = -1;
};

}  // namespace skinlab::viewer
