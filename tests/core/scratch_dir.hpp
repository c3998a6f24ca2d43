#pragma once
// Scratch folders for the C++ tests, in the build tree (SKINLAB_TEST_SCRATCH: CMake's
// build/test-scratch), never in /tmp: each of this process's own, removed with all
// in it when it goes out of scope, whether the test passed or failed.
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace skinlab::test {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) {
    // ctest runs test cases in parallel processes: the pid keeps their folders apart.
    static int count = 0;
    path_ = std::filesystem::path(SKINLAB_TEST_SCRATCH) / "cpp" /
            (name + "-" + std::to_string(::getpid()) + "-" + std::to_string(count++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace skinlab::test
