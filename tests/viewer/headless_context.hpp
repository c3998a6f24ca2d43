#pragma once
// The viewer tests' one OSMesa context (it stands in for the window's), made
// current for the caller.
#include <memory>

#include "gpu/context.hpp"

namespace skinlab::test {

inline gpu::GlContext& viewer_context() {
  static std::unique_ptr<gpu::GlContext> c = gpu::create_headless_context(64, 64);
  c->make_current();
  return *c;
}

}  // namespace skinlab::test
