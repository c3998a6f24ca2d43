#pragma once
// Opening and closing models while the viewer runs: the files and folders of File → Open…,
// of the recent-files list, or dropped on the window (GLFW's drop callback hands
// its paths here). Window-free, so the tests call it as the window would.
#include <string>
#include <vector>

#include "app/viewer/recent_files.hpp"
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

struct OpenResult {
  int added = 0;     // new slots (loaded or failed: a failure stays listed with its message)
  int loaded = 0;    // of the paths, how many gave a model
  int selected = -1; // the slot made current: the last path that loaded, else unchanged (-1)
};

// Each path as a MODEL of the command line (a file, or a folder in the course's
// formats): a slot of its own at the end of the list, named by its file's name,
// unless a slot already holds that path (then that one is reused). The last that
// loads becomes current and is framed for `aspect`; each that loads goes first in
// `recent` (when given) and prints `skinlab: opened PATH` on stdout; a failure's message
// also goes to stderr.
OpenResult open_model_paths(ViewerApp& app, const std::vector<std::string>& paths, RecentFiles* recent, float aspect);

// Takes slot `index` (loaded or failed) off the list. When it was current, the
// nearest slot with a model becomes current (none when no model is left); a
// selection made on it is dropped.
void close_model(ViewerApp& app, int index, float aspect);

}  // namespace skinlab::viewer
