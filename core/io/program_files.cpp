#include "core/io/program_files.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef SKINLAB_HELPER_DIR
#define SKINLAB_HELPER_DIR "libexec/skinlab"
#endif
#ifndef SKINLAB_DATA_DIR
#define SKINLAB_DATA_DIR "share/skinlab"
#endif

namespace skinlab {

std::string program_file(std::string_view relative) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::string(relative);
  return (exe.parent_path().parent_path() / relative).lexically_normal().string();
}

std::string program_cache_file(std::string_view relative) {
  std::error_code ec;
  const std::filesystem::path root = program_file("");
  if (std::filesystem::exists(root / "CMakeCache.txt", ec)) return program_file(relative);
  std::filesystem::path cache;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/') cache = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) cache = std::filesystem::path(home) / ".cache";
  else cache = std::filesystem::temp_directory_path(ec);
  return (cache / "skinlab" / relative).lexically_normal().string();
}

const char* helper_directory() { return SKINLAB_HELPER_DIR; }
const char* data_directory() { return SKINLAB_DATA_DIR; }

}  // namespace skinlab
