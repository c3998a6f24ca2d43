#include "app/viewer/lab_build_watch.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <tuple>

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

void LabBuildWatch::run() {
  Stamp built_from;
  bool first = true;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (!first) wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; });
      if (stop_) return;
    }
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
