// Timeline scripts (core/io/timeline_script_reader.hpp), then what a script goes
// through before it plays: bound to the project's cat (walk, sit, its blink), its
// duration and frame count (where a huge `end` once overflowed a cast), and the
// timeline evaluated at its start, middle and end.
#include <cmath>

#include "core/anim/blink.hpp"
#include "core/anim/pose.hpp"
#include "core/anim/timeline_script.hpp"
#include "core/io/model_loader.hpp"
#include "core/io/timeline_script_reader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

struct Cat {
  skinlab::Model model;
  skinlab::BlinkRig blink;
};

const Cat& cat() {
  static const Cat c = [] {
    skinlab::ModelRequest request;
    request.model = SKINLAB_SOURCE_DIR "/assets/cat";
    Cat loaded{skinlab::load_model(request), {}};
    loaded.blink = skinlab::make_blink_rig(loaded.model);
    return loaded;
  }();
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = "input.script";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  skinlab::fuzz::expect_value_or_error(file, [&] {
    skinlab::TimelineScript script = skinlab::parse_timeline_text(text, file);
    skinlab::bind_timeline(script, cat().model, &cat().blink);
    const double duration = skinlab::timeline_duration(script, cat().model);
    const long frames = skinlab::timeline_frame_count(duration, 30.0);
    if (!(duration >= 0.0) || frames < 1 || frames > skinlab::kMaxTimelineFrames + 1) __builtin_trap();
    skinlab::Timeline timeline(cat().model, script, &cat().blink);
    skinlab::Pose pose;
    for (const double t : {0.0, duration / 2, duration})
      if (std::isfinite(t)) timeline.evaluate(t, pose);
  });
  return 0;
}
