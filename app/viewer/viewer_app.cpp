#include "app/viewer/viewer_app.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <utility>

#include "app/viewer/inspector_placement.hpp"
#include "app/viewer/script_output.hpp"
#include "core/error.hpp"
#include "core/io/image_file.hpp"
#include "core/model/model_textures.hpp"
#include "lab/host/lab_shader.hpp"
#include "lab/reference/lab_types.hpp"

namespace skinlab::viewer {

namespace {

// Moves a smoothed figure towards a new sample (the first sample replaces it).
void smooth(double& value, double sample) {
  if (sample < 0.0) return;
  value = value < 0.0 ? sample : 0.9 * value + 0.1 * sample;
}

}  // namespace

ViewerApp::ViewerApp(std::vector<ModelSlot> slots, const ViewSettings& v,
                     std::shared_ptr<const WeightsCache> weights_cache)
    : settings_(v),
      centres_precompute_(v.cor_sigma),
      weights_precompute_(std::move(weights_cache)),
      renderer_(std::make_unique<gpu::Renderer>()) {
  for (ModelSlot& slot : slots) {
    if (slot.is_cylinder()) cylinder_params_ = slot.request.cylinder;
    add_slot(std::move(slot));
  }
}

int ViewerApp::add_slot(ModelSlot slot) {
  if (const auto method = settings_.weights.method; method && !slot.is_cylinder() && !slot.request.weights)
    slot.request.weights = own_weights_or(*method, weights_precompute_.cache());
  slots_.push_back(std::make_unique<ModelSlot>(std::move(slot)));
  return slot_count() - 1;
}

std::unique_ptr<ModelSlot> ViewerApp::remove_slot(int index) {
  if (index < 0 || index >= slot_count()) return nullptr;
  if (loading_ && loading_->slot() == slots_[static_cast<std::size_t>(index)].get()) cancel_loading();
  if (index == current_) {
    select(-1, 1.0f);  // lets go of the model before its slot goes
  } else if (index < current_) {
    --current_;
  }
  std::unique_ptr<ModelSlot> removed = std::move(slots_[static_cast<std::size_t>(index)]);
  slots_.erase(slots_.begin() + index);
  return removed;
}

int ViewerApp::insert_slot(int index, std::unique_ptr<ModelSlot> slot) {
  index = std::clamp(index, 0, slot_count());
  slots_.insert(slots_.begin() + index, std::move(slot));
  if (current_ >= index) ++current_;
  return index;
}

ViewerApp::~ViewerApp() {
  weighted_ = {};  // before the renderer, while the context is current
  render_model_.reset();
  loading_.reset();  // cancels, and waits for the workers before the slots go
  cancelled_loads_.clear();
}

const Model* ViewerApp::model() const {
  const gpu::RenderModel* rm = render_model();
  return rm ? &rm->model() : nullptr;
}

const gpu::RenderModel* ViewerApp::render_model() const { return drawn_render_model(drawn_halves().halves[0].weights); }

gpu::RenderModel* ViewerApp::render_model() { return drawn_render_model(drawn_halves().halves[0].weights); }

const gpu::RenderModel* ViewerApp::drawn_render_model(WeightSet set) const {
  if (!render_model_) return nullptr;
  if (set.own()) return &*render_model_;
  const WeightedModel& w = weighted_[weight_set_index(set) - 1];
  return w.render ? &*w.render : &*render_model_;
}

gpu::RenderModel* ViewerApp::drawn_render_model(WeightSet set) {
  return const_cast<gpu::RenderModel*>(std::as_const(*this).drawn_render_model(set));
}

bool ViewerApp::weights_drawable(WeightSet set) const {
  return set.own() || weighted_[weight_set_index(set) - 1].render.has_value();
}

ViewHalves ViewerApp::drawn_halves() const {
  ViewHalves v = view_halves(settings_);
  for (ViewHalf& h : v.halves) {
    h.method = drawn(h.method);
    if (!weights_drawable(h.weights)) h.weights = {};
  }
  return v;
}

void ViewerApp::load_slot(int index) {
  if (index >= 0 && index < slot_count()) load_if_untried(*slots_[static_cast<std::size_t>(index)]);
}

void ViewerApp::select(int index, float aspect) {
  if (index < -1 || index >= slot_count()) return;
  // A model shown now supersedes the load under way (poll_loading lets go of a
  // finished one before it selects its slot).
  cancel_loading();
  // Keep the playback choices across models; the clip and time start over.
  const bool playing = player_ ? player_->playing() : true;
  const double speed = player_ ? player_->speed() : 1.0;
  const LoopMode mode = player_ ? player_->loop_mode() : LoopMode::loop;
  script_.reset();  // bound to the old slot's model, as the player is
  animation_.auto_blink.next = -1.0;
  player_.reset();
  weighted_ = {};
  render_model_.reset();  // both refer to the old slot's model
  blink_rig_ = BlinkRig{};
  blink_rig_.why_empty = "no model";
  lab_error_model_.reset();  // the lab's copies of the old model: its next scene makes them again
  lab_colour_model_.reset();
  lab_student_buffers_.reset();
  lab_gpu_drawn_ = false;
  ++selections_;
  current_ = index;
  if (index < 0) return;
  ModelSlot& slot = *slots_[static_cast<std::size_t>(index)];
  load_if_untried(slot);
  if (!slot.model) return;
  try {
    // A background load decoded the textures already.
    ModelTextures textures = loaded_textures_ ? std::move(*loaded_textures_) : load_model_textures(*slot.model);
    loaded_textures_.reset();
    render_model_ = renderer_->upload(*slot.model, textures, centres_precompute_.source());
    textures_ = std::move(textures);  // kept for the copies with computed weights
  } catch (const std::exception& e) {
    slot.error = e.what();
    slot.model.reset();
    return;
  }
  const Model& m = *slot.model;
  pose_.resize(m.joint_count());
  player_.emplace(m);
  player_->set_playing(playing);
  player_->set_speed(speed);
  player_->set_loop_mode(mode);
  blink_rig_ = make_blink_rig(m);
  settings_.display.heat_joint = std::clamp(settings_.display.heat_joint, 0, std::max(0, m.joint_count() - 1));
  ground_ = gpu::ground_under(render_model_->motion_bounds());
  // The renderer's own framing (as skinlab-cli render frames it): a three-quarter view.
  home_ = home_view(aspect);
  camera_ = home_;
  update(0.0);
}

bool ViewerApp::reads_in_background(int index) const {
  if (index < 0 || index >= slot_count()) return false;
  return reads_in_background(*slots_[static_cast<std::size_t>(index)], background_loading_);
}

bool ViewerApp::reads_in_background(const ModelSlot& slot, BackgroundLoading loading) {
  if (slot.tried) return false;
  switch (loading) {
    case BackgroundLoading::none: return false;
    case BackgroundLoading::imports: return is_assimp_file(slot.request.model);
    case BackgroundLoading::all: return true;
  }
  return false;
}

void ViewerApp::select_in_background(int index, float aspect) {
  if (index < 0 || index >= slot_count()) return;
  const ModelSlot& slot = *slots_[static_cast<std::size_t>(index)];
  if (loading_ && loading_->slot() == &slot) return;  // under way already
  cancel_loading();
  if (!reads_in_background(index)) {
    select(index, aspect);
    return;
  }
  loading_ = std::make_unique<BackgroundLoad>(slot);
  report_loading(slot.request.model);
}

void ViewerApp::cancel_loading() {
  if (!loading_) return;
  loading_->cancel();
  report_cancelled_loading(loading_->path());
  cancelled_loads_.push_back(std::move(loading_));
}

std::size_t ViewerApp::cancelled_loads_running() const {
  return static_cast<std::size_t>(
      std::count_if(cancelled_loads_.begin(), cancelled_loads_.end(),
                    [](const std::unique_ptr<BackgroundLoad>& l) { return !l->finished(); }));
}

void ViewerApp::poll_loading(float aspect) {
  std::erase_if(cancelled_loads_, [](const std::unique_ptr<BackgroundLoad>& l) { return l->finished(); });
  if (!loading_ || !loading_->finished()) return;
  const ModelSlot* target = loading_->slot();
  BackgroundLoad::Result result = loading_->take();
  loading_.reset();
  int index = -1;
  for (int i = 0; i < slot_count(); ++i)
    if (slots_[static_cast<std::size_t>(i)].get() == target) index = i;
  if (index < 0) return;  // the slot went meanwhile
  ModelSlot& slot = *slots_[static_cast<std::size_t>(index)];
  slot.model = std::move(result.slot.model);
  slot.error = std::move(result.slot.error);
  slot.tried = true;
  if (!slot.model) {  // the panel lists the error; the current model stays
    std::fprintf(stderr, "skinlab: %s\n", slot.error.c_str());
    for (int next = index + 1; current_ < 0 && next < slot_count(); ++next)
      if (!slots_[static_cast<std::size_t>(next)]->tried)
        return select_in_background(next, aspect);  // the start-up: the first model that loads
    return;
  }
  loaded_textures_ = std::move(result.textures);
  select(index, aspect);
  report_loaded(slot.request.model);
}

void ViewerApp::rebuild_cylinder(const CylinderParams& params, float aspect) {
  cylinder_params_ = params;
  cylinder_error_.clear();
  if (const auto why = validate(cylinder_params_)) {
    cylinder_error_ = *why;
    return;
  }
  for (int i = 0; i < slot_count(); ++i) {
    ModelSlot& slot = *slots_[static_cast<std::size_t>(i)];
    if (!slot.is_cylinder()) continue;
    slot.request.cylinder = cylinder_params_;
    if (i != current_) {
      slot.model.reset();
      slot.tried = false;  // built when shown
      continue;
    }
    replace_current_model(i, aspect, [](ModelSlot& s) { load(s); });
  }
  lab_scene_stale_ = true;
}

void ViewerApp::replace_current_model(int index, float aspect, const std::function<void(ModelSlot&)>& replace) {
  ModelSlot& slot = *slots_[static_cast<std::size_t>(index)];
  // A live edit keeps the user's view and place in the clip.
  const gpu::OrbitCamera kept = camera_;
  const bool playing = player_ && player_->playing();
  const double speed = player_ ? player_->speed() : 1.0;
  const LoopMode mode = player_ ? player_->loop_mode() : LoopMode::loop;
  const double frame = player_ ? player_->frame() : 0.0;
  const int clip = player_ ? player_->clip() : 0;
  player_.reset();
  render_model_.reset();  // both refer to the model about to be replaced
  lab_error_model_.reset();
  lab_colour_model_.reset();
  replace(slot);
  select(index, aspect);
  camera_ = kept;
  if (player_) {
    player_->set_speed(speed);
    player_->set_loop_mode(mode);
    if (clip >= 0 && clip < static_cast<int>(slot.model->clips.size())) player_->play(clip);
    player_->seek_frame(frame);
    player_->set_playing(playing);
    update(0.0);
  }
}

void ViewerApp::update(double seconds) {
  if (!player_) return;
  if (script_) script_->advance(seconds);
  else advance_with_auto_blink(*player_, animation_.auto_blink, blink_rig_, seconds);
  if (settings_.bind_pose) {
    evaluate_bind_pose(player_->model(), pose_);
  } else if (script_) {
    script_->evaluate(pose_);
    if (animation_.held_blink > 0.0f && can_blink()) {
      apply_blink(blink_rig_, animation_.held_blink, pose_.local);
      finish_pose(player_->model(), pose_);
    }
  } else if (animation_.held_blink > 0.0f && can_blink()) {
    player_->evaluate_local(pose_.local);
    apply_blink(blink_rig_, animation_.held_blink, pose_.local);
    finish_pose(player_->model(), pose_);
  } else {
    player_->evaluate(pose_);
  }
}

std::array<gpu::FrameSettings, 2> ViewerApp::views(glm::ivec2 size, int& count) const {
  gpu::FrameSettings frame;
  frame.camera = camera_;
  frame.size = size;
  frame.display = settings_.display;
  const ViewHalves halves = drawn_halves();
  frame.display.method = halves.halves[0].method;
  frame.ground = ground_;
  if (!render_model_) frame.display.ground = false;
  if (!settings_.split || size.x < 2) {
    count = 1;
    if (lab_ && settings_.lab_error_view && halves.halves[0].lab_side == 0) {
      frame.display.colouring = gpu::Colouring::heatmap;
      frame.display.heat_joint = 0;
    }
    return {frame, frame};
  }
  const int left = std::clamp(static_cast<int>(std::lround(split_left() * static_cast<float>(size.x))), 0, size.x - 2);
  frame.origin.x = left;
  frame.size.x = size.x - left;
  count = 2;
  std::array<gpu::FrameSettings, 2> split = gpu::split_view(frame, halves.halves[0].method, halves.halves[1].method);
  if (lab_ && settings_.lab_error_view && halves.halves[0].lab_side == 0) {
    split[0].display.colouring = gpu::Colouring::heatmap;
    split[0].display.heat_joint = 0;
  }
  return split;
}

void ViewerApp::update_weights() {
  weights_precompute_.poll();
  if (render_model_) {
    const Model& own = render_model_->model();  // the slot's
    const ViewHalves wanted = view_halves(settings_);
    for (int i = 0; i < wanted.count; ++i) {
      const WeightSet set = wanted.halves[static_cast<std::size_t>(i)].weights;
      if (set.own()) continue;
      WeightedModel& w = weighted_[weight_set_index(set) - 1];
      if (w.render || w.failed) continue;
      const auto computed = weights_precompute_.ready(own, *set.method, slot(current_).request.model);
      if (!computed) continue;
      w.model = std::make_unique<Model>(own);
      w.model->weights = computed->weights;
      try {
        w.render = renderer_->upload(*w.model, textures_, centres_precompute_.source());
      } catch (const std::exception& e) {
        w.failed = true;
        std::fprintf(stderr, "skinlab: %s: %s weights: %s\n", own.name.c_str(), weight_set_name(set), e.what());
      }
    }
  }
  while (const auto e = weights_precompute_.take_event()) {
    const char* method = weight_method_name(e->method);
    if (e->kind == WeightsPrecompute::Event::Kind::computing) report_computing_weights(method, e->label);
    else if (e->kind == WeightsPrecompute::Event::Kind::progress)
      report_weights_progress(method, e->percent, weights_phase_name(e->phase), e->label);
    else if (e->kind == WeightsPrecompute::Event::Kind::ready) report_weights_ready(method, e->label);
    else std::fprintf(stderr, "skinlab: %s: %s\n", e->label.c_str(), e->error.c_str());
  }
}

void ViewerApp::update_centres() {
  const auto needs_centres = [](SkinningMethod m) { return skinning_method_info(m).needs.centres; };
  const bool methods_split = settings_.split && settings_.split_differs == SplitSetting::method;
  if (!methods_split && !needs_centres(settings_.display.method)) method_before_cor_ = settings_.display.method;
  // Each model a view draws by cor needs its centres (in a weights split, each copy
  // its own); a pose whose rotations cannot be blended is refused by cor whatever its centres.
  bool ready = true;
  if (render_model_ && pose_.dual_quaternions_valid) {
    const ViewHalves wanted = view_halves(settings_);
    const ViewHalves drawn_weights = drawn_halves();
    for (int i = 0; i < wanted.count; ++i) {
      const auto half = static_cast<std::size_t>(i);
      if (!needs_centres(wanted.halves[half].method)) continue;
      const Model& m = drawn_render_model(drawn_weights.halves[half].weights)->model();
      ready = centres_precompute_.ready(m, slot(current_).request.model) && ready;
    }
  }
  cor_drawable_ = ready;
  if (const auto label = centres_precompute_.take_finished()) report_centres_ready(*label);
}

void ViewerApp::render(glm::ivec2 size) {
  draw_refusal_.clear();  // keeps its capacity
  skinning_seconds_last_render_ = 0.0;
  update_weights();
  update_centres();
  int count = 0;
  const std::array<gpu::FrameSettings, 2> shown = views(size, count);
  const ViewHalves halves = drawn_halves();
  // The strip under the panel, left of the split view: background only.
  if (shown[0].origin.x > 0) renderer_->clear({0, 0}, {shown[0].origin.x, size.y}, shown[0].background);
  for (int i = 0; i < count; ++i) {
    const auto view = static_cast<std::size_t>(i);
    draw_view(shown[view], drawn_render_model(halves.halves[view].weights), lab_ ? halves.halves[view].lab_side : -1);
  }
}

void ViewerApp::draw_view(const gpu::FrameSettings& frame, gpu::RenderModel* model, int lab_side) {
  const bool lab_view = lab_side >= 0 && render_model_ && lab_drawable();
  // Where the student's bones (their extract_bones, Q11) are not the reference's,
  // the student's half draws theirs in place of the skeleton of its frames, and the
  // reference's half draws them over its own.
  const bool own_bones = lab_view && frame.display.skeleton && lab_bones_differ_;
  gpu::FrameSettings shown = frame;
  if (own_bones && lab_side == 0) shown.display.skeleton = false;
  // The student's weights view: the colours of their weight_colour (Q25).
  const bool own_colours = lab_view && lab_side == 0 && frame.display.colouring == gpu::Colouring::weights &&
                           lab_colour_model_ && !settings_.lab_error_view;
  if (own_colours) shown.display.colouring = gpu::Colouring::given;
  renderer_->begin_frame(shown);
  if (lab_view) {
    const LabSide& side = lab_sides_[static_cast<std::size_t>(lab_side)];
    const lab_host::LabPose& answer = *lab_->pose();
    // The student's half on the GPU path: what the student's shader computed, when there is one.
    const bool gpu_path = lab_side == 0 && lab_gpu_drawn_ && frame.display.skinning == gpu::Skinning::gpu;
    const std::vector<glm::vec3>& positions = gpu_path        ? lab_gpu_positions_
                                              : lab_side == 0 ? answer.student.positions
                                                              : answer.reference.positions;
    const std::vector<glm::vec3>& normals = gpu_path ? lab_gpu_normals_ : side.normals;
    const bool error_view = lab_side == 0 && settings_.lab_error_view && lab_error_model_;
    gpu::RenderModel& drawn = error_view ? *lab_error_model_ : own_colours ? *lab_colour_model_ : *render_model_;
    renderer_->draw_model_deformed(drawn, side.pose, positions, normals);
    if (own_bones) renderer_->draw_bones(*render_model_, answer.student.bones);
    renderer_->end_frame();
    return;
  }
  // A method that cannot draw this model leaves its view empty and says why.
  const auto refused =
      model ? gpu::Renderer::skinning_refusal(*model, pose_, frame.display.skinning, frame.display.method)
            : std::nullopt;
  if (refused && draw_refusal_.empty()) draw_refusal_ = *refused;
  if (model && !refused) {
    renderer_->draw_model(*model, pose_);
    const gpu::FrameTimings& t = renderer_->timings();
    skinning_seconds_last_render_ += 1e-3 * (t.cpu_skinning_ms + t.upload_ms);
    PathTiming& path = frame.display.skinning == gpu::Skinning::gpu ? gpu_timing_ : cpu_timing_;
    smooth(path.cpu_ms, t.cpu_skinning_ms + t.upload_ms + t.submit_ms);
    smooth(path.gpu_ms, t.gpu_ms);
  }
  renderer_->end_frame();
}

void ViewerApp::start_lab(std::string dir, lab_host::LabBuildSettings settings) {
  lab_ = std::make_unique<LabSession>(std::move(dir), std::move(settings));
  want_lab_scene();
}

void ViewerApp::want_lab_scene() {
  const int clip = player_ ? player_->clip() : -1;
  if (!lab_scene_stale_ && lab_asked_slot_ == current_ && lab_asked_clip_ == clip &&
      lab_asked_selection_ == selections_)
    return;
  lab_scene_stale_ = false;
  lab_asked_slot_ = current_;
  lab_asked_clip_ = clip;
  lab_asked_selection_ = selections_;
  lab_refusal_.clear();
  if (current_ < 0) {
    lab_->forget_scene();
    return;
  }
  if (slots_[static_cast<std::size_t>(current_)]->is_cylinder()) {
    lab_->want_scene(lab_scene_request(cylinder_params_));
    return;
  }
  const ModelSlot& slot = *slots_[static_cast<std::size_t>(current_)];
  LabModelRequest r;
  if (render_model_) r = lab_model_request(render_model_->model(), clip);
  else if (!slot.tried || loading_) return;  // still loading: its select() asks again
  else r.refusal = lab_refusal_text(slot.label, "it did not load");
  if (r.request) {
    lab_->want_scene(std::move(*r.request));
  } else {
    lab_refusal_ = std::move(r.refusal);
    lab_->forget_scene();
    std::fprintf(stderr, "skinlab: %s\n", lab_refusal_.c_str());
  }
}

int ViewerApp::lab_elapsed_ms() const {
  if (!player_) return -1;
  const double frame = settings_.bind_pose ? 0.0 : player_->frame();
  const int key_ms = lab_->scene() ? lab_->scene()->key_ms : lab_host::kLabKeyMilliseconds;
  return static_cast<int>(std::lround(std::max(0.0, frame) * key_ms));
}

bool ViewerApp::lab_scene_current() const {
  if (!lab_ || !lab_->scene() || current_ < 0) return false;
  // The latest scene asked; or, while a new cylinder's is computed, the last one (its
  // answers stay on screen as the sliders move). Never another model's.
  const bool cylinder = slots_[static_cast<std::size_t>(current_)]->is_cylinder();
  return lab_->scene()->serial == lab_->scene_serial() || (cylinder && !lab_->scene()->from_model);
}

bool ViewerApp::lab_drawable() const {
  if (!lab_ || !lab_->pose() || !render_model_ || lab_pose_shown_ != lab_->pose_count() || !lab_scene_current())
    return false;
  const std::size_t n = render_model_->model().mesh.vertex_count();
  const lab_host::LabPose& p = *lab_->pose();
  const auto joints = static_cast<std::size_t>(render_model_->joint_count());
  return p.student.positions.size() == n && p.reference.positions.size() == n && p.student.global.size() == joints &&
         p.reference.global.size() == joints;
}

void ViewerApp::poll_lab(float aspect) {
  if (!lab_) return;
  want_lab_scene();
  lab_->poll();
  if (lab_->scene() && lab_->scene_count() != lab_scene_shown_) take_lab_scene(aspect);
  take_lab_shader();
  const bool gpu_wanted = lab_program_ && settings_.display.skinning == gpu::Skinning::gpu && !lab_gpu_drawn_;
  if (lab_->pose() && (lab_->pose_count() != lab_pose_shown_ || (gpu_wanted && lab_drawable()))) take_lab_pose();
  if (const int ms = lab_elapsed_ms(); ms >= 0 && lab_refusal_.empty()) lab_->want_pose(ms, settings_.bind_pose);
}

void ViewerApp::take_lab_scene(float aspect) {
  lab_scene_shown_ = lab_->scene_count();
  const lab_host::LabScene& scene = *lab_->scene();
  if (scene.from_model) {
    // The model shown stays as it is: the scene is made of it (want_lab_scene).
    if (!render_model_ || render_model_->model().mesh.vertex_count() != scene.student.mesh.positions.size()) return;
  } else {
    int index = -1;
    for (int i = 0; i < slot_count(); ++i)
      if (slots_[static_cast<std::size_t>(i)]->is_cylinder()) index = i;
    if (index < 0) return;
    ModelSlot& slot = *slots_[static_cast<std::size_t>(index)];
    Model model = lab_scene_model(scene, cylinder_params_);
    if (const auto why = validate(model)) {
      std::fprintf(stderr, "skinlab: the lab's scene: %s\n", why->c_str());
      return;
    }
    const auto put = [&model](ModelSlot& s) {
      s.model = std::move(model);
      s.error.clear();
      s.tried = true;
    };
    if (index != current_) {
      put(slot);  // shown when selected (which asks for its scene again)
      return;
    }
    replace_current_model(index, aspect, put);
    lab_asked_selection_ = selections_;  // the scene's own model put in place: not to be asked again
  }
  lab_sides_ = {};
  lab_gpu_drawn_ = false;
  lab_student_buffers_.reset();
  if (render_model_) {
    Mesh mesh = lab_reference::to_core(scene.student.mesh);
    mesh.normals = compute_vertex_normals(mesh.positions, mesh.indices);
    try {
      lab_student_buffers_.emplace(mesh, lab_reference::to_core(scene.student.mesh.weights));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "skinlab: the lab's mesh for the GPU path: %s\n", e.what());
    }
    lab_error_model_ = renderer_->upload(render_model_->model(), ModelTextures{});
    lab_heat_.resize(render_model_->model().mesh.vertex_count());
    lab_colour_model_.reset();
    if (scene.student.colours.size() == render_model_->model().mesh.vertex_count()) {
      lab_colour_model_ = renderer_->upload(render_model_->model(), ModelTextures{});
      SkinWeights colours;
      colours.resize(scene.student.colours.size());
      for (std::size_t v = 0; v < scene.student.colours.size(); ++v)
        for (int c = 0; c < 3; ++c)
          colours.weights[v * kMaxInfluences + static_cast<std::size_t>(c)] = scene.student.colours[v][c];
      renderer_->replace_weights(*lab_colour_model_, colours);
    }
  }
}

void ViewerApp::take_lab_shader() {
  std::optional<LabSession::ShaderTrial> trial = lab_->take_shader_trial();
  if (!trial) return;
  if (!trial->ok) {
    lab_shader_error_ = trial->message;
    report_lab_shader_failed(lab_shader_error_);
    return;
  }
  const int joints = trial->joints;
  try {
    lab_program_ = lab_host::build_lab_shader(trial->text, trial->path, joints);
    lab_program_joints_ = joints;
    lab_shader_error_.clear();
    report_lab_shader_ready(trial->path);
    lab_pose_shown_ = -1;  // the last pose again, through it
  } catch (const std::exception& e) {
    lab_shader_error_ = e.what();
    report_lab_shader_failed(lab_shader_error_);
  }
}

void ViewerApp::take_lab_pose() {
  lab_pose_shown_ = lab_->pose_count();
  if (!lab_drawable()) return;
  const lab_host::LabPose& p = *lab_->pose();
  const Model& m = render_model_->model();
  for (int s = 0; s < 2; ++s) {
    const lab_host::LabPose::Side& answer = s == 0 ? p.student : p.reference;
    LabSide& side = lab_sides_[static_cast<std::size_t>(s)];
    if (side.pose.global.size() != static_cast<std::size_t>(m.joint_count())) side.pose.resize(m.joint_count());
    for (std::size_t j = 0; j < answer.global.size(); ++j)
      side.pose.global[j] = {answer.global[j].rotation, answer.global[j].translation};
    compute_vertex_normals(answer.positions, m.mesh.indices, side.normals);  // the sheet's fill_normal after skinning
  }
  lab_bones_differ_ = p.student.bones.size() != p.reference.bones.size();
  for (std::size_t b = 0; b < p.student.bones.size() && !lab_bones_differ_; ++b)
    lab_bones_differ_ = glm::length(p.student.bones[b] - p.reference.bones[b]) > lab_->rounding();
  // The GPU path: the student's skinning.vert over the student's mesh, with the student's S_j.
  lab_gpu_drawn_ = false;
  if (lab_program_ && lab_student_buffers_ && settings_.display.skinning == gpu::Skinning::gpu &&
      lab_student_buffers_->vertex_count() == p.student.positions.size() &&
      static_cast<std::size_t>(lab_program_joints_) == p.student.binded.size()) {
    lab_matrices_.assign(p.student.binded.size(), glm::mat4(1.0f));
    for (std::size_t j = 0; j < p.student.binded.size(); ++j)
      lab_matrices_[j] = to_mat4(lab_reference::to_core(p.student.binded[j]));
    if (!lab_matrices_.empty()) {
      lab_host::skin_with_lab_shader(*lab_program_, *lab_student_buffers_, lab_matrices_, lab_feedback_,
                                     lab_gpu_positions_, lab_gpu_normals_);
      lab_gpu_drawn_ = lab_gpu_positions_.size() == p.student.positions.size();
      // Normals from the positions, as the CPU path's (the sheet's fill_normal): the
      // halves then differ only where the positions do.
      if (lab_gpu_drawn_) compute_vertex_normals(lab_gpu_positions_, m.mesh.indices, lab_gpu_normals_);
    }
  }
  if (lab_error_model_ && lab_heat_.vertex_count() == lab_->errors().size()) {
    const float scale = lab_->error_scale();
    for (std::size_t v = 0; v < lab_->errors().size(); ++v)
      lab_heat_.weights[v * kMaxInfluences] = std::min(1.0f, lab_->errors()[v] / scale);
    renderer_->replace_weights(*lab_error_model_, lab_heat_);
  }
}

void ViewerApp::set_split(bool on, float aspect) {
  settings_.split = on;
  if (!render_model_) return;
  home_ = home_view(aspect);
  frame_model(aspect);  // from the direction the user looks, for the new width
}

void ViewerApp::play_script(TimelineScript script) {
  const Model* m = render_model_ ? &render_model_->model() : nullptr;  // the slot's, as the player's
  if (!m || !player_) throw Error(script.file + ": no model to play it on");
  script_ = std::make_unique<ScriptPlayback>(*m, std::move(script), blink_rig_);
  update(0.0);
}

void ViewerApp::stop_script() {
  if (!script_ || !player_) return;
  *player_ = script_->player();  // a copy: the same model, its buffers already sized
  script_.reset();
  animation_.auto_blink.next = -1.0;
  update(0.0);
}

void ViewerApp::frame_model(float aspect) {
  look_from({.yaw_degrees = camera_.yaw_degrees, .pitch_degrees = camera_.pitch_degrees}, aspect);
}

void ViewerApp::look_from(const gpu::ViewDirection& direction, float aspect) {
  if (!render_model_) return;
  const float fov = camera_.fov_y_degrees;
  camera_ = gpu::frame_points(render_model_->framing_points(), view_aspect(aspect), framing_region(), direction);
  camera_.fov_y_degrees = fov;
}

void ViewerApp::reset_camera() { camera_ = home_; }

LayoutInput ViewerApp::layout_input() const {
  return {.window = window_units_,
          .panel = settings_.show_panel,
          .timeline = player_.has_value(),
          .lesson = lesson_step_ >= 0,
          .inspector = selection_.kind != Selection::Kind::none,
          .inspector_dock = inspector_dock_,
          .inspector_size = inspector_sizes_[static_cast<std::size_t>(selection_.kind)]};
}

void ViewerApp::place_in_window(glm::vec2 units) {
  window_units_ = units;
  panel_cover_ = units.x > 0.0f ? layout().panel.size.x / units.x : 0.0f;
}

void ViewerApp::place_inspector(std::optional<glm::vec2> at) {
  inspector_at_ = at;
  LayoutInput in = layout_input();
  in.inspector = true;
  inspector_dock_ = choose_inspector_dock(in, model_footprint(*this), at);
}

void ViewerApp::set_inspector_size(glm::vec2 size) {
  if (selection_.kind == Selection::Kind::none) return;
  glm::vec2& kept = inspector_sizes_[static_cast<std::size_t>(selection_.kind)];
  const bool first = kept.x <= 0.0f || kept.y <= 0.0f;
  kept = size;
  // Placed at its largest before its first drawing (ImGui sizes a window in a
  // first frame it does not show): placed again at the size it took.
  if (first) place_inspector(inspector_at_);
}

void ViewerApp::set_lesson_step(int step, std::string note) {
  lesson_step_ = step;
  lesson_note_ = std::move(note);
}

gpu::ViewRegion ViewerApp::framing_region() const {
  if (window_units_.x <= 0.0f || window_units_.y <= 0.0f) {
    // No window size known (tests): the panel's share of the width alone.
    const float cover = settings_.split || !settings_.show_panel ? 0.0f : panel_cover_;
    return {.left = -1.0f + 2.0f * cover};
  }
  const Layout l = layout();
  const Rect window{{0.0f, 0.0f}, window_units_};
  gpu::ViewRegion r = region_of(l.free, window);
  if (settings_.split) r.left = -1.0f, r.right = 1.0f;  // each half spans its own width
  return r;
}

gpu::OrbitCamera ViewerApp::home_view(float aspect) const {
  return gpu::frame_points(render_model_->framing_points(), view_aspect(aspect), framing_region());
}

bool ViewerApp::blink() {
  if (!can_blink()) return false;
  // The layer copies the closed deltas into the player's own buffer: no allocation.
  player_->add_delta_layer(blink_rig_.closed, kBlinkSeconds, blink_layer_curve, nullptr);
  return true;
}

}  // namespace skinlab::viewer
