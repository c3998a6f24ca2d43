// The automatic weights' progress (core/rig/weights_progress.hpp): each method goes
// through its phases in order, the fraction never decreases and ends at 1, and the
// weights are the same, bit for bit, with and without a progress to report to.
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include "rig_cases.hpp"

using namespace skinlab;
using rig_test::RigCase;

namespace {

// A bar of two bones along x (three joints), its box 24 x 4 x 4 quads a side: enough
// points for the visibility's chunks (256 points each) to be several steps.
RigCase bar() {
  RigCase c;
  rig_test::add_box(c.mesh, {0.0f, -1.0f, -1.0f}, {6.0f, 1.0f, 1.0f}, 24);
  c.joint(-1, {0.5f, 0.0f, 0.0f});
  c.joint(0, {3.0f, 0.0f, 0.0f});
  c.joint(1, {5.5f, 0.0f, 0.0f});
  return c;
}

using State = WeightsProgress::State;

// The phases in the order they were first reported.
std::vector<WeightsPhase> phases_of(const std::vector<State>& seen) {
  std::vector<WeightsPhase> out;
  for (const State& s : seen)
    if (out.empty() || out.back() != s.phase) out.push_back(s.phase);
  return out;
}

void require_monotone(const std::vector<State>& seen) {
  REQUIRE(!seen.empty());
  for (std::size_t k = 1; k < seen.size(); ++k) {
    INFO("report " << k << ": " << weights_phase_name(seen[k].phase) << " " << seen[k].fraction);
    CHECK(seen[k].phase >= seen[k - 1].phase);
    CHECK(seen[k].fraction >= seen[k - 1].fraction);
    // Each report changes something (no report repeats the last one).
    CHECK((seen[k].phase != seen[k - 1].phase || seen[k].fraction != seen[k - 1].fraction));
  }
  CHECK(seen.front().fraction >= 0.0f);
  CHECK(seen.back().phase == WeightsPhase::done);
  CHECK(seen.back().fraction == 1.0f);
}

// What `m` reports on `c` on one thread (every step, in order), checked monotone.
std::vector<State> monotone_reports(const RigCase& c, WeightMethod m) {
  WeightsProgress progress;
  std::vector<State> seen{progress.state()};  // the start: surface, 0
  progress.on_change = [&](const State& s) { seen.push_back(s); };
  compute_weights(c.mesh, c.parents, c.bind, m, 1, &progress);
  CHECK(progress.state().phase == WeightsPhase::done);
  CHECK(progress.state().fraction == 1.0f);
  require_monotone(seen);
  return seen;
}

std::size_t reports_in(const std::vector<State>& seen, WeightsPhase phase) {
  std::size_t n = 0;
  for (const State& s : seen) n += s.phase == phase;
  return n;
}

}  // namespace

TEST_CASE("weights progress: the phases' names", "[rig][progress]") {
  CHECK(std::string(weights_phase_name(WeightsPhase::surface)) == "surface");
  CHECK(std::string(weights_phase_name(WeightsPhase::visibility)) == "visibility");
  CHECK(std::string(weights_phase_name(WeightsPhase::factorization)) == "factorization");
  CHECK(std::string(weights_phase_name(WeightsPhase::solve)) == "solve");
  CHECK(std::string(weights_phase_name(WeightsPhase::voxels)) == "voxels");
  CHECK(std::string(weights_phase_name(WeightsPhase::distances)) == "distances");
  CHECK(std::string(weights_phase_name(WeightsPhase::weighting)) == "weighting");
  CHECK(std::string(weights_phase_name(WeightsPhase::done)) == "done");
}

TEST_CASE("weights progress: steps map into the phase's range, never back", "[rig][progress]") {
  WeightsProgress p;
  CHECK(p.state().fraction == 0.0f);
  CHECK(p.state().phase == WeightsPhase::surface);
  p.begin(WeightsPhase::visibility, 0.25f, 0.75f, 4);
  CHECK(p.state().phase == WeightsPhase::visibility);
  CHECK(p.state().fraction == 0.25f);
  p.advance();
  CHECK(p.state().fraction == 0.375f);  // 0.25 + 0.5 * 1/4
  p.advance(2);
  CHECK(p.state().fraction == 0.625f);
  p.advance(5);  // past the phase's steps: its end, no further
  CHECK(p.state().fraction == 0.75f);
  p.begin(WeightsPhase::solve, 0.5f, 0.6f, 1);  // a range behind: the fraction stays
  CHECK(p.state().phase == WeightsPhase::solve);
  CHECK(p.state().fraction == 0.75f);
  p.finish();
  CHECK(p.state().phase == WeightsPhase::done);
  CHECK(p.state().fraction == 1.0f);
}

TEST_CASE("weights progress: heat goes through surface, visibility, factorization, solve", "[rig][progress]") {
  const std::vector<State> seen = monotone_reports(bar(), WeightMethod::heat);
  CHECK(phases_of(seen) == std::vector<WeightsPhase>{WeightsPhase::surface, WeightsPhase::visibility,
                                                     WeightsPhase::factorization, WeightsPhase::solve,
                                                     WeightsPhase::done});
  // 24 x 24 quads a face: 6 * 24^2 + 2 = 3458 points, 14 chunks of 256 points, each a
  // step after the phase's start; the factorization a step; three joints, one sweep.
  CHECK(reports_in(seen, WeightsPhase::visibility) == 1 + 14);
  CHECK(reports_in(seen, WeightsPhase::factorization) == 2);
  CHECK(reports_in(seen, WeightsPhase::solve) == 2);
}

TEST_CASE("weights progress: geodesic goes through surface, voxels, distances, weighting", "[rig][progress]") {
  const std::vector<State> seen = monotone_reports(bar(), WeightMethod::geodesic);
  CHECK(phases_of(seen) == std::vector<WeightsPhase>{WeightsPhase::surface, WeightsPhase::voxels,
                                                     WeightsPhase::distances, WeightsPhase::weighting,
                                                     WeightsPhase::done});
  CHECK(reports_in(seen, WeightsPhase::distances) == 1 + 3);  // its start, then one a joint
  CHECK(reports_in(seen, WeightsPhase::weighting) == 1 + 2);  // 3458 points: one step of 4096, then the weights
}

TEST_CASE("weights progress: read from another thread while two compute, it only grows", "[rig][progress]") {
  const RigCase c = bar();
  for (const WeightMethod m : kWeightMethods) {
    WeightsProgress progress;
    std::atomic<bool> stop{false};
    std::vector<State> read;
    std::thread reader([&] {
      while (!stop.load()) {
        const State s = progress.state();
        if (read.empty() || s.phase != read.back().phase || s.fraction != read.back().fraction) read.push_back(s);
      }
    });
    compute_weights(c.mesh, c.parents, c.bind, m, 2, &progress);
    stop = true;
    reader.join();
    read.push_back(progress.state());
    INFO(weight_method_name(m));
    for (std::size_t k = 1; k < read.size(); ++k) {
      CHECK(read[k].phase >= read[k - 1].phase);
      CHECK(read[k].fraction >= read[k - 1].fraction);
    }
    CHECK(read.back().phase == WeightsPhase::done);
    CHECK(read.back().fraction == 1.0f);
  }
}

TEST_CASE("weights progress: the same weights, bit for bit, with and without it, on 1 and 2 threads",
          "[rig][progress]") {
  const RigCase c = bar();
  for (const WeightMethod m : kWeightMethods) {
    INFO(weight_method_name(m));
    const SkinWeights alone = compute_weights(c.mesh, c.parents, c.bind, m, 1).weights;
    for (const int threads : {1, 2}) {
      WeightsProgress progress;
      std::atomic<std::size_t> changes{0};
      progress.on_change = [&](const State&) { ++changes; };
      const ComputedWeights with = compute_weights(c.mesh, c.parents, c.bind, m, threads, &progress);
      const ComputedWeights without = compute_weights(c.mesh, c.parents, c.bind, m, threads);
      INFO(threads << " threads");
      CHECK(changes > 4);
      CHECK(with.weights.joints == alone.joints);
      CHECK(with.weights.weights == alone.weights);
      CHECK(without.weights.joints == alone.joints);
      CHECK(without.weights.weights == alone.weights);
    }
  }
}
