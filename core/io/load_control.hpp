#pragma once
// What a model load running on a worker thread shares with the thread that shows
// it: how far it got and whether it is still wanted. The loader's long waits (the
// isolated assimp importer, assimp_import.cpp) look at the control of their own
// thread and stop early when it is cancelled.
#include <atomic>

namespace skinlab {

struct LoadControl {
  // 0 to 1000: the share of the load done (as the loader's stages report it).
  std::atomic<int> permille{0};
  std::atomic<bool> cancelled{false};
};

// The control the loads of this thread report to, or null (a load on the
// calling thread, with nobody to tell).
LoadControl* this_thread_load_control();

// Sets this thread's control for the scope.
class ScopedLoadControl {
 public:
  explicit ScopedLoadControl(LoadControl* control);
  ~ScopedLoadControl();
  ScopedLoadControl(const ScopedLoadControl&) = delete;
  ScopedLoadControl& operator=(const ScopedLoadControl&) = delete;

 private:
  LoadControl* previous_;
};

// Whether this thread's load has been cancelled (false without a control).
bool load_cancelled();
// Reports `permille` of the load done to this thread's control, if any.
void report_load_progress(int permille);

}  // namespace skinlab
