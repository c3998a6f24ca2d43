#include "app/viewer/recent_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/io/atomic_write.hpp"

namespace skinlab::viewer {

namespace fs = std::filesystem;

std::string recent_files_path() {
  const char* config = std::getenv("XDG_CONFIG_HOME");
  if (config && *config) return (fs::path(config) / "skinlab" / "recent").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".config" / "skinlab" / "recent").string();
  return "";
}

RecentFiles::RecentFiles(std::string path) : path_(std::move(path)) {
  if (path_.empty()) return;
  std::ifstream in(path_);
  std::error_code ec;
  for (std::string line; std::getline(in, line) && entries_.size() < kMaxRecentFiles;)
    if (!line.empty() && fs::exists(line, ec) && std::find(entries_.begin(), entries_.end(), line) == entries_.end())
      entries_.push_back(line);
}

void RecentFiles::add(const std::string& file) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec);
  const std::string entry = (ec ? fs::path(file) : absolute).lexically_normal().string();
  entries_.erase(std::remove(entries_.begin(), entries_.end(), entry), entries_.end());
  entries_.insert(entries_.begin(), entry);
  if (entries_.size() > kMaxRecentFiles) entries_.resize(kMaxRecentFiles);
  save();
}

void RecentFiles::remove(const std::string& file) {
  entries_.erase(std::remove(entries_.begin(), entries_.end(), file), entries_.end());
  save();
}

void RecentFiles::save() {
  save_error_.clear();
  if (path_.empty()) return;
  std::string text;
  for (const std::string& e : entries_) text += e + "\n";
  try {
    std::error_code ec;
    fs::create_directories(fs::path(path_).parent_path(), ec);
    write_file_atomically(path_, text);
  } catch (const std::exception& e) {
    save_error_ = e.what();
  }
}

}  // namespace skinlab::viewer
