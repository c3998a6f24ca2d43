// The panel's frame breakdown (app/viewer/frame_breakdown.hpp): its parts add up
// to the frame time, frame by frame and smoothed, by hand-worked numbers.
#include <catch2/catch.hpp>

#include "app/viewer/frame_breakdown.hpp"

using namespace skinlab::viewer;

TEST_CASE("frame breakdown: the parts add up to the frame's time, smoothed too", "[app][breakdown]") {
  FrameBreakdown b;
  CHECK(b.frame_ms() < 0.0);  // nothing before a frame has ended
  b.next_frame(10.0);
  b.add(FramePart::pose, 0.001);
  b.add(FramePart::skinning, 0.002);
  b.add(FramePart::drawing, 0.004);
  b.add(FramePart::interface, 0.0005);
  b.add(FramePart::other, 5.0);  // other is what is left: never added
  b.next_frame(10.010);
  CHECK(b.frame_ms() == Approx(10.0));
  CHECK(b.ms(FramePart::pose) == Approx(1.0));
  CHECK(b.ms(FramePart::skinning) == Approx(2.0));
  CHECK(b.ms(FramePart::drawing) == Approx(4.0));
  CHECK(b.ms(FramePart::interface) == Approx(0.5));
  CHECK(b.ms(FramePart::other) == Approx(2.5));  // 10 - (1 + 2 + 4 + 0.5)

  // A 20 ms frame with 3 ms of pose: each figure moves a tenth of the way.
  b.add(FramePart::pose, 0.003);
  b.next_frame(10.030);
  CHECK(b.frame_ms() == Approx(11.0));                // 0.9 * 10 + 0.1 * 20
  CHECK(b.ms(FramePart::pose) == Approx(1.2));        // 0.9 * 1 + 0.1 * 3
  CHECK(b.ms(FramePart::skinning) == Approx(1.8));    // 0.9 * 2
  CHECK(b.ms(FramePart::drawing) == Approx(3.6));     // 0.9 * 4
  CHECK(b.ms(FramePart::interface) == Approx(0.45));  // 0.9 * 0.5
  CHECK(b.ms(FramePart::other) == Approx(3.95));      // 0.9 * 2.5 + 0.1 * 17
  double sum = 0.0;
  for (int p = 0; p < kFramePartCount; ++p) sum += b.ms(static_cast<FramePart>(p));
  CHECK(sum == Approx(b.frame_ms()));
}
