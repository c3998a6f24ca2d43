#include "app/viewer/start_trace.hpp"

#include <cstdio>
#include <cstdlib>

#include "app/viewer/process_clock.hpp"

namespace skinlab::viewer {

void trace_start(const char* step) {
  static const bool enabled = [] {
    const char* value = std::getenv("SKINLAB_TRACE_START");
    return value && *value && *value != '0';
  }();
  if (enabled) std::fprintf(stderr, "skinlab: start %s at %.4f s\n", step, seconds_since_process_start());
}

}  // namespace skinlab::viewer
