#include "app/viewer/open_models.hpp"

#include <cstdio>
#include <filesystem>

#include "app/viewer/model_names.hpp"

namespace skinlab::viewer {

namespace {

// The slot already holding `path` (the same file, however it was spelled), or -1.
int slot_of(const ViewerApp& app, const std::string& path) {
  std::error_code ec;
  for (int i = 0; i < app.slot_count(); ++i) {
    const std::string& held = app.slot(i).request.model;
    if (held == path || std::filesystem::equivalent(held, path, ec)) return i;
  }
  return -1;
}

}  // namespace

OpenResult open_model_paths(ViewerApp& app, const std::vector<std::string>& paths, RecentFiles* recent, float aspect) {
  OpenResult result;
  int last_loaded = -1;
  for (const std::string& path : paths) {
    int index = slot_of(app, path);
    if (index < 0 || !app.slot(index).model) {
      if (index >= 0) app.remove_slot(index);  // a failed one is tried again
      ModelSlot slot;
      slot.label = model_display_name(path);
      slot.request.model = path;
      load(slot);
      index = app.add_slot(std::move(slot));
      ++result.added;
    }
    const ModelSlot& slot = app.slot(index);
    if (!slot.model) {
      std::fprintf(stderr, "skinlab: %s\n", slot_error_line(slot).c_str());
      continue;
    }
    ++result.loaded;
    last_loaded = index;
    std::printf("skinlab: opened %s\n", path.c_str());  // for scripts, as a pick prints its line
    std::fflush(stdout);
    if (recent) recent->add(path);
  }
  if (last_loaded >= 0) {
    app.select(last_loaded, aspect);
    result.selected = last_loaded;
  }
  return result;
}

void close_model(ViewerApp& app, int index, float aspect) {
  if (index < 0 || index >= app.slot_count()) return;
  const bool was_current = index == app.current();
  if (app.selection.slot == index) app.selection = Selection{};
  else if (app.selection.slot > index) --app.selection.slot;
  app.remove_slot(index);
  if (!was_current) return;
  // The slot after it, else the one before, else any that loads (slots are read
  // when first shown: one not tried yet is read now).
  for (int d = 0; d < app.slot_count(); ++d)
    for (const int i : {index + d, index - 1 - d})
      if (i >= 0 && i < app.slot_count() && (app.slot(i).model || !app.slot(i).tried)) {
        app.select(i, aspect);
        if (app.model()) return;
      }
}

}  // namespace skinlab::viewer
