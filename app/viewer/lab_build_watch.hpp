#pragma once
// Rebuilding a lab folder while the viewer runs (skinlab --lab DIR): a thread
// builds DIR at once (lab_build.hpp), then watches its files (the .cpp, .hpp and
// skinning.vert, their times and sizes, looked at four times a second) and
// builds again after any change. The compiler's output comes line by line for
// the panel; each finished build, good or bad, is handed to the frame loop once.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "lab/host/lab_build.hpp"

namespace skinlab::viewer {

struct LabBuildResult {
  bool ok = false;
  lab_host::BuiltLab built;  // ok
  std::string first_error;   // !ok: "FILE:LINE:COL: error: ..." or why it could not build
  double seconds = 0.0;
};

class LabBuildWatch {
 public:
  LabBuildWatch(std::string dir, lab_host::LabBuildSettings settings);
  ~LabBuildWatch();  // stops, after the build under way if any
  LabBuildWatch(const LabBuildWatch&) = delete;
  LabBuildWatch& operator=(const LabBuildWatch&) = delete;

  const std::string& dir() const { return dir_; }
  // The build finished since the last call, if one did.
  std::optional<LabBuildResult> take();
  bool building() const;
  // The output of the build under way, or of the last one.
  std::vector<std::string> output() const;

 private:
  void run();
  std::string dir_;
  lab_host::LabBuildSettings settings_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, building_ = false;
  std::optional<LabBuildResult> finished_;
  std::vector<std::string> output_;
  std::thread thread_;  // last: starts once the rest is ready
};

}  // namespace skinlab::viewer
