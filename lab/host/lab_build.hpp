#pragma once
// Building a lab folder (lab/student, lab/solution, or any copy of one) into the
// shared library the grader and the viewer load: the lab library's CMake project
// (lab/library) configured once per folder into build/lab/NAME-HASH, then built
// incrementally (a second build after editing one file takes seconds). A lock on
// the build folder keeps a viewer and a grader building the same folder at once
// from colliding: the second waits for the first.
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace skinlab::lab_host {

struct LabBuildSettings {
  std::string lab_project;   // lab/library, the CMake project
  std::string build_root;    // build/lab: one folder per lab folder below it
  std::string cmake;         // the cmake program
  std::string cxx_compiler;  // the compiler the project was built with ("" for CMake's choice)
  std::string launcher;      // its launcher (ccache), or ""
  int jobs = 2;
};

// This build's settings (the paths it was configured with); SKINLAB_LAB_PROJECT
// and SKINLAB_LAB_BUILD_ROOT override the project and the build root (another
// tree's, as the student edition's test does).
LabBuildSettings default_lab_build_settings();

// The default lab folder: lab/student beside the lab project (this source tree's).
std::string default_lab_dir();

struct BuiltLab {
  std::string dir;          // the lab folder, absolute
  std::string build_dir;    // its build folder
  std::string library;      // the built liblab.so
  std::string shader;       // dir/skinning.vert, "" when the folder has none
  bool configured = false;  // this build ran CMake's configure step
  double seconds = 0.0;     // how long it took, waiting for the lock included
};

// The build failed: what() is the compiler's (or linker's, or CMake's) first
// error, "FILE:LINE:COL: error: ...", paths relative to the current folder where
// they are below it; output() the build's whole output.
class LabBuildError : public Error {
 public:
  LabBuildError(const std::string& first_error, std::string output, std::string log_path)
      : Error(first_error), output_(std::move(output)), log_path_(std::move(log_path)) {}
  const std::string& output() const { return output_; }
  const std::string& log_path() const { return log_path_; }  // where output() is kept

 private:
  std::string output_;
  std::string log_path_;
};

// The build folder `dir` builds in: build_root/NAME-HASH, NAME the folder's own
// name, HASH of its absolute path.
std::string lab_build_dir(const std::string& dir, const LabBuildSettings& settings);

// Configures (the first time, or when the settings changed) and builds `dir`.
// Each line the tools print goes to `on_output` as it comes (a viewer's panel).
// Throws Error when `dir` is no lab folder, LabBuildError when it does not build.
BuiltLab build_lab(const std::string& dir, const LabBuildSettings& settings,
                   const std::function<void(std::string_view line)>& on_output = {});

// The first error in a build's output, as LabBuildError says, or "" when none is
// recognised (for tests and for a viewer's panel).
std::string first_build_error(std::string_view output);

// An exclusive (or shared) lock on the build folder `build_dir`, held while alive.
class BuildFolderLock {
 public:
  BuildFolderLock(const std::string& build_dir, bool exclusive);
  ~BuildFolderLock();
  BuildFolderLock(const BuildFolderLock&) = delete;
  BuildFolderLock& operator=(const BuildFolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace skinlab::lab_host
