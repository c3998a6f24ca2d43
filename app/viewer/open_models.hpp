#pragma once
// Opening and closing models while the viewer runs: the files and folders of File → Open…,
// of the recent-files list, or dropped on the window (GLFW's drop callback hands
// its paths here). Window-free, so the tests call it as the window would.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "app/viewer/recent_files.hpp"
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// The paths being opened, one load at a time in the order given, each read as
// ViewerApp::select_in_background reads a slot (on a worker thread when its
// background_loading says so): the window keeps drawing the current model meanwhile.
class OpenQueue {
 public:
  // Each path as a MODEL of the command line (a file, or a folder in the course's
  // formats) gets its slot now: one of its own at the end of the list, named by its
  // file's name, unless a slot already holds that path with a model (then that one
  // is reused; a failed or unread one is replaced). Returns how many slots it added.
  int add(ViewerApp& app, const std::vector<std::string>& paths);
  // Once a frame, after ViewerApp::poll_loading. An open whose load has ended is
  // finished: a model is selected and framed for `aspect`, goes first in `recent`
  // (when given) and prints `skinlab: opened PATH` on stdout, and the lesson is left
  // (its step was about another model); a failure keeps the
  // current model, its message in the slot (the panel) and on stderr; a cancelled
  // load (the panel's Cancel, another model chosen) opens nothing. Then the next
  // path's load starts, once no load is under way.
  void poll(ViewerApp& app, RecentFiles* recent, float aspect);
  bool idle() const { return entries_.empty(); }

  // Finished opens since the queue was made, by outcome.
  int opened = 0, failed = 0, cancelled = 0;

 private:
  struct Entry {
    const ModelSlot* slot;  // the slot's address (ViewerApp's slots never move) ...
    std::string model;      // ... and its MODEL: a slot removed meanwhile matches neither
    std::string path;       // as given (printed, remembered)
    bool started = false;
    bool in_background = false;
  };
  int index_of(const ViewerApp& app, const Entry& entry) const;
  void finish(ViewerApp& app, int index, const Entry& entry, RecentFiles* recent, float aspect);
  std::deque<Entry> entries_;
};

// Takes slot `index` (loaded or failed) off the list. When it was current, the
// nearest slot with a model becomes current (none when no model is left); a
// selection made on it is dropped.
void close_model(ViewerApp& app, int index, float aspect);

// The panel's "remove": asks nothing, and offers "undo" for kUndoRemoveSeconds.
inline constexpr double kUndoRemoveSeconds = 10.0;
struct RemovedModel {
  std::unique_ptr<ModelSlot> slot;  // as it was, its model kept (undo reads nothing again)
  int index = -1;                   // its place in the list
  bool was_current = false;
  double removed_at = 0.0;  // the caller's clock, seconds
  // Whether "undo" is still offered at `now`.
  bool undoable(double now) const { return slot && now - removed_at < kUndoRemoveSeconds; }
};
// close_model, keeping the slot for undo_remove (an empty RemovedModel for no such slot).
RemovedModel remove_model(ViewerApp& app, int index, float aspect, double now);
// Puts `removed` back at its place in the list, current again if it was (the one
// current meanwhile stays current otherwise); empties it.
void undo_remove(ViewerApp& app, RemovedModel& removed, float aspect);

}  // namespace skinlab::viewer
