#pragma once
// A built lab library loaded into this process, and its table of functions: the
// student's definition of each lab.hpp function (null where the library has
// none), and skinning.vert's text. The library is loaded from a copy made under
// the build folder's lock, so a rebuild (the viewer's, a grader's) can replace
// liblab.so while this copy is in use, and a later load gets the new code.
// Loading runs the library's static initializers: do it where a crash is
// contained (the grader does it in each question's child process).
#include <string>

#include "lab/host/lab_build.hpp"
#include "lab/host/lab_functions.hpp"

namespace skinlab::lab_host {

class LabLibrary {
 public:
  // Throws Error when the library cannot be loaded (the loader's message).
  explicit LabLibrary(const BuiltLab& built);
  ~LabLibrary();
  LabLibrary(LabLibrary&& other) noexcept;
  LabLibrary& operator=(LabLibrary&& other) noexcept;
  LabLibrary(const LabLibrary&) = delete;
  LabLibrary& operator=(const LabLibrary&) = delete;

  const LabFunctions& functions() const { return functions_; }

 private:
  void* handle_ = nullptr;
  LabFunctions functions_;
};

// skinning.vert's text and path into `functions` ("" for both when `path` is "").
// Throws Error when the file exists but cannot be read.
void read_lab_shader(const std::string& path, LabFunctions& functions);

}  // namespace skinlab::lab_host
