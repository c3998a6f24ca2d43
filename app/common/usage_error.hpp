#pragma once
// Bad usage of skinlab-cli or the viewer: reported on one line, exit status 2.
#include <stdexcept>

namespace skinlab {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace skinlab
