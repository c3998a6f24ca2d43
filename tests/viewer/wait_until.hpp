#pragma once
// Waiting in the viewer's tests for work on a worker thread: step() (a poll, a frame)
// until done() holds, failing after two minutes (a hung worker); never a fixed delay.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

namespace skinlab::test {

template <class Step, class Done>
void wait_until(Step step, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (!done()) {
    REQUIRE(std::chrono::steady_clock::now() < deadline);
    step();
    std::this_thread::yield();
  }
}

}  // namespace skinlab::test
