#include "app/viewer/pictures_folder.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace skinlab::viewer {

namespace fs = std::filesystem;

namespace {

// The value after `=` as the shell reads it: double quotes taken off, backslash
// escapes resolved, $HOME / ${HOME} expanded (the only variable the format allows).
std::string shell_value(std::string_view v, std::string_view home) {
  std::string out;
  bool quoted = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const char c = v[i];
    if (c == '"') {
      quoted = !quoted;
    } else if (c == '\\' && i + 1 < v.size()) {
      out += v[++i];
    } else if (c == '$' && v.substr(i, 5) == "$HOME") {
      out += home;
      i += 4;
    } else if (c == '$' && v.substr(i, 7) == "${HOME}") {
      out += home;
      i += 6;
    } else if (!quoted && (c == ' ' || c == '\t' || c == '#')) {
      break;  // the end of an unquoted word
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::optional<std::string> user_dir_of(std::istream& user_dirs, std::string_view name, std::string_view home) {
  const std::string key = "XDG_" + std::string(name) + "_DIR=";
  std::optional<std::string> found;
  for (std::string line; std::getline(user_dirs, line);) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, key.size(), key) != 0) continue;
    std::string value = shell_value(std::string_view(line).substr(start + key.size()), home);
    if (value.empty() || value.front() != '/') continue;  // relative: not a path the format allows
    found = std::move(value);
  }
  return found;
}

std::string user_dirs_path() {
  if (const char* config = std::getenv("XDG_CONFIG_HOME"); config && *config)
    return (fs::path(config) / "user-dirs.dirs").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".config" / "user-dirs.dirs").string();
  return "";
}

std::string screenshot_folder() {
  std::error_code ec;
  const std::string file = user_dirs_path();
  if (!file.empty()) {
    std::ifstream in(file);
    const char* home = std::getenv("HOME");
    if (const auto pictures = user_dir_of(in, "PICTURES", home ? home : "");
        pictures && fs::is_directory(*pictures, ec))
      return *pictures;
  }
  const fs::path here = fs::current_path(ec);
  return ec ? std::string(".") : here.string();
}

}  // namespace skinlab::viewer
