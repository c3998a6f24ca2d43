#pragma once
// The model files and folders opened lately in the viewer (File → Open…, a drop),
// newest first, at most 10, kept one path a line in $XDG_CONFIG_HOME/skinlab/recent
// (~/.config/skinlab/recent without it). Window-free, so the tests drive it.
#include <cstddef>
#include <string>
#include <vector>

namespace skinlab::viewer {

inline constexpr std::size_t kMaxRecentFiles = 10;

// $XDG_CONFIG_HOME/skinlab/recent, else $HOME/.config/skinlab/recent; "" with neither.
std::string recent_files_path();

class RecentFiles {
 public:
  // Reads `path` (a missing file is an empty list); paths that no longer exist are dropped.
  explicit RecentFiles(std::string path);
  const std::vector<std::string>& entries() const { return entries_; }
  // `file` (made absolute) first, once, the list cut to kMaxRecentFiles; then saved.
  void add(const std::string& file);
  // Takes `file` off the list (the File menu's entry that no longer opens); then saved.
  void remove(const std::string& file);
  // Why the last save failed ("" when it did not): the viewer keeps running.
  const std::string& save_error() const { return save_error_; }

 private:
  void save();
  std::string path_;
  std::vector<std::string> entries_;
  std::string save_error_;
};

}  // namespace skinlab::viewer
