#pragma once
// The viewer's state between frames: the models to switch between, the one on
// the GPU, its pose, the playback, the camera and the display toggles. The
// window, ImGui and input live at the edge (main.cpp, panel.cpp, input.cpp);
// this is what they act on. Needs a current GL context.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/model_slots.hpp"
#include "app/viewer/camera_controls.hpp"
#include "app/viewer/playback.hpp"
#include "app/viewer/view_settings.hpp"
#include "core/blink.hpp"
#include "core/pose.hpp"
#include "gpu/renderer.hpp"

namespace skinlab::viewer {

// Smoothed per-frame cost of one skinning path, for the panel.
struct PathTiming {
  double cpu_ms = -1.0;  // skinning + upload + draw submission, on the CPU side
  double gpu_ms = -1.0;  // GPU time of the draw (timer query), -1 when unknown
};

class ViewerApp {
 public:
  ViewerApp(std::vector<ModelSlot> slots, const ViewSettings& settings);
  ~ViewerApp();

  // Makes slot `index` current: uploads it, sizes the pose, puts the camera on it.
  // A model that cannot be uploaded keeps its error in the slot.
  void select(int index, float aspect);
  // Rebuilds the cylinder slot from `cylinder_params` and re-uploads it when current.
  void rebuild_cylinder(float aspect);

  // Advances the player by `seconds` of wall time and evaluates the pose.
  void update(double seconds);
  // Draws the frame into the bound (window) framebuffer of `size` pixels.
  void render(glm::ivec2 size);

  void frame_model(float aspect);  // F
  void reset_camera();             // R

  // B: starts a blink (an additive layer on the player) when the model has
  // eyelids; false, with blink_unavailable() saying why, when it has none.
  bool blink();
  bool can_blink() const { return player_ && !blink_rig_.empty(); }
  // Eyelids held shut by this much (0 open, 1 closed), under any running blink.
  float held_blink = 0.0f;
  const std::string& blink_unavailable() const { return blink_rig_.why_empty; }

  // The current model, or null when its slot failed to load or upload.
  const Model* model() const;
  int current() const { return current_; }
  // The current model's player (null without a model).
  Player* player() { return player_ ? &*player_ : nullptr; }
  const gpu::RenderModel* render_model() const { return render_model_ ? &*render_model_ : nullptr; }
  const Pose& pose() const { return pose_; }

  std::vector<ModelSlot> slots;
  ViewSettings settings;
  gpu::OrbitCamera camera;
  CylinderParams cylinder_params;
  std::string cylinder_error;  // why the panel's parameters cannot build a cylinder
  PathTiming gpu_timing, cpu_timing;
  std::uint64_t allocations_last_frame = 0;  // C++ heap allocations (allocation_counter.hpp)

 private:
  std::unique_ptr<gpu::Renderer> renderer_;
  std::optional<gpu::RenderModel> render_model_;
  gpu::Ground ground_;
  std::optional<Player> player_;
  BlinkRig blink_rig_;
  Pose pose_;
  gpu::OrbitCamera home_;
  int current_ = -1;
};

}  // namespace skinlab::viewer
