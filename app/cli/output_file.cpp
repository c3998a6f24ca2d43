#include "app/cli/output_file.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/common/usage_error.hpp"

namespace skinlab::cli {

bool is_stream_target(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  return !ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
         !std::filesystem::is_directory(status);
}

void check_output_name(const Options& o, const std::string& option, const std::string& path,
                       std::initializer_list<const char*> extensions, const char* what) {
  if (is_stream_target(path)) return;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string list;
  std::size_t i = 0;
  for (const char* e : extensions) {
    if (ext == e) return;
    list += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + std::string(e);
    ++i;
  }
  throw UsageError(o.context + option + " " + path + ": the " + what + "'s name must end in " + list);
}

void report_written(const Options& o, const std::string& path) {
  if (!o.has("--quiet")) std::printf("%s\n", path.c_str());
}

}  // namespace skinlab::cli
