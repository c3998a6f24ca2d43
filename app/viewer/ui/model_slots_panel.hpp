#pragma once
// The panel's model list and its File menu (Dear ImGui): the models by their
// file's name with the full path on hover, a button to remove one (or a failed
// one), the failures' messages in a block that can be dismissed; File → Open…
// (file_browser_window.hpp), Open recent (recent_files.hpp). Models dropped on the
// window go through the same opening (open_models.hpp).
#include <string>
#include <vector>

#include "app/viewer/recent_files.hpp"
#include "app/viewer/viewer_app.hpp"

namespace skinlab::viewer {

// The viewer's one recent-files list ($XDG_CONFIG_HOME/skinlab/recent).
RecentFiles& viewer_recent_files();

// The File menu, inside the panel window's menu bar.
void file_menu();
// The model combo, remove button and error block (the panel's first section).
void model_picker(ViewerApp& app, float aspect);
// The Open window when shown; opens what it chose. Once a frame, with the panel.
void draw_open_window(ViewerApp& app, float aspect);
// Whether the Open window shows; Esc closes it (printing "skinlab: closed the Open window").
bool open_window_shown();
void close_open_window();
// Opens `paths` (a drop, a choice) as models, one load after the other in the
// background (open_models.hpp), and lists those that load among the recent files.
void open_models(ViewerApp& app, const std::vector<std::string>& paths, float aspect);
// Once a frame, panel shown or not: finishes the opens whose loads ended, starts the next.
void poll_open_models(ViewerApp& app, float aspect);

}  // namespace skinlab::viewer
