#pragma once
// A clip player for one model: play/pause, speed (negative plays backwards),
// loop / ping-pong / clamp, seek; eased crossfades between clips blended in
// local space; additive layers (a clip, or a delta with a weight curve: the
// blink) on top. Its output is a Pose. Buffers are sized once, at construction:
// nothing allocates per advance() or evaluate().
//
// Two clocks: the player's clock is wall time (advance(seconds)); a clip's time
// moves by speed * seconds while playing, and a crossfade by |speed| * seconds
// (a paused player holds its transition). Additive layers run on the wall clock,
// so a blink lasts its ~200 ms whatever the speed, and also while paused.
#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/anim/blink.hpp"
#include "core/math/easing.hpp"
#include "core/model/model.hpp"
#include "core/anim/pose.hpp"

namespace skinlab {

// What a clip does past its end. loop: one period of loop_period() (clip.hpp: the
// last key easing back into the first, or for a closed cycle, as the own cat's walk
// is authored, a wrap at its last key). ping_pong: forward to the last key then back
// to the first, period 2 (key_count - 1) / fps. clamp: holds the first or the last
// key. (Tracked clips: their duration, and twice it.)
enum class LoopMode { loop, ping_pong, clamp };

// "loop", "ping-pong", "clamp"; nothing for another name.
std::optional<LoopMode> parse_loop_mode(std::string_view name);
const char* to_string(LoopMode mode);

// The real-valued frame (in keys) that clip time `seconds` shows in `mode`, in
// [0, key_count) for loop and [0, key_count - 1] otherwise.
double clip_frame(const Clip& clip, double seconds, LoopMode mode);
// Seconds after which the mode repeats (loop, ping_pong) or stops (clamp).
double clip_period(const Clip& clip, LoopMode mode);

// The weight of a delta layer `seconds` after it started, given its context.
using LayerCurve = float (*)(const void* context, double seconds);

class Player {
 public:
  static constexpr int kMaxLayers = 4;

  // The model must outlive the player. Plays the model's first clip (if any),
  // from time 0, looping at speed 1.
  explicit Player(const Model& model);

  const Model& model() const { return *model_; }

  // Back to the state the constructor left: clock 0, first clip, speed 1, loop,
  // playing, no fade, no layers. Allocates nothing.
  void reset();

  // Cuts to `clip` at its time 0. -1 shows the bind pose.
  void play(int clip);
  // Fades from what is showing now to `clip` (from its time 0) over `seconds`
  // of play time, its weight eased by `easing`. The outgoing clip keeps playing
  // during the fade; a fade started during a fade starts from the pose showing
  // at that moment, held still. 0 seconds is a cut.
  void crossfade(int clip, double seconds, Easing easing);

  void set_playing(bool playing) { playing_ = playing; }
  bool playing() const { return playing_; }
  void set_speed(double speed) { speed_ = speed; }
  double speed() const { return speed_; }
  // The current clip's loop mode, and that of every clip played after; a clip
  // fading out keeps its own (walk keeps looping while sit, clamped, fades in).
  void set_loop_mode(LoopMode mode);
  LoopMode loop_mode() const { return mode_; }

  // Puts the current clip (a running fade's target) at time `seconds` / `frame`.
  void seek(double seconds);
  void seek_frame(double frame);

  // Starts an additive layer; at most kMaxLayers run at once (a new one then
  // replaces the one started first). Layers whose time is up are not applied,
  // so the pose returns bit for bit to the base pose.
  //
  // Clip layer: `clip` plays once at speed 1 from its first key, applied as the
  // delta of each key against that first key, scaled by `weight`.
  void add_clip_layer(int clip, float weight);
  // Delta layer: pose_j * scale(delta_j, curve(context, t)) for t in
  // [0, seconds); `delta` has one frame per joint and is copied. Joints whose
  // delta is exactly the identity are left alone.
  void add_delta_layer(std::span<const RigidFrame> delta, double seconds, LayerCurve curve, const void* context);
  // The blink (core/anim/blink.hpp) as a delta layer: rig.closed scaled by
  // blink_weight over kBlinkSeconds. False, and nothing started, for an empty
  // rig. The rig is copied: it need not outlive the call.
  bool blink(const BlinkRig& rig);
  int active_layers() const;

  // Moves the clock on by `seconds` (>= 0) of wall time.
  void advance(double seconds);
  // Moves the clock to `clock` (not before the current clock): the same as
  // advance(clock - this->clock()), with the clock landing on `clock` exactly.
  void advance_to(double clock);
  double clock() const { return clock_; }

  // The current pose: local frames blended and layered, then global frames and
  // skinning matrices. `pose` is resized to the model's joints (once).
  void evaluate(Pose& pose);
  // Only the local frames (base and layers); `local` has one frame per joint.
  // (A model with scaled joints gets its scales from evaluate() only.)
  void evaluate_local(std::span<RigidFrame> local);

  int clip() const { return current_.clip; }
  // The current clip's time in seconds (held inside the clip in clamp mode,
  // wrapped into one period otherwise) and the frame it shows.
  double time() const { return current_.time; }
  double frame() const;
  bool in_transition() const { return fade_.active; }
  // The incoming clip's weight in a running fade (1 when none runs).
  float transition_weight() const;

 private:
  struct Track {
    int clip = -1;
    double time = 0.0;  // seconds in the clip
    LoopMode mode = LoopMode::loop;
  };
  struct Fade {
    bool active = false;
    bool from_snapshot = false;  // from a held pose rather than a playing track
    Track from;
    double seconds = 0.0;
    double elapsed = 0.0;
    Easing easing = Easing::linear;
  };
  struct Layer {
    bool active = false;
    bool from_clip = false;
    int clip = -1;
    float weight = 1.0f;
    double start = 0.0;  // clock at start
    double seconds = 0.0;
    LayerCurve curve = nullptr;
    const void* context = nullptr;
    std::vector<RigidFrame> delta;  // one per joint, sized at construction
    long order = 0;                 // when it started, to pick the oldest
  };

  void move_tracks(double seconds);
  void wrap(Track& track) const;
  // `scale` is empty, or one per joint for a model with scaled joints.
  void sample_track(const Track& track, std::span<RigidFrame> out, std::span<glm::vec3> scale) const;
  void evaluate_base(std::span<RigidFrame> out, std::span<glm::vec3> scale);
  void apply_layers(std::span<RigidFrame> local);
  Layer& free_layer();

  const Model* model_;
  double clock_ = 0.0;
  double speed_ = 1.0;
  bool playing_ = true;
  LoopMode mode_ = LoopMode::loop;  // for clips played from now on
  Track current_;
  Fade fade_;
  std::array<Layer, kMaxLayers> layers_;
  long layer_count_ = 0;
  std::vector<RigidFrame> bind_local_;                     // shown when no clip plays
  std::vector<RigidFrame> scratch_;                        // a fade's outgoing pose
  std::vector<RigidFrame> snapshot_;                       // the held pose a fade-during-a-fade starts from
  std::vector<RigidFrame> layer_key_;                      // a clip layer's sample
  std::vector<RigidFrame> layer_ref_;                      // and its first frame, the reference
  std::vector<glm::vec3> scratch_scale_, snapshot_scale_;  // scaled models only
};

}  // namespace skinlab
