#include "app/viewer/lab_build_watch.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <tuple>

#include <sys/inotify.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace skinlab::viewer {

namespace {

// What a change of the folder's sources changes: each one's name, time and size.
using Stamp = std::vector<std::tuple<std::string, fs::file_time_type, std::uintmax_t>>;

Stamp stamp_of(const std::string& dir) {
  Stamp s;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".vert") continue;
    std::error_code e1, e2;
    const auto time = fs::last_write_time(e.path(), e1);
    const auto size = fs::file_size(e.path(), e2);
    if (!e1 && !e2) s.emplace_back(e.path().filename().string(), time, size);
  }
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

LabBuildWatch::LabBuildWatch(std::string dir, lab_host::LabBuildSettings settings)
    : dir_(std::move(dir)), settings_(std::move(settings)), thread_([this] { run(); }) {}

LabBuildWatch::~LabBuildWatch() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::optional<LabBuildResult> LabBuildWatch::take() {
  const std::lock_guard lock(mutex_);
  std::optional<LabBuildResult> r = std::move(finished_);
  finished_.reset();
  return r;
}

bool LabBuildWatch::building() const {
  const std::lock_guard lock(mutex_);
  return building_;
}

std::vector<std::string> LabBuildWatch::output() const {
  const std::lock_guard lock(mutex_);
  return output_;
}

namespace {

// The folder's changes as inotify reports them: the folder is looked at again only
// after one (listing it allocates, and the viewer's steady frames allocate nothing).
// Without inotify, every time.
class FolderEvents {
 public:
  explicit FolderEvents(const std::string& dir) : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    if (fd_ >= 0 && inotify_add_watch(fd_, dir.c_str(),
                                      IN_CLOSE_WRITE | IN_MODIFY | IN_CREATE | IN_DELETE | IN_MOVED_TO | IN_MOVED_FROM |
                                          IN_ATTRIB) < 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~FolderEvents() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderEvents(const FolderEvents&) = delete;
  FolderEvents& operator=(const FolderEvents&) = delete;
  // Whether something may have changed since the last call (the events read and dropped).
  bool changed() {
    if (fd_ < 0) return true;
    bool any = false;
    alignas(inotify_event) char events[4096];
    while (::read(fd_, events, sizeof events) > 0) any = true;
    return any;
  }

 private:
  int fd_;
};

}  // namespace

void LabBuildWatch::run() {
  Stamp built_from;
  bool first = true;
  FolderEvents events(dir_);
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (!first) wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; });
      if (stop_) return;
    }
    if (!first && !events.changed()) continue;
    Stamp now = stamp_of(dir_);
    if (!first && now == built_from) continue;
    first = false;
    built_from = std::move(now);
    {
      const std::lock_guard lock(mutex_);
      building_ = true;
      output_.clear();
    }
    LabBuildResult result;
    const auto started = std::chrono::steady_clock::now();
    try {
      result.built = lab_host::build_lab(dir_, settings_, [this](std::string_view line) {
        const std::lock_guard lock(mutex_);
        output_.emplace_back(line);
      });
      result.ok = true;
    } catch (const std::exception& e) {
      result.first_error = e.what();
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    // A file saved during the build is looked at again: its stamp then differs.
    const std::lock_guard lock(mutex_);
    building_ = false;
    finished_ = std::move(result);
  }
}

}  // namespace skinlab::viewer
