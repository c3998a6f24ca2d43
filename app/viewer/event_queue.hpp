#pragma once
// A fixed-capacity queue of input events, filled by the window's callbacks (during
// glfwPollEvents) and drained once a frame, so that a press and release inside one
// frame both count however slow the frame. No allocation after construction; when
// full (thousands of events in one frame) the newest are dropped and counted.
#include <array>
#include <cstddef>

namespace skinlab::viewer {

template <class Event, std::size_t Capacity = 1024>
class EventQueue {
 public:
  // False (the event dropped) when the queue is full.
  bool push(const Event& e) {
    if (size_ == Capacity) {
      ++dropped_;
      return false;
    }
    events_[(head_ + size_) % Capacity] = e;
    ++size_;
    return true;
  }
  // The oldest event, left in the queue; null when there is none.
  const Event* front() const { return size_ == 0 ? nullptr : &events_[head_]; }
  // Takes the oldest event into `out`; false when there is none.
  bool pop(Event& out) {
    if (size_ == 0) return false;
    out = events_[head_];
    head_ = (head_ + 1) % Capacity;
    --size_;
    return true;
  }
  std::size_t size() const { return size_; }
  std::size_t dropped() const { return dropped_; }
  void clear() { head_ = size_ = 0; }

 private:
  std::array<Event, Capacity> events_{};
  std::size_t head_ = 0, size_ = 0, dropped_ = 0;
};

}  // namespace skinlab::viewer
