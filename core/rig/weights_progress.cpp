#include "core/rig/weights_progress.hpp"

#include <algorithm>
#include <bit>

#include "core/names.hpp"

namespace skinlab {

namespace {

constexpr Named<WeightsPhase> kPhaseNames[] = {
    {WeightsPhase::surface, "surface"},
    {WeightsPhase::visibility, "visibility"},
    {WeightsPhase::factorization, "factorization"},
    {WeightsPhase::solve, "solve"},
    {WeightsPhase::voxels, "voxels"},
    {WeightsPhase::distances, "distances"},
    {WeightsPhase::weighting, "weighting"},
    {WeightsPhase::done, "done"},
};

std::uint64_t pack(WeightsPhase phase, float fraction) {
  return std::uint64_t{static_cast<std::uint8_t>(phase)} << 32 | std::bit_cast<std::uint32_t>(fraction);
}

WeightsProgress::State unpack(std::uint64_t bits) {
  return {static_cast<WeightsPhase>(bits >> 32), std::bit_cast<float>(static_cast<std::uint32_t>(bits))};
}

}  // namespace

const char* weights_phase_name(WeightsPhase phase) { return name_of(kPhaseNames, phase); }

WeightsProgress::State WeightsProgress::state() const { return unpack(state_.load(std::memory_order_acquire)); }

void WeightsProgress::publish(WeightsPhase phase, float fraction) {
  fraction = std::clamp(fraction, 0.0f, 1.0f);
  std::uint64_t now = state_.load(std::memory_order_relaxed);
  for (;;) {  // the later phase and the larger fraction: threads that report out of order never go back
    const State was = unpack(now);
    const std::uint64_t next = pack(std::max(was.phase, phase), std::max(was.fraction, fraction));
    if (next == now) return;
    if (state_.compare_exchange_weak(now, next, std::memory_order_release, std::memory_order_relaxed)) {
      if (on_change) on_change(unpack(next));
      return;
    }
  }
}

void WeightsProgress::begin(WeightsPhase phase, float from, float to, std::size_t steps) {
  phase_ = phase;
  from_ = from;
  to_ = std::max(from, to);
  steps_ = std::max<std::size_t>(steps, 1);
  done_.store(0, std::memory_order_relaxed);
  publish(phase, from);
}

void WeightsProgress::advance(std::size_t count) {
  const std::size_t done = std::min(done_.fetch_add(count, std::memory_order_relaxed) + count, steps_);
  publish(phase_, from_ + (to_ - from_) * static_cast<float>(done) / static_cast<float>(steps_));
}

void WeightsProgress::finish() { publish(WeightsPhase::done, 1.0f); }

}  // namespace skinlab
