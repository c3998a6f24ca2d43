// The frame loop's probe (app/viewer/frame_probe.hpp) on a clock and an allocation
// counter of the test's own; what it prints read back from stdout.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <string>

#include "app/viewer/frame_probe.hpp"
#include "tests/viewer/stdout_capture.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

double g_now = 0.0;
std::uint64_t g_allocations = 0;
double fake_clock() { return g_now; }
std::uint64_t fake_allocations() { return g_allocations; }

ViewerArgs run_args(int frames, bool print_frames) {
  ViewerArgs a;
  a.frames = frames;
  a.print_frames = print_frames;
  return a;
}

}  // namespace

TEST_CASE("frame probe: each lap gives the time since the one before to its part", "[app][probe]") {
  g_now = 10.0;
  FrameProbe probe(run_args(-1, false), fake_allocations, fake_clock);
  probe.begin_frame(0);
  g_now = 10.001;
  probe.lap(FramePart::interface);  // 1 ms of events
  g_now = 10.003;
  probe.lap(FramePart::other);  // 2 ms measured as nothing: left to other
  g_now = 10.006;
  probe.lap(FramePart::pose);  // 3 ms
  g_now = 10.010;
  probe.lap_scene(0.001);  // 4 ms of scene, 1 of them skinning
  g_now = 10.012;
  probe.lap(FramePart::drawing);  // 2 ms of swap
  g_now = 10.020;
  probe.begin_frame(1);  // the first frame ends: 20 ms, the smoothed figures are its own
  const FrameBreakdown& b = probe.breakdown();
  CHECK(b.frame_ms() == Approx(20.0));
  CHECK(b.ms(FramePart::interface) == Approx(1.0));
  CHECK(b.ms(FramePart::pose) == Approx(3.0));
  CHECK(b.ms(FramePart::skinning) == Approx(1.0));
  CHECK(b.ms(FramePart::drawing) == Approx(5.0));  // 3 of the scene + 2 of the swap
  CHECK(b.ms(FramePart::other) == Approx(10.0));   // 20 - (1 + 3 + 1 + 5): the 2 ms lap and the 8 before frame 1
}

TEST_CASE("frame probe: a frame's own allocations, and their sum over the second half of a --frames run",
          "[app][probe]") {
  FrameProbe probe(run_args(4, false), fake_allocations, fake_clock);
  const std::uint64_t per_frame[] = {30, 5, 2, 7};  // frames 0 to 3; frames 2 and 3 are the second half
  g_allocations = 1000;
  for (int frame = 0; frame < 4; ++frame) {
    probe.begin_frame(frame);
    g_allocations += per_frame[frame];
    probe.frame_work_done();
    g_allocations += 100;  // after the frame's work (a screenshot, the script output): not the frame's
    CHECK(probe.allocations_last_frame() == per_frame[frame]);
    CHECK(probe.ends_run(frame) == (frame == 3));
  }
  CHECK(probe.steady_allocations() == 2 + 7);
  CHECK_FALSE(FrameProbe(run_args(-1, false), fake_allocations, fake_clock).ends_run(1000000));
}

TEST_CASE("frame probe: --print-frames prints the view when it changed and every frame's start", "[app][probe]") {
  FrameProbe probe(run_args(-1, true), fake_allocations, fake_clock);
  gpu::OrbitCamera camera;
  test::StdoutCapture capture;
  for (int frame = 0; frame < 3; ++frame) {
    g_now = 100.25 + frame;
    probe.begin_frame(frame);
    if (frame == 2) camera.yaw_degrees += 10.0f;  // moved: printed again
    probe.end_frame(camera);
  }
  const std::string out = capture.text();
  // The frame lines, byte for byte; the view before each frame whose camera changed (0 and 2).
  std::string frames, views;
  std::size_t at = 0;
  for (std::size_t end; (end = out.find('\n', at)) != std::string::npos; at = end + 1) {
    const std::string line = out.substr(at, end - at);
    (line.rfind("skinlab: view ", 0) == 0 ? views : frames) += line + "\n";
  }
  CHECK(frames == "skinlab: frame 0 at 100.250000\nskinlab: frame 1 at 101.250000\nskinlab: frame 2 at 102.250000\n");
  CHECK(std::count(views.begin(), views.end(), '\n') == 2);
  CHECK(out.find("skinlab: view ") == 0);                                // frame 0's view, then its frame line
  CHECK(out.find("skinlab: view ", 1) > out.find("skinlab: frame 1 "));  // frame 2's, after frame 1's line
}

TEST_CASE("frame probe: --min-frame-ms holds a frame to its length", "[app][probe]") {
  ViewerArgs args;
  args.min_frame_ms = 30;
  FrameProbe probe(args, fake_allocations);  // the steady clock
  const auto start = std::chrono::steady_clock::now();
  probe.begin_frame(0);
  probe.hold_min_frame();
  CHECK(std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(30));  // a sleep is never shorter
}
