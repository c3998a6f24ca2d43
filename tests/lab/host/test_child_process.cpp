// Running code in a child process: how it ended, in which lab function and case.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "lab/host/child_process.hpp"
#include "lab/lab.hpp"

using namespace skinlab::lab_host;

namespace {

ChildLimits short_limits() {
  ChildLimits limits;
  limits.cpu_seconds = 1.0;
  limits.wall_seconds = 120.0;
  return limits;
}

// A segmentation fault as the kernel delivers it (a null read would be undefined
// behaviour, which the sanitized build stops at before any signal).
int segmentation_fault() {
  std::raise(SIGSEGV);
  return 0;
}
volatile bool forever = true;  // the compiler may not prove the loop endless

}  // namespace

TEST_CASE("child process: a reply comes back, the last one counts", "[lab][child]") {
  const ChildOutcome out = run_in_child(
      [](ChildChannel& c) {
        c.step("first case");
        c.reply("one");
        c.reply("two");
      },
      short_limits());
  CHECK(out.end == ChildEnd::replied);
  CHECK(out.payload == "two");
  CHECK(out.step == "first case");
  CHECK(out.function.empty());
}

TEST_CASE("child process: a segmentation fault is a crash in the function running", "[lab][child]") {
  const ChildOutcome out = run_in_child(
      [](ChildChannel& c) {
        c.step("one vertex");
        c.entering("apply_skinning");
        c.reply(std::to_string(segmentation_fault()));
      },
      short_limits());
  CHECK(out.end == ChildEnd::crashed);
  CHECK(out.signal == SIGSEGV);
  CHECK(out.describe() == "crashed (signal 11) in apply_skinning");
  CHECK(out.step == "one vertex");
}

TEST_CASE("child process: a crash after the function returned is not blamed on it", "[lab][child]") {
  const ChildOutcome out = run_in_child(
      [](ChildChannel& c) {
        c.entering("multiply");
        c.left();
        std::abort();
      },
      short_limits());
  CHECK(out.end == ChildEnd::crashed);
  CHECK(out.signal == SIGABRT);
  CHECK(out.describe() == "crashed (signal 6)");
}

TEST_CASE("child process: an endless loop times out on its CPU time", "[lab][child]") {
  const ChildOutcome out = run_in_child(
      [](ChildChannel& c) {
        c.entering("inversed");
        while (forever) {
        }
      },
      short_limits());
  CHECK(out.end == ChildEnd::timed_out);
  CHECK_FALSE(out.wall_clock);
  CHECK(out.describe() == "timed out after 1 s in inversed");
}

TEST_CASE("child process: one that waits without computing times out on the wall clock", "[lab][child]") {
  ChildLimits limits = short_limits();
  limits.wall_seconds = 0.5;
  const ChildOutcome out = run_in_child(
      [](ChildChannel& c) {
        c.entering("slerp");
        std::this_thread::sleep_for(std::chrono::hours(1));
      },
      limits);
  CHECK(out.end == ChildEnd::timed_out);
  CHECK(out.wall_clock);
  CHECK(out.describe() == "timed out after 0.5 s (waiting) in slerp");
}

TEST_CASE("child process: exceptions, lab::not_started among them", "[lab][child]") {
  const ChildOutcome stub = run_in_child([](ChildChannel&) { throw lab::not_started("lerp"); }, short_limits());
  CHECK(stub.end == ChildEnd::not_started);
  CHECK(stub.message == "lerp is not started");

  const ChildOutcome thrown = run_in_child(
      [](ChildChannel& c) {
        c.entering("current_key");
        throw std::out_of_range("index 7");
      },
      short_limits());
  CHECK(thrown.end == ChildEnd::exception);
  CHECK(thrown.describe() == "threw std::out_of_range (index 7) in current_key");

  const ChildOutcome odd = run_in_child([](ChildChannel&) { throw 42; }, short_limits());
  CHECK(odd.end == ChildEnd::exception);
  CHECK(odd.message == "int");
}

TEST_CASE("child process: an exit before answering is a crash", "[lab][child]") {
  const ChildOutcome out = run_in_child([](ChildChannel&) { std::_Exit(3); }, short_limits());
  CHECK(out.end == ChildEnd::crashed);
  CHECK(out.describe() == "crashed (exit status 3)");
  const ChildOutcome silent = run_in_child([](ChildChannel&) {}, short_limits());
  CHECK(silent.end == ChildEnd::crashed);
  CHECK(silent.message == "exited before answering");
}

TEST_CASE("child process: a large reply arrives whole", "[lab][child]") {
  const std::string big(1 << 20, 'x');  // past a pipe's buffer
  const ChildOutcome out = run_in_child([&big](ChildChannel& c) { c.reply(big); }, short_limits());
  CHECK(out.end == ChildEnd::replied);
  CHECK(out.payload == big);
}

TEST_CASE("child process: SKINLAB_LAB_CPU_SECONDS sets the limit, the wall clock six times it", "[lab][child]") {
  CHECK(lab_child_limits().cpu_seconds > 0.0);
  CHECK(lab_child_limits().wall_seconds >= 60.0);
  setenv("SKINLAB_LAB_CPU_SECONDS", "20", 1);
  const ChildLimits limits = lab_child_limits();
  unsetenv("SKINLAB_LAB_CPU_SECONDS");
  CHECK(limits.cpu_seconds == 20.0);
  CHECK(limits.wall_seconds == 120.0);
  CHECK(lab_child_limits().cpu_seconds == 10.0);
}
