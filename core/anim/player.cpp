#include "core/anim/player.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/anim/additive.hpp"
#include "core/math/interpolation.hpp"
#include "core/model/skeleton.hpp"
#include "core/names.hpp"

namespace skinlab {

// The names, read both ways (parse and to_string).
constexpr Named<LoopMode> kLoopModeNames[] = {
    {LoopMode::loop, "loop"},
    {LoopMode::ping_pong, "ping-pong"},
    {LoopMode::clamp, "clamp"},
};

std::optional<LoopMode> parse_loop_mode(std::string_view name) { return value_named(kLoopModeNames, name); }

const char* to_string(LoopMode mode) { return name_of(kLoopModeNames, mode); }

double clip_period(const Clip& clip, LoopMode mode) {
  switch (mode) {
    case LoopMode::loop: return loop_period(clip);
    case LoopMode::ping_pong: return 2.0 * clip.duration();
    case LoopMode::clamp: return clip.duration();
  }
  return 0.0;
}

namespace {

// Where x lands in a triangle wave 0 -> top -> 0 of period 2 top. fmod is
// exact, so x and 2 top - x land on the same value.
double triangle(double x, double top) {
  double w = std::fmod(x, 2.0 * top);
  if (w < 0.0) w += 2.0 * top;
  return w <= top ? w : 2.0 * top - w;
}

}  // namespace

double clip_frame(const Clip& clip, double seconds, LoopMode mode) {
  if (!std::isfinite(seconds)) return 0.0;
  const double fps = clip.fps;
  if (clip.tracked()) {
    const double d = clip.duration();
    if (!(d > 0.0)) return 0.0;
    switch (mode) {
      case LoopMode::loop: return loop_frame(clip, seconds * fps);
      case LoopMode::ping_pong: return triangle(seconds, d) * fps;
      case LoopMode::clamp: return std::clamp(seconds, 0.0, d) * fps;
    }
    return 0.0;
  }
  const int keys = clip.key_count();
  if (keys < 2) return 0.0;
  const double f = seconds * fps;
  const double last = keys - 1;
  switch (mode) {
    case LoopMode::loop: return loop_frame(clip, f);
    case LoopMode::ping_pong: return triangle(f, last);
    case LoopMode::clamp: return std::clamp(f, 0.0, last);
  }
  return 0.0;
}

Player::Player(const Model& model) : model_(&model) {
  const auto n = static_cast<std::size_t>(model.joint_count());
  bind_local_.resize(n);
  global_to_local(model.skeleton.parents, model.bind_global, bind_local_);
  scratch_.resize(n);
  snapshot_.resize(n);
  layer_key_.resize(n);
  layer_ref_.resize(n);
  if (model.has_scale) {
    scratch_scale_.resize(n, glm::vec3(1.0f));
    snapshot_scale_.resize(n, glm::vec3(1.0f));
  }
  for (Layer& layer : layers_) layer.delta.resize(n);
  reset();
}

void Player::reset() {
  clock_ = 0.0;
  speed_ = 1.0;
  playing_ = true;
  mode_ = LoopMode::loop;
  current_ = Track{model_->clips.empty() ? -1 : 0, 0.0, mode_};
  fade_ = Fade{};
  for (Layer& layer : layers_) layer.active = false;
  layer_count_ = 0;
}

void Player::play(int clip) {
  assert(clip >= -1 && clip < static_cast<int>(model_->clips.size()));
  current_ = Track{clip, 0.0, mode_};
  fade_.active = false;
}

void Player::crossfade(int clip, double seconds, Easing easing) {
  assert(clip >= -1 && clip < static_cast<int>(model_->clips.size()));
  if (!(seconds > 0.0)) {
    play(clip);
    return;
  }
  if (fade_.active) {
    // Hold the pose showing now and fade from it: no jump, and one fade at a time.
    evaluate_base(snapshot_, snapshot_scale_);
    fade_.from_snapshot = true;
  } else {
    fade_.from_snapshot = false;
    fade_.from = current_;
  }
  fade_.active = true;
  fade_.seconds = seconds;
  fade_.elapsed = 0.0;
  fade_.easing = easing;
  current_ = Track{clip, 0.0, mode_};
}

void Player::set_loop_mode(LoopMode mode) {
  mode_ = mode;
  current_.mode = mode;
  wrap(current_);
}

void Player::seek(double seconds) {
  current_.time = std::isfinite(seconds) ? seconds : 0.0;
  wrap(current_);
}

void Player::seek_frame(double frame) {
  if (current_.clip < 0) return;
  seek(frame / static_cast<double>(model_->clips[static_cast<std::size_t>(current_.clip)].fps));
}

void Player::wrap(Track& track) const {
  if (track.clip < 0) {
    track.time = 0.0;
    return;
  }
  const Clip& clip = model_->clips[static_cast<std::size_t>(track.clip)];
  const double period = clip_period(clip, track.mode);
  if (!(period > 0.0)) {
    track.time = 0.0;
  } else if (track.mode == LoopMode::clamp) {
    // Held at the end, so that reversing the speed moves at once.
    track.time = std::clamp(track.time, 0.0, period);
  } else {
    // One period is enough and keeps the time precise however long it plays.
    double t = std::fmod(track.time, period);
    if (t < 0.0) t += period;
    track.time = t >= period ? 0.0 : t;
  }
}

void Player::move_tracks(double seconds) {
  if (!playing_) return;
  current_.time += speed_ * seconds;
  wrap(current_);
  if (!fade_.active) return;
  if (!fade_.from_snapshot) {
    fade_.from.time += speed_ * seconds;
    wrap(fade_.from);
  }
  fade_.elapsed += std::abs(speed_) * seconds;
  if (fade_.elapsed >= fade_.seconds) fade_.active = false;
}

void Player::advance(double seconds) {
  if (!(seconds > 0.0)) return;
  move_tracks(seconds);
  clock_ += seconds;
}

void Player::advance_to(double clock) {
  if (!(clock > clock_)) return;
  move_tracks(clock - clock_);
  clock_ = clock;
}

double Player::frame() const {
  if (current_.clip < 0) return 0.0;
  return clip_frame(model_->clips[static_cast<std::size_t>(current_.clip)], current_.time, current_.mode);
}

float Player::transition_weight() const {
  if (!fade_.active) return 1.0f;
  return ease(fade_.easing, static_cast<float>(fade_.elapsed / fade_.seconds));
}

void Player::sample_track(const Track& track, std::span<RigidFrame> out, std::span<glm::vec3> scale) const {
  if (track.clip < 0) {
    std::copy(bind_local_.begin(), bind_local_.end(), out.begin());
    std::fill(scale.begin(), scale.end(), glm::vec3(1.0f));
    return;
  }
  const Clip& clip = model_->clips[static_cast<std::size_t>(track.clip)];
  const double frame = clip_frame(clip, track.time, track.mode);
  const ClipEnd end = track.mode == LoopMode::loop ? ClipEnd::loop : ClipEnd::clamp;
  sample(clip, frame, end, out);
  if (!scale.empty()) sample_scales(clip, frame, end, scale);
}

void Player::evaluate_base(std::span<RigidFrame> out, std::span<glm::vec3> scale) {
  sample_track(current_, out, scale);
  if (!fade_.active) return;
  const float w = transition_weight();
  if (w >= 1.0f) return;
  std::span<const RigidFrame> from = snapshot_;
  std::span<const glm::vec3> from_scale = snapshot_scale_;
  if (!fade_.from_snapshot) {
    sample_track(fade_.from, scratch_, scale.empty() ? std::span<glm::vec3>() : std::span<glm::vec3>(scratch_scale_));
    from = scratch_;
    from_scale = scratch_scale_;
  }
  // Local space: translations lerped, rotations slerped the short way.
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = interpolate(from[j], out[j], w);
  for (std::size_t j = 0; j < scale.size(); ++j) scale[j] = glm::mix(from_scale[j], scale[j], w);
}

void Player::apply_layers(std::span<RigidFrame> local) {
  for (Layer& layer : layers_) {
    if (!layer.active) continue;
    const double t = clock_ - layer.start;
    if (!(t < layer.seconds)) {
      layer.active = false;  // its time is up: the base pose shows untouched
      continue;
    }
    if (layer.from_clip) {
      // The change from the clip's first frame to its frame at t.
      const Clip& clip = model_->clips[static_cast<std::size_t>(layer.clip)];
      sample(clip, 0.0, ClipEnd::clamp, layer_ref_);
      sample(clip, t * static_cast<double>(clip.fps), ClipEnd::clamp, layer_key_);
      for (std::size_t j = 0; j < local.size(); ++j) layer.delta[j] = additive_delta(layer_ref_[j], layer_key_[j]);
      apply_additive(layer.delta, layer.weight, local);
      continue;
    }
    const float w = layer.curve(layer.context, t);
    if (w == 0.0f) continue;
    const RigidFrame identity{};
    for (std::size_t j = 0; j < local.size(); ++j) {
      const RigidFrame& d = layer.delta[j];
      if (d.rotation == identity.rotation && d.translation == identity.translation) continue;
      local[j] = local[j] * scale_delta(d, w);
    }
  }
}

void Player::evaluate_local(std::span<RigidFrame> local) {
  assert(local.size() == bind_local_.size());
  evaluate_base(local, {});
  apply_layers(local);
}

void Player::evaluate(Pose& pose) {
  pose.resize(model_->joint_count());
  evaluate_base(pose.local, model_->has_scale ? std::span<glm::vec3>(pose.scale) : std::span<glm::vec3>());
  apply_layers(pose.local);
  finish_pose(*model_, pose);
}

Player::Layer& Player::free_layer() {
  Layer* pick = nullptr;
  for (Layer& layer : layers_) {
    if (layer.active && !(clock_ - layer.start < layer.seconds)) layer.active = false;
    if (!layer.active) return layer;
    if (!pick || layer.order < pick->order) pick = &layer;
  }
  return *pick;
}

void Player::add_clip_layer(int clip, float weight) {
  assert(clip >= 0 && clip < static_cast<int>(model_->clips.size()));
  const Clip& c = model_->clips[static_cast<std::size_t>(clip)];
  Layer& layer = free_layer();
  layer.active = c.key_count() > 1;
  layer.from_clip = true;
  layer.clip = clip;
  layer.weight = weight;
  layer.start = clock_;
  layer.seconds = c.duration();
  layer.order = layer_count_++;
}

void Player::add_delta_layer(std::span<const RigidFrame> delta, double seconds, LayerCurve curve, const void* context) {
  assert(delta.size() == bind_local_.size() && curve != nullptr);
  Layer& layer = free_layer();
  layer.active = seconds > 0.0;
  layer.from_clip = false;
  std::copy(delta.begin(), delta.end(), layer.delta.begin());
  layer.start = clock_;
  layer.seconds = seconds;
  layer.curve = curve;
  layer.context = context;
  layer.order = layer_count_++;
}

bool Player::blink(const BlinkRig& rig) {
  if (rig.empty() || rig.closed.size() != bind_local_.size()) return false;
  add_delta_layer(rig.closed, kBlinkSeconds, blink_layer_curve, nullptr);
  return true;
}

int Player::active_layers() const {
  int n = 0;
  for (const Layer& layer : layers_) n += layer.active && clock_ - layer.start < layer.seconds ? 1 : 0;
  return n;
}

}  // namespace skinlab
