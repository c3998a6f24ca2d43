#include "tests/fuzz/fuzz_input.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>

namespace skinlab::fuzz {

namespace {

std::string g_folder;  // removed at exit

void remove_folder() {
  std::error_code ec;
  std::filesystem::remove_all(g_folder, ec);
}

// $SKINLAB_FUZZ_SCRATCH (ctest: in the build tree), else $TMPDIR, else /tmp; made if missing.
const std::string& scratch_folder() {
  if (g_folder.empty()) {
    const char* where = std::getenv("SKINLAB_FUZZ_SCRATCH");
    if (!where || !*where) where = std::getenv("TMPDIR");
    const std::string parent = where && *where ? where : "/tmp";
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    std::string pattern = parent + "/skinlab-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) {
      std::perror(("skinlab fuzz: mkdtemp in " + parent).c_str());
      std::abort();
    }
    g_folder = pattern;
    std::atexit(remove_folder);
  }
  return g_folder;
}

}  // namespace

std::string input_file(const std::uint8_t* data, std::size_t size, const char* name) {
  const std::string path = scratch_folder() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(("skinlab fuzz: " + path).c_str());
    std::abort();
  }
  return path;
}

void check_error_message(std::string_view message, std::string_view file) {
  if (message.find('\n') != std::string_view::npos || message.substr(0, file.size()) != file) {
    std::fprintf(stderr, "skinlab fuzz: the error should be one line starting with %.*s, got: %.*s\n",
                 static_cast<int>(file.size()), file.data(), static_cast<int>(message.size()), message.data());
    std::abort();
  }
}

}  // namespace skinlab::fuzz
