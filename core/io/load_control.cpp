#include "core/io/load_control.hpp"

namespace skinlab {

namespace {
thread_local LoadControl* t_control = nullptr;
}  // namespace

LoadControl* this_thread_load_control() { return t_control; }

ScopedLoadControl::ScopedLoadControl(LoadControl* control) : previous_(t_control) { t_control = control; }

ScopedLoadControl::~ScopedLoadControl() { t_control = previous_; }

bool load_cancelled() { return t_control && t_control->cancelled.load(std::memory_order_relaxed); }

void report_load_progress(int permille) {
  if (t_control) t_control->permille.store(permille, std::memory_order_relaxed);
}

}  // namespace skinlab
