#include "gpu/gpu_timer.hpp"

namespace skinlab::gpu {

GpuTimer::GpuTimer() {
  for (Query& q : queries_) q = generate<Query>(glGenQueries);
}

void GpuTimer::begin() {
  if (issued_[index_]) {
    GLint available = 0;
    glGetQueryObjectiv(queries_[index_].get(), GL_QUERY_RESULT_AVAILABLE, &available);
    if (available) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(queries_[index_].get(), GL_QUERY_RESULT, &ns);
      last_ms_ = static_cast<double>(ns) * 1e-6;
    }
    issued_[index_] = false;
  }
  glBeginQuery(GL_TIME_ELAPSED, queries_[index_].get());
}

void GpuTimer::end() {
  glEndQuery(GL_TIME_ELAPSED);
  issued_[index_] = true;
  index_ = 1 - index_;
}

}  // namespace skinlab::gpu
