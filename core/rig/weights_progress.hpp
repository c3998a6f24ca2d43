#pragma once
// How far a computation of automatic weights has come, for another thread to read
// while it runs (the viewer's worker and panel): the phase it is in and the fraction
// of the whole done, 0 to 1, that never decreases and ends at 1 (phase `done`).
// The computation only counts its steps here: the weights are the same, bit for bit,
// with or without a progress to report to.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace skinlab {

// In the order a computation goes through them (heat: surface, visibility,
// factorization, solve; geodesic: surface, voxels, distances, weighting).
enum class WeightsPhase : std::uint8_t {
  surface,        // welding and normalizing the mesh (rig_surface.hpp); heat: and its BVH
  visibility,     // heat: each point's nearest visible bone (a ray test per bone tried)
  factorization,  // heat: the system's sparse Cholesky factorization, once
  solve,          // heat: the solves for the joints, eight a sweep over the factor
  voxels,         // geodesic: the grid's surface, outside and solid cells
  distances,      // geodesic: the distances through the grid, one joint after another
  weighting,      // geodesic: the points' distances and weights from the grid's
  done,
};
const char* weights_phase_name(WeightsPhase phase);  // "surface", "visibility", ...

class WeightsProgress {
 public:
  struct State {
    WeightsPhase phase = WeightsPhase::surface;
    float fraction = 0.0f;  // of the whole, 0 to 1
  };
  // Any thread, at any time: the phase and fraction together, as one was reported.
  State state() const;

  // The computation's side. Enters `phase`, whose `steps` steps take the whole from
  // `from` to `to` (fractions of the whole, from at least the last one reported).
  void begin(WeightsPhase phase, float from, float to, std::size_t steps = 1);
  // `count` more of the phase's steps are done (from any of the computation's threads).
  void advance(std::size_t count = 1);
  void finish();  // phase done, fraction 1

  // Called with each new state on the thread that reported it, when set (before the
  // computation starts): every step, in order where the computation has one thread.
  std::function<void(const State&)> on_change;

 private:
  void publish(WeightsPhase phase, float fraction);
  // The phase in the high bits, the fraction's bits (a float from 0 to 1 orders as
  // its bits do) in the low 32: both read in one load.
  std::atomic<std::uint64_t> state_{0};
  // The phase under way, written by begin() before the steps that advance() counts.
  WeightsPhase phase_ = WeightsPhase::surface;
  float from_ = 0.0f, to_ = 0.0f;
  std::size_t steps_ = 1;
  std::atomic<std::size_t> done_{0};
};

}  // namespace skinlab
