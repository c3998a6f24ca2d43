#pragma once
// A small persistent pool of threads for splitting one loop over the cores.
// The threads are created once, in the constructor; run() wakes them, does part 0
// on the calling thread and returns when every part has returned. run() allocates
// nothing, so a per-frame job can use it (the split costs a wake-up and a wait,
// a few microseconds: jobs give each part enough work to hide it).
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace skinlab {

class ThreadPool {
 public:
  // `threads` parts at once: the calling thread plus threads - 1 workers (at least 1).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return size_; }

  // Calls task(part) once for each part in [0, parts), parts clamped to [1, size()],
  // part 0 on the calling thread; returns when all have returned. One run at a time:
  // not to be called concurrently, nor from inside a task.
  template <class Task>
  void run(int parts, const Task& task) {
    run_erased(
        parts, [](const void* t, int part) { (*static_cast<const Task*>(t))(part); }, &task);
  }

  // Calls task(begin, end) over [0, count) in chunks of `chunk` (at least 1), which
  // `parts` threads take in turn from a shared counter rather than one fixed share
  // each: a thread the system keeps waiting (a busy machine) holds up only the chunk
  // it has, the others take the rest. Allocates nothing.
  template <class Task>
  void run_chunks(int parts, std::size_t count, std::size_t chunk, const Task& task) {
    std::atomic<std::size_t> next{0};
    run(parts, [&](int) {
      for (std::size_t begin; (begin = next.fetch_add(chunk, std::memory_order_relaxed)) < count;)
        task(begin, std::min(count, begin + chunk));
    });
  }

  // The machine's hardware threads (at least 1).
  static int hardware_threads();

 private:
  using Erased = void (*)(const void* task, int part);
  void run_erased(int parts, Erased call, const void* task);
  void work(int part);

  int size_ = 1;
  std::mutex mutex_;
  std::condition_variable wake_;  // workers wait here for a new generation
  std::condition_variable done_;  // the caller waits here for pending_ == 0
  std::uint64_t generation_ = 0;
  int parts_ = 0;
  int pending_ = 0;  // worker parts not yet returned
  Erased call_ = nullptr;
  const void* task_ = nullptr;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace skinlab
