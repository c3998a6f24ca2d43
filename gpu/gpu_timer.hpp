#pragma once
// GPU time of a frame from GL_TIME_ELAPSED queries, two in turn: begin() reads
// the result of the query issued two frames ago (if the GPU has it) and starts
// the next, end() closes it. So reading never stalls; last_ms() is -1 until a
// result has come.
#include "gpu/gl_handle.hpp"

namespace skinlab::gpu {

class GpuTimer {
 public:
  GpuTimer();
  void begin();
  void end();
  double last_ms() const { return last_ms_; }

 private:
  Query queries_[2];
  bool issued_[2] = {false, false};
  int index_ = 0;
  double last_ms_ = -1.0;
};

}  // namespace skinlab::gpu
