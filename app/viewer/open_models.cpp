#include "app/viewer/open_models.hpp"

#include <cstdio>
#include <filesystem>

#include "app/viewer/lesson.hpp"
#include "app/viewer/model_names.hpp"
#include "app/viewer/script_output.hpp"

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

int OpenQueue::add(ViewerApp& app, const std::vector<std::string>& paths) {
  int added = 0;
  for (const std::string& path : paths) {
    const int held = slot_of(app, path);
    if (held >= 0 && app.slot(held).model) {
      entries_.push_back({&app.slot(held), app.slot(held).request.model, path});
      continue;
    }
    if (held >= 0) {  // a failed or unread one is tried again, in a slot of its own
      const ModelSlot* old = &app.slot(held);
      std::erase_if(entries_, [old](const Entry& e) { return e.slot == old; });
      app.remove_slot(held);
    }
    ModelSlot slot;
    slot.label = model_display_name(path);
    slot.request.model = path;
    const int index = app.add_slot(std::move(slot));
    entries_.push_back({&app.slot(index), path, path});
    ++added;
  }
  return added;
}

int OpenQueue::index_of(const ViewerApp& app, const Entry& entry) const {
  for (int i = 0; i < app.slot_count(); ++i)
    if (&app.slot(i) == entry.slot) return app.slot(i).request.model == entry.model ? i : -1;
  return -1;
}

void OpenQueue::poll(ViewerApp& app, RecentFiles* recent, float aspect) {
  while (!entries_.empty()) {
    Entry& entry = entries_.front();
    const int index = index_of(app, entry);
    if (index < 0) {  // its slot was removed meanwhile
      entries_.pop_front();
      continue;
    }
    const BackgroundLoad* load = app.loading();
    if (!entry.started) {
      if (load) return;  // another load first (this one's slot's, even: then it is waited for)
      entry.started = true;
      if (app.reads_in_background(index)) {
        entry.in_background = true;
        app.select_in_background(index, aspect);
        return;
      }
      app.load_slot(index);  // read here, as background_loading says (a scripted run, a course folder)
    } else if (load && load->slot() == entry.slot) {
      return;  // under way
    }
    finish(app, index, entry, recent, aspect);
    entries_.pop_front();
  }
}

void OpenQueue::finish(ViewerApp& app, int index, const Entry& entry, RecentFiles* recent, float aspect) {
  const ModelSlot& slot = app.slot(index);
  if (!slot.tried) {  // its load was cancelled
    ++cancelled;
    return;
  }
  // poll_loading selected a model read in the background already; a failure there
  // printed its message, and a failure here keeps the current model too.
  if (slot.model && app.current() != index) app.select(index, aspect);
  if (!slot.model || !app.model()) {
    if (!entry.in_background) std::fprintf(stderr, "skinlab: %s\n", slot_error_line(slot).c_str());
    ++failed;
    return;
  }
  ++opened;
  report_opened(entry.path);
  leave_lesson(app);  // the step's words were about the model it set up, not this one
  if (recent) recent->add(entry.path);
}

void close_model(ViewerApp& app, int index, float aspect) { remove_model(app, index, aspect, 0.0); }

RemovedModel remove_model(ViewerApp& app, int index, float aspect, double now) {
  if (index < 0 || index >= app.slot_count()) return {};
  const bool was_current = index == app.current();
  if (app.selection().slot == index) app.selection() = Selection{};
  else if (app.selection().slot > index) --app.selection().slot;
  RemovedModel removed{app.remove_slot(index), index, was_current, now};
  if (!was_current) return removed;
  // The slot after it, else the one before, else any that loads (slots are read
  // when first shown: one not tried yet is read now).
  for (int d = 0; d < app.slot_count(); ++d)
    for (const int i : {index + d, index - 1 - d})
      if (i >= 0 && i < app.slot_count() && (app.slot(i).model || !app.slot(i).tried)) {
        app.select(i, aspect);
        if (app.model()) return removed;
      }
  return removed;
}

void undo_remove(ViewerApp& app, RemovedModel& removed, float aspect) {
  if (!removed.slot) return;
  const int index = app.insert_slot(removed.index, std::move(removed.slot));
  if (app.selection().slot >= index) ++app.selection().slot;
  if (removed.was_current || app.current() < 0) app.select(index, aspect);
  removed = RemovedModel{};
}

}  // namespace skinlab::viewer
