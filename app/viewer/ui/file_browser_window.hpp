#pragma once
// File → Open…: a Dear ImGui window that walks folders and lists what Skinlab
// opens (directory_listing.hpp): folders, folders in the course's formats (opened
// as one model) and model files. Double-click a folder to enter it, a model to open
// it; a path can also be typed (typed_path.hpp: from /, from ~, or in the folder).
#include <string>
#include <vector>

#include "app/viewer/directory_listing.hpp"

namespace skinlab::viewer {

class FileBrowser {
 public:
  // Shows the window, in the folder it was left in (the working directory at first).
  void show();
  // Draws the window when shown (between ImGui::NewFrame and ImGui::Render); the
  // path chosen this frame, else "".
  std::string draw();
  bool visible() const { return visible_; }
  // Closes the window without opening anything (Esc, its close button), printing
  // "skinlab: closed the Open window" when it was shown.
  void hide();

 private:
  void enter(const std::string& dir);
  std::string entry_path(const DirectoryEntry& e) const;
  bool visible_ = false;
  std::string dir_;
  std::vector<DirectoryEntry> entries_;
  std::vector<std::string> labels_;  // "[folder] name", made once a listing (no strings built per frame)
  std::string error_;
  int selected_ = -1;
  char typed_[1024] = {};
};

}  // namespace skinlab::viewer
