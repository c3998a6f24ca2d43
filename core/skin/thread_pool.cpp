#include "core/skin/thread_pool.hpp"

#include <algorithm>

namespace skinlab {

ThreadPool::ThreadPool(int threads) : size_(std::max(1, threads)) {
  workers_.reserve(static_cast<std::size_t>(size_ - 1));
  for (int part = 1; part < size_; ++part) workers_.emplace_back([this, part] { work(part); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

int ThreadPool::hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

void ThreadPool::run_erased(int parts, Erased call, const void* task) {
  parts = std::clamp(parts, 1, size_);
  if (parts > 1) {
    {
      const std::lock_guard lock(mutex_);
      parts_ = parts;
      pending_ = parts - 1;
      call_ = call;
      task_ = task;
      ++generation_;
    }
    wake_.notify_all();
  }
  call(task, 0);
  if (parts > 1) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
  }
}

void ThreadPool::work(int part) {
  std::uint64_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    if (part >= parts_) continue;  // this generation needs fewer parts
    const Erased call = call_;
    const void* task = task_;
    lock.unlock();
    call(task, part);
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace skinlab
